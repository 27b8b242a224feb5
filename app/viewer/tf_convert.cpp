#include "app/viewer/tf_convert.h"

#include <cmath>

#include "data/error.h"

namespace easel {

namespace {

// The widget `from` would be with another shape over `p`: its look and meaning kept.
Widget reshaped(const Widget& from, WidgetShape shape, WidgetAxes axes, std::array<double, 4> p) {
  Widget w;
  w.shape = shape;
  w.axes = axes;
  w.p = p;
  w.colour = from.shape == WidgetShape::Points
                 ? from.colourAt(0.5 * (from.keyRange().x + from.keyRange().y))
                 : from.colour;
  // A points widget's opacity scales its points: its peak is what the box keeps.
  w.opacity = from.shape == WidgetShape::Points
                  ? from.maxOpacity(from.keyRange().x, from.keyRange().y)
                  : from.opacity;
  w.label = from.label;
  w.enabled = from.enabled;
  w.z = from.z;
  w.role = from.role;
  return w;
}

TransferFunction withWidgets(const TransferFunction& tf, std::vector<Widget> widgets) {
  TransferFunction out(std::move(widgets), tf.combineRule(), tf.name());
  out.opacityUnitDistance = tf.opacityUnitDistance;
  out.conditions = tf.conditions;
  return out;
}

// Where a 1D widget is at least half its peak: what a box of its opacity stands for. A ramp
// holds its peak above its top, to the end of the values.
glm::dvec2 halfPeakRange(const Widget& w, const glm::dvec2& values) {
  switch (w.shape) {
    case WidgetShape::Trapezoid:
      return {0.5 * (w.p[0] + w.p[1]), 0.5 * (w.p[2] + w.p[3])};
    case WidgetShape::Gaussian: {
      const double h = std::sqrt(2.0 * std::log(2.0)) * w.p[1];
      return {w.p[0] - h, w.p[0] + h};
    }
    case WidgetShape::Ramp:
      return {0.5 * (w.p[0] + w.p[1]), std::max(values.y, w.p[1])};
    default:
      return w.keyRange();
  }
}

// A key range with a width (a box of zero width is refused): a sliver around its value.
glm::dvec2 widened(glm::dvec2 r) {
  if (r.y > r.x) return r;
  const double h = std::max(1e-3, 1e-3 * std::abs(r.x));
  return {r.x - h, r.x + h};
}

}  // namespace

TransferFunction toValueGradient(const TransferFunction& tf, const glm::dvec2& values,
                                 double maxGradient) {
  if (tf.is2D()) throw Error("the function is 2D already");
  if (!(maxGradient > 0.0) || !std::isfinite(maxGradient))
    throw Error("the largest gradient magnitude must be positive and finite, got " +
                std::to_string(maxGradient));
  std::vector<Widget> widgets;
  for (const Widget& w : tf.widgets()) {
    const glm::dvec2 x = widened(halfPeakRange(w, values));
    widgets.push_back(reshaped(w, WidgetShape::Rectangle, WidgetAxes::ValueGradient,
                               {x.x, x.y, 0.0, maxGradient}));
  }
  return withWidgets(tf, std::move(widgets));
}

TransferFunction toValue(const TransferFunction& tf) {
  if (tf.axes() != WidgetAxes::ValueGradient)
    throw Error("only a function over (value, gradient magnitude) becomes a 1D one");
  std::vector<Widget> widgets;
  for (const Widget& w : tf.widgets()) {
    const glm::dvec2 x = widened(w.keyRange());
    widgets.push_back(reshaped(w, WidgetShape::Box, WidgetAxes::Value, {x.x, x.y, 0.0, 0.0}));
  }
  return withWidgets(tf, std::move(widgets));
}

}  // namespace easel
