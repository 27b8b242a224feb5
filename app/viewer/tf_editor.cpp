#include "app/viewer/tf_editor.h"

#include <algorithm>
#include <cmath>

#include "data/error.h"
#include "tf/labels.h"
#include "tf/presets.h"
#include "tf/tf_file.h"

namespace easel {

namespace {

// Colours for new widgets, by index: distinct and light enough to read over the histogram.
const glm::dvec3 kNewColours[] = {{0.95, 0.75, 0.55}, {0.85, 0.25, 0.2}, {0.95, 0.95, 0.9},
                                  {0.35, 0.6, 0.95},  {0.5, 0.85, 0.45}, {0.9, 0.8, 0.3}};

double gaussianHalfWidth(const Widget& w) { return 2.0 * w.p[1]; }

}  // namespace

TfEditor::TfEditor(TransferFunction tf, glm::dvec2 valueRange, std::size_t undoDepth)
    : tf_(std::move(tf)),
      saved_(tf_),
      range_(valueRange),
      depth_(std::max<std::size_t>(undoDepth, 1)) {
  if (tf_.is2D())
    throw Error("the transfer-function editor edits 1D functions; '" + tf_.name() + "' is 2D");
  if (!(range_.y > range_.x) || !std::isfinite(range_.x) || !std::isfinite(range_.y)) {
    // A constant volume: a unit range around its value.
    const double v = std::isfinite(range_.x) ? range_.x : 0.0;
    range_ = {v - 0.5, v + 0.5};
  }
}

void TfEditor::checkIndex(int i) const {
  if (i < 0 || std::size_t(i) >= tf_.widgets().size())
    throw Error("no widget " + std::to_string(i) + " (the function has " +
                std::to_string(tf_.widgets().size()) + ")");
}

void TfEditor::snapshot() {
  if (dragging_) {
    if (dragRecorded_) return;
    dragRecorded_ = true;
  }
  undo_.push_back(tf_);
  while (undo_.size() > depth_) undo_.pop_front();
  redo_.clear();
}

void TfEditor::commit(std::vector<Widget> widgets) {
  TransferFunction next(std::move(widgets), tf_.combineRule(), tf_.name());
  next.opacityUnitDistance = tf_.opacityUnitDistance;
  next.conditions = tf_.conditions;
  replace(std::move(next));
}

void TfEditor::replace(TransferFunction tf) {
  if (tf == tf_) return;
  snapshot();
  tf_ = std::move(tf);
  ++revision_;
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
  n.opacity = std::clamp(opacity, 0.0, 1.0);
  n.colour = kNewColours[tf_.widgets().size() % std::size(kNewColours)];
  for (const Widget& o : tf_.widgets()) n.z = std::max(n.z, o.z + 1);
  std::vector<Widget> widgets = tf_.widgets();
  widgets.push_back(n);
  commit(std::move(widgets));
  return int(tf_.widgets().size()) - 1;
}

void TfEditor::move(int i, double dValue, double dOpacity) {
  checkIndex(i);
  std::vector<Widget> widgets = tf_.widgets();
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
  std::vector<Widget> widgets = tf_.widgets();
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

void TfEditor::remove(int i) {
  checkIndex(i);
  std::vector<Widget> widgets = tf_.widgets();
  widgets.erase(widgets.begin() + i);
  commit(std::move(widgets));
}

void TfEditor::setColour(int i, const glm::dvec3& rgb) {
  checkIndex(i);
  std::vector<Widget> widgets = tf_.widgets();
  widgets[std::size_t(i)].colour = glm::clamp(rgb, glm::dvec3(0.0), glm::dvec3(1.0));
  widgets[std::size_t(i)].colourPoints.clear();  // a points widget becomes one colour
  commit(std::move(widgets));
}

void TfEditor::setOpacity(int i, double opacity) {
  checkIndex(i);
  std::vector<Widget> widgets = tf_.widgets();
  widgets[std::size_t(i)].opacity = std::clamp(opacity, 0.0, 1.0);
  commit(std::move(widgets));
}

void TfEditor::setLabel(int i, const std::string& label) {
  checkIndex(i);
  std::vector<Widget> widgets = tf_.widgets();
  const std::string canonical = canonicalLabel(label);
  widgets[std::size_t(i)].label = isVocabularyLabel(canonical) ? canonical : label;
  commit(std::move(widgets));
}

void TfEditor::applyPreset(const std::string& name) {
  TransferFunction p = presetTransferFunction(name);
  if (p.is2D()) throw Error("preset '" + name + "' is 2D; the editor edits 1D functions");
  replace(std::move(p));
}

void TfEditor::load(const std::filesystem::path& path) {
  TransferFunction t = loadTransferFunction(path);
  if (t.is2D())
    throw Error(path.string() + ": a 2D transfer function; the editor edits 1D functions");
  replace(t);
  saved_ = std::move(t);
  lastFile_ = path.string();
}

void TfEditor::save(const std::filesystem::path& path) {
  saveTransferFunction(tf_, path);
  saved_ = tf_;
  lastFile_ = path.string();
}

void TfEditor::beginDrag() {
  dragging_ = true;
  dragRecorded_ = false;
}

void TfEditor::endDrag() {
  dragging_ = false;
  dragRecorded_ = false;
}

bool TfEditor::undo() {
  if (undo_.empty()) return false;
  endDrag();
  redo_.push_back(std::move(tf_));
  tf_ = std::move(undo_.back());
  undo_.pop_back();
  ++revision_;
  return true;
}

bool TfEditor::redo() {
  if (redo_.empty()) return false;
  endDrag();
  undo_.push_back(std::move(tf_));
  tf_ = std::move(redo_.back());
  redo_.pop_back();
  ++revision_;
  return true;
}

glm::dvec2 TfEditor::edges(int i) const {
  checkIndex(i);
  const Widget& w = tf_.widgets()[std::size_t(i)];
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
  const Widget& w = tf_.widgets().at(std::size_t(std::max(i, 0)));
  if (w.shape == WidgetShape::Gaussian) return w.p[0];
  if (w.shape == WidgetShape::Trapezoid) return 0.5 * (w.p[1] + w.p[2]);
  const glm::dvec2 e = edges(i);
  return 0.5 * (e.x + e.y);
}

TfHit TfEditor::hit(double value, double opacity, double valueTolerance,
                    double opacityTolerance) const {
  // Topmost first: higher z, then later in the list.
  std::vector<int> order(tf_.widgets().size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = int(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return tf_.widgets()[std::size_t(a)].z > tf_.widgets()[std::size_t(b)].z ||
           (tf_.widgets()[std::size_t(a)].z == tf_.widgets()[std::size_t(b)].z && a > b);
  });
  for (int i : order) {
    const Widget& w = tf_.widgets()[std::size_t(i)];
    const glm::dvec2 e = edges(i);
    if (opacity <= w.opacity + opacityTolerance && opacity >= -opacityTolerance) {
      if (std::abs(value - e.x) <= valueTolerance) return {i, TfHandle::LeftEdge};
      if (std::abs(value - e.y) <= valueTolerance) return {i, TfHandle::RightEdge};
    }
  }
  for (int i : order) {
    const Widget& w = tf_.widgets()[std::size_t(i)];
    const bool atCentre = std::abs(value - centre(i)) <= valueTolerance &&
                          std::abs(opacity - w.opacity) <= opacityTolerance;
    const glm::dvec2 e = edges(i);
    const bool under = value >= e.x && value <= e.y && opacity >= -opacityTolerance &&
                       opacity <= w.opacity * w.shapeAt(value) + opacityTolerance;
    if (atCentre || under) return {i, TfHandle::Body};
  }
  return {};
}

}  // namespace easel
