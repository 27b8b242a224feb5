#include "app/viewer/tf_editor.h"

#include <algorithm>
#include <cmath>

#include "data/error.h"

namespace easel {

namespace {

double gaussianHalfWidth(const Widget& w) { return 2.0 * w.p[1]; }

}  // namespace

glm::dvec2 usableRange(glm::dvec2 r) {
  if (r.y > r.x && std::isfinite(r.x) && std::isfinite(r.y)) return r;
  const double v = std::isfinite(r.x) ? r.x : 0.0;
  return {v - 0.5, v + 0.5};
}

TfEditor::TfEditor(TransferFunction tf, glm::dvec2 valueRange, std::size_t undoDepth)
    : TfEditorBase(std::move(tf), undoDepth), range_(usableRange(valueRange)) {
  if (this->tf().is2D())
    throw Error("the transfer-function editor edits 1D functions; '" + this->tf().name() +
                "' is 2D");
}

TfEditor::TfEditor(TransferFunction tf, glm::dvec2 valueRange, std::size_t undoDepth, Canvas2D)
    : TfEditorBase(std::move(tf), undoDepth), range_(valueRange) {}

std::string TfEditor::whyNot(const TransferFunction& t) const {
  return t.is2D() ? "is a 2D transfer function; this editor edits 1D functions" : "";
}

int TfEditor::addWidget(WidgetShape shape, double value, double opacity) {
  if (isShape2D(shape) || shape == WidgetShape::Points)
    throw Error(std::string("the editor adds 1D shapes (trapezoid, gaussian, ramp, box), not ") +
                shapeName(shape));
  if (!std::isfinite(value)) throw Error("a widget's value must be finite");
  const double w = 0.1 * (range_.y - range_.x);
  Widget n;
  n.shape = shape;
  switch (shape) {
    case WidgetShape::Trapezoid:
      n.p = {value - 0.5 * w, value - 0.25 * w, value + 0.25 * w, value + 0.5 * w};
      break;
    case WidgetShape::Gaussian:
      n.p = {value, 0.25 * w, 0.0, 0.0};
      break;
    default:  // ramp, box
      n.p = {value - 0.5 * w, value + 0.5 * w, 0.0, 0.0};
  }
  return appendWidget(std::move(n), opacity);
}

void TfEditor::move(int i, double dValue, double dOpacity) {
  checkIndex(i);
  std::vector<Widget> widgets = tf().widgets();
  Widget& w = widgets[std::size_t(i)];
  switch (w.shape) {
    case WidgetShape::Trapezoid:
      for (double& x : w.p) x += dValue;
      break;
    case WidgetShape::Gaussian:
      w.p[0] += dValue;
      break;
    case WidgetShape::Points:
      for (OpacityPoint& q : w.opacityPoints) q.value += dValue;
      for (ColourPoint& q : w.colourPoints) q.value += dValue;
      break;
    default:
      w.p[0] += dValue;
      w.p[1] += dValue;
  }
  w.opacity = std::clamp(w.opacity + dOpacity, 0.0, 1.0);
  commit(std::move(widgets));
}

void TfEditor::resize(int i, TfHandle handle, double dValue) {
  checkIndex(i);
  if (handle != TfHandle::LeftEdge && handle != TfHandle::RightEdge)
    throw Error("a widget is resized by its left or right edge");
  const bool left = handle == TfHandle::LeftEdge;
  std::vector<Widget> widgets = tf().widgets();
  Widget& w = widgets[std::size_t(i)];
  const glm::dvec2 e = edges(i);
  const double m = minWidth();
  if (w.shape == WidgetShape::Gaussian) {  // the centre stays
    w.p[1] = std::max(w.p[1] + (left ? -dValue : dValue) / 2.0, m / 4.0);
  } else {
    // Every control value scales about the opposite edge, so their order is kept.
    const double anchor = left ? e.y : e.x;
    const double moved = left ? std::min(e.x + dValue, e.y - m) : std::max(e.y + dValue, e.x + m);
    const double f = (moved - anchor) / ((left ? e.x : e.y) - anchor);
    auto scale = [&](double& x) { x = anchor + (x - anchor) * f; };
    if (w.shape == WidgetShape::Points) {
      for (OpacityPoint& q : w.opacityPoints) scale(q.value);
      for (ColourPoint& q : w.colourPoints) scale(q.value);
    } else {
      for (int k = 0; k < shapeParameterCount(w.shape); ++k) scale(w.p[std::size_t(k)]);
    }
  }
  commit(std::move(widgets));
}

const Widget& TfEditor::pointsWidget(int i) const {
  checkIndex(i);
  const Widget& w = tf().widgets()[std::size_t(i)];
  if (w.shape != WidgetShape::Points)
    throw Error("widget " + std::to_string(i) + " is a " + shapeName(w.shape) +
                ", not a points widget: it has no control points");
  return w;
}

const Widget& TfEditor::pointsWidget(int i, int k) const {
  const Widget& w = pointsWidget(i);
  if (k < 0 || std::size_t(k) >= w.opacityPoints.size())
    throw Error("widget " + std::to_string(i) + " has no point " + std::to_string(k) + " (it has " +
                std::to_string(w.opacityPoints.size()) + ")");
  return w;
}

void TfEditor::movePoint(int i, int k, double dValue, double dOpacity) {
  pointsWidget(i, k);
  if (!std::isfinite(dValue) || !std::isfinite(dOpacity))
    throw Error("a point moves by finite amounts");
  std::vector<Widget> widgets = tf().widgets();
  auto& pts = widgets[std::size_t(i)].opacityPoints;
  OpacityPoint& q = pts[std::size_t(k)];
  double v = q.value + dValue;
  if (k > 0) v = std::max(v, pts[std::size_t(k) - 1].value);
  if (std::size_t(k) + 1 < pts.size()) v = std::min(v, pts[std::size_t(k) + 1].value);
  q.value = v;
  q.opacity = std::clamp(q.opacity + dOpacity, 0.0, 1.0);
  commit(std::move(widgets));
}

int TfEditor::addPoint(int i, double value) {
  pointsWidget(i);
  if (!std::isfinite(value)) throw Error("a point's value must be finite");
  std::vector<Widget> widgets = tf().widgets();
  auto& pts = widgets[std::size_t(i)].opacityPoints;
  const OpacityPoint q{value, widgets[std::size_t(i)].pointsOpacity(value)};
  const auto at = std::upper_bound(pts.begin(), pts.end(), value,
                                   [](double v, const OpacityPoint& p) { return v < p.value; });
  const int k = int(at - pts.begin());
  pts.insert(at, q);
  commit(std::move(widgets));
  return k;
}

void TfEditor::removePoint(int i, int k) {
  const Widget& w = pointsWidget(i, k);
  if (w.opacityPoints.size() <= 2)
    throw Error("a points widget keeps at least 2 points (widget " + std::to_string(i) +
                " has " + std::to_string(w.opacityPoints.size()) + "); delete the widget instead");
  std::vector<Widget> widgets = tf().widgets();
  auto& pts = widgets[std::size_t(i)].opacityPoints;
  pts.erase(pts.begin() + k);
  commit(std::move(widgets));
}

int TfEditor::nearestColourPoint(int i, int k) const {
  const Widget& w = pointsWidget(i, k);
  const double v = w.opacityPoints[std::size_t(k)].value;
  int nearest = -1;
  for (std::size_t c = 0; c < w.colourPoints.size(); ++c)
    if (nearest < 0 || std::abs(w.colourPoints[c].value - v) <
                           std::abs(w.colourPoints[std::size_t(nearest)].value - v))
      nearest = int(c);
  return nearest;
}

glm::dvec3 TfEditor::pointColour(int i, int k) const {
  const int c = nearestColourPoint(i, k);
  const Widget& w = tf().widgets()[std::size_t(i)];
  return c < 0 ? w.colour : w.colourPoints[std::size_t(c)].rgb;
}

void TfEditor::setPointColour(int i, int k, const glm::dvec3& rgb) {
  int c = nearestColourPoint(i, k);
  std::vector<Widget> widgets = tf().widgets();
  Widget& w = widgets[std::size_t(i)];
  if (c < 0) {
    // One colour: a colour point per opacity point keeps it everywhere but where it is set.
    for (const OpacityPoint& q : w.opacityPoints) w.colourPoints.push_back({q.value, w.colour});
    c = k;
  }
  w.colourPoints[std::size_t(c)].rgb = glm::clamp(rgb, glm::dvec3(0.0), glm::dvec3(1.0));
  commit(std::move(widgets));
}

double TfEditor::curveAt(int i, double value) const {
  checkIndex(i);
  const Widget& w = tf().widgets()[std::size_t(i)];
  if (w.shape == WidgetShape::Points) return w.opacity * w.pointsOpacity(value);
  return w.opacity * w.shapeAt(value);
}

glm::dvec2 TfEditor::pointAt(int i, int k) const {
  const Widget& w = pointsWidget(i, k);
  const OpacityPoint& q = w.opacityPoints[std::size_t(k)];
  return {q.value, w.opacity * q.opacity};
}

glm::dvec2 TfEditor::edges(int i) const {
  checkIndex(i);
  const Widget& w = tf().widgets()[std::size_t(i)];
  switch (w.shape) {
    case WidgetShape::Trapezoid:
      return {w.p[0], w.p[3]};
    case WidgetShape::Gaussian:
      return {w.p[0] - gaussianHalfWidth(w), w.p[0] + gaussianHalfWidth(w)};
    case WidgetShape::Points: {
      double lo = w.opacityPoints.front().value, hi = w.opacityPoints.back().value;
      if (!(hi > lo)) hi = lo + minWidth();
      return {lo, hi};
    }
    default:
      return {w.p[0], w.p[1]};
  }
}

double TfEditor::centre(int i) const {
  const Widget& w = tf().widgets().at(std::size_t(std::max(i, 0)));
  if (w.shape == WidgetShape::Gaussian) return w.p[0];
  if (w.shape == WidgetShape::Trapezoid) return 0.5 * (w.p[1] + w.p[2]);
  const glm::dvec2 e = edges(i);
  return 0.5 * (e.x + e.y);
}

TfHit TfEditor::hit(double value, double opacity, double valueTolerance,
                    double opacityTolerance) const {
  const std::vector<int> order = topmostFirst();
  // Control points are small targets within a widget's body or edges: they come first, the
  // nearest of the topmost widget with one in reach.
  for (int i : order) {
    const Widget& w = tf().widgets()[std::size_t(i)];
    if (w.shape != WidgetShape::Points) continue;
    int best = -1;
    double bestD = 2.0;
    for (std::size_t k = 0; k < w.opacityPoints.size(); ++k) {
      const glm::dvec2 q = pointAt(i, int(k));
      const double d = std::max(std::abs(value - q.x) / valueTolerance,
                                std::abs(opacity - q.y) / opacityTolerance);
      if (d <= 1.0 && d < bestD) {
        best = int(k);
        bestD = d;
      }
    }
    if (best >= 0) return {i, TfHandle::Point, best};
  }
  for (int i : order) {
    const Widget& w = tf().widgets()[std::size_t(i)];
    const glm::dvec2 e = edges(i);
    if (opacity <= w.opacity + opacityTolerance && opacity >= -opacityTolerance) {
      if (std::abs(value - e.x) <= valueTolerance) return {i, TfHandle::LeftEdge};
      if (std::abs(value - e.y) <= valueTolerance) return {i, TfHandle::RightEdge};
    }
  }
  for (int i : order) {
    const Widget& w = tf().widgets()[std::size_t(i)];
    const bool atCentre = std::abs(value - centre(i)) <= valueTolerance &&
                          std::abs(opacity - w.opacity) <= opacityTolerance;
    const glm::dvec2 e = edges(i);
    const bool under = value >= e.x && value <= e.y && opacity >= -opacityTolerance &&
                       opacity <= curveAt(i, value) + opacityTolerance;
    if (atCentre || under) return {i, TfHandle::Body};
  }
  return {};
}

}  // namespace easel
