#include "app/viewer/tf_editor_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "data/error.h"
#include "data/value_gradient_histogram.h"

namespace easel {

namespace {

constexpr double kOutOfReach = std::numeric_limits<double>::infinity();

}  // namespace

TfCanvas2D canvasFor(const Volume& v, const TransferFunction& tf) {
  const bool gradient = !tf.is2D() || tf.axes() == WidgetAxes::ValueGradient;
  return canvasFor(v, tf, gradient ? maxGradientMagnitude(v) : 0.0);
}

TfCanvas2D canvasFor(const Volume& v, const TransferFunction& tf, double maxGradient) {
  TfCanvas2D c;
  c.axes = tf.is2D() ? tf.axes() : WidgetAxes::ValueGradient;
  const ValueRange x = v.channelRange(0);
  c.x = {x.min, x.max};
  if (c.axes == WidgetAxes::TwoChannels && v.components() >= 2) {
    const ValueRange y = v.channelRange(1);
    c.y = {y.min, y.max};
  } else {
    c.y = {0.0, maxGradient};
  }
  if (tf.is2D() && !tf.widgets().empty()) {
    const glm::dvec2 wx = tf.valueDomain(), wy = tf.yDomain();
    c.x = {std::min(c.x.x, wx.x), std::max(c.x.y, wx.y)};
    c.y = {std::min(c.y.x, wy.x), std::max(c.y.y, wy.y)};
  }
  if (c.axes == WidgetAxes::ValueGradient) c.y.x = 0.0;  // a magnitude: a cut below 0 is none
  return c;
}

TfEditor2D::TfEditor2D(TransferFunction tf, TfCanvas2D canvas, std::size_t undoDepth)
    : TfEditor(std::move(tf), usableRange(canvas.x), undoDepth, Canvas2D{}), canvas_(canvas) {
  if (canvas_.axes == WidgetAxes::Value)
    throw Error("the 2D transfer-function editor needs 2D axes (value-gradient, two-channels)");
  canvas_.x = usableRange(canvas_.x);
  canvas_.y = usableRange(canvas_.y);
  if (const std::string why = whyNot(this->tf()); !why.empty())
    throw Error("the 2D transfer-function editor: '" + this->tf().name() + "' " + why);
}

std::string TfEditor2D::whyNot(const TransferFunction& t) const {
  if (!t.is2D())
    return t.widgets().empty() ? std::string()
                               : std::string(
                                     "is a 1D transfer function; this editor edits 2D "
                                     "functions over ") +
                                     axesName(canvas_.axes);
  if (t.axes() != canvas_.axes)
    return std::string("is 2D over ") + axesName(t.axes()) + "; this editor's canvas is over " +
           axesName(canvas_.axes);
  return {};
}

int TfEditor2D::addWidget(WidgetShape shape, double x, double y, double opacity) {
  if (!isShape2D(shape))
    throw Error(std::string("the 2D editor adds 2D shapes (ellipse, rectangle, triangle), not ") +
                shapeName(shape));
  if (!std::isfinite(x) || !std::isfinite(y)) throw Error("a widget's position must be finite");
  const double w = 0.1 * (canvas_.x.y - canvas_.x.x), h = 0.1 * (canvas_.y.y - canvas_.y.x);
  Widget n;
  n.shape = shape;
  n.axes = canvas_.axes;
  switch (shape) {
    case WidgetShape::Ellipse:
      n.p = {x, y, 0.5 * w, 0.5 * h};
      break;
    case WidgetShape::Rectangle:
      n.p = {x - 0.5 * w, x + 0.5 * w, y - 0.5 * h, y + 0.5 * h};
      break;
    default:  // triangle
      n.p = {x, 0.5 * w, y - 0.5 * h, y + 0.5 * h};
  }
  return appendWidget(std::move(n), opacity);
}

void TfEditor2D::move(int i, double dx, double dy) {
  checkIndex(i);
  std::vector<Widget> widgets = tf().widgets();
  Widget& w = widgets[std::size_t(i)];
  switch (w.shape) {
    case WidgetShape::Ellipse:
      w.p[0] += dx;
      w.p[1] += dy;
      break;
    case WidgetShape::Rectangle:
      w.p[0] += dx;
      w.p[1] += dx;
      w.p[2] += dy;
      w.p[3] += dy;
      break;
    case WidgetShape::Triangle:
      // Its apex is fixed at y = 0: the top stays above it.
      dy = std::max(dy, minHeight() - w.p[3]);
      w.p[0] += dx;
      w.p[2] += dy;
      w.p[3] += dy;
      break;
    default:
      throw Error("the 2D editor moves 2D widgets only");
  }
  commit(std::move(widgets));
}

void TfEditor2D::resize(int i, TfHandle handle, double d) {
  checkIndex(i);
  if (handle == TfHandle::None || handle == TfHandle::Body)
    throw Error("a widget is resized by its left, right, top or bottom edge");
  std::vector<Widget> widgets = tf().widgets();
  Widget& w = widgets[std::size_t(i)];
  auto& p = w.p;
  const double mw = minWidth(), mh = minHeight();
  const bool left = handle == TfHandle::LeftEdge, right = handle == TfHandle::RightEdge;
  const bool top = handle == TfHandle::TopEdge;
  switch (w.shape) {
    case WidgetShape::Ellipse:  // about its centre: the dragged edge follows the pointer
      if (left || right)
        p[2] = std::max(p[2] + (left ? -d : d), 0.5 * mw);
      else
        p[3] = std::max(p[3] + (top ? d : -d), 0.5 * mh);
      break;
    case WidgetShape::Rectangle:
      if (left) p[0] = std::min(p[0] + d, p[1] - mw);
      if (right) p[1] = std::max(p[1] + d, p[0] + mw);
      if (top) p[3] = std::max(p[3] + d, p[2] + mh);
      if (handle == TfHandle::BottomEdge) p[2] = std::min(p[2] + d, p[3] - mh);
      break;
    case WidgetShape::Triangle:
      if (left || right) {
        p[1] = std::max(p[1] + (left ? -d : d), 0.5 * mw);
      } else if (top) {
        p[3] = std::max(p[3] + d, std::max(p[2], 0.0) + mh);
      } else {
        // Below the apex a cut changes nothing: the edge starts from where it is drawn.
        p[2] = std::min(std::max(p[2], 0.0) + d, p[3] - mh);
      }
      break;
    default:
      throw Error("the 2D editor resizes 2D widgets only");
  }
  commit(std::move(widgets));
}

glm::dvec4 TfEditor2D::bounds(int i) const {
  checkIndex(i);
  const Widget& w = tf().widgets()[std::size_t(i)];
  const auto& p = w.p;
  switch (w.shape) {
    case WidgetShape::Ellipse:
      return {p[0] - p[2], p[0] + p[2], p[1] - p[3], p[1] + p[3]};
    case WidgetShape::Triangle:
      return {p[0] - p[1], p[0] + p[1], std::max(p[2], 0.0), p[3]};
    default:
      return {p[0], p[1], p[2], p[3]};
  }
}

glm::dvec2 TfEditor2D::edges(int i) const {
  const glm::dvec4 b = bounds(i);
  return {b.x, b.y};
}

glm::dvec2 TfEditor2D::centre(int i) const {
  const glm::dvec4 b = bounds(i);
  return {0.5 * (b.x + b.y), 0.5 * (b.z + b.w)};
}

bool TfEditor2D::inside(int i, double x, double y) const {
  checkIndex(i);
  const Widget& w = tf().widgets()[std::size_t(i)];
  const auto& p = w.p;
  switch (w.shape) {
    case WidgetShape::Ellipse: {
      const double u = (x - p[0]) / p[2], v = (y - p[1]) / p[3];
      return u * u + v * v <= 1.0;
    }
    case WidgetShape::Triangle:
      return y >= std::max(p[2], 0.0) && y <= p[3] && y > 0.0 &&
             std::abs(x - p[0]) <= p[1] * y / p[3];
    default:
      return x >= p[0] && x <= p[1] && y >= p[2] && y <= p[3];
  }
}

double TfEditor2D::edgeDistance(int i, TfHandle h, double x, double y, double tx, double ty) const {
  const Widget& w = tf().widgets()[std::size_t(i)];
  const auto& p = w.p;
  const glm::dvec4 b = bounds(i);
  if (w.shape == WidgetShape::Ellipse) {
    // The outline point in the pointer's direction; the handle is the quadrant it lies in.
    const double u = (x - p[0]) / p[2], v = (y - p[1]) / p[3], r = std::hypot(u, v);
    if (!(r > 1e-12)) return kOutOfReach;
    const TfHandle quadrant = std::abs(u) >= std::abs(v)
                                  ? (u < 0.0 ? TfHandle::LeftEdge : TfHandle::RightEdge)
                                  : (v < 0.0 ? TfHandle::BottomEdge : TfHandle::TopEdge);
    if (quadrant != h) return kOutOfReach;
    return std::hypot((x - (p[0] + p[2] * u / r)) / tx, (y - (p[1] + p[3] * v / r)) / ty);
  }
  const bool side = h == TfHandle::LeftEdge || h == TfHandle::RightEdge;
  if (side) {
    if (y < b.z - ty || y > b.w + ty) return kOutOfReach;
    double ex = h == TfHandle::LeftEdge ? b.x : b.y;
    if (w.shape == WidgetShape::Triangle) {  // its slanted side at the pointer's height
      const double half = p[1] * std::clamp(y, b.z, b.w) / p[3];
      ex = h == TfHandle::LeftEdge ? p[0] - half : p[0] + half;
    }
    return std::abs(x - ex) / tx;
  }
  const double ey = h == TfHandle::TopEdge ? b.w : b.z;
  double lo = b.x, hi = b.y;
  if (w.shape == WidgetShape::Triangle) {
    const double half = p[1] * ey / p[3];
    lo = p[0] - half;
    hi = p[0] + half;
  }
  if (x < lo - tx || x > hi + tx) return kOutOfReach;
  return std::abs(y - ey) / ty;
}

TfHit TfEditor2D::hit(double x, double y, double xTolerance, double yTolerance) const {
  const std::vector<int> order = topmostFirst();
  for (int i : order) {
    if (!isShape2D(tf().widgets()[std::size_t(i)].shape)) continue;
    TfHit best{i, TfHandle::None};
    double nearest = 1.0;
    for (TfHandle h :
         {TfHandle::LeftEdge, TfHandle::RightEdge, TfHandle::TopEdge, TfHandle::BottomEdge}) {
      const double d = edgeDistance(i, h, x, y, xTolerance, yTolerance);
      if (d <= nearest) {
        nearest = d;
        best.handle = h;
      }
    }
    if (best.handle != TfHandle::None) return best;
  }
  for (int i : order) {
    if (!isShape2D(tf().widgets()[std::size_t(i)].shape)) continue;
    const glm::dvec2 c = centre(i);
    if (inside(i, x, y) || (std::abs(x - c.x) <= xTolerance && std::abs(y - c.y) <= yTolerance))
      return {i, TfHandle::Body};
  }
  return {};
}

}  // namespace easel
