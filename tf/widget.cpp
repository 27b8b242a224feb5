#include "tf/widget.h"

#include <algorithm>
#include <cmath>

#include "data/enum_names.h"
#include "data/error.h"

namespace easel {

namespace {
struct ShapeInfo {
  WidgetShape shape;
  const char* name;
  int parameters;
  bool is2D;
};
constexpr ShapeInfo kShapes[] = {
    {WidgetShape::Trapezoid, "trapezoid", 4, false}, {WidgetShape::Gaussian, "gaussian", 2, false},
    {WidgetShape::Ramp, "ramp", 2, false},           {WidgetShape::Box, "box", 2, false},
    {WidgetShape::Points, "points", 0, false},       {WidgetShape::Ellipse, "ellipse", 4, true},
    {WidgetShape::Rectangle, "rectangle", 4, true},  {WidgetShape::Triangle, "triangle", 4, true},
};
const ShapeInfo& info(WidgetShape s) {
  for (const auto& i : kShapes)
    if (i.shape == s) return i;
  return kShapes[0];
}

// Rising edge from 0 at a to 1 at b; a == b is a step (a value exactly at the edge is inside).
double rise(double x, double a, double b) {
  if (x < a) return 0.0;
  if (x >= b) return 1.0;
  return (x - a) / (b - a);
}

// Linear interpolation through (value, y) points; values outside hold the end values.
template <class P, class Get>
auto piecewise(const std::vector<P>& pts, double x, Get get) {
  using T = decltype(get(pts.front()));
  if (x <= pts.front().value) return get(pts.front());
  if (x >= pts.back().value) return get(pts.back());
  const auto it = std::upper_bound(pts.begin(), pts.end(), x,
                                   [](double v, const P& q) { return v < q.value; });
  const P& b = *it;
  const P& a = *(it - 1);
  const double span = b.value - a.value;
  if (span <= 0.0) return get(b);
  const double t = (x - a.value) / span;
  return T(get(a) + (get(b) - get(a)) * t);
}

double pointsPeak(const std::vector<OpacityPoint>& pts) {
  double m = 0.0;
  for (const auto& q : pts) m = std::max(m, q.opacity);
  return m;
}
}  // namespace

const char* shapeName(WidgetShape s) { return info(s).name; }
bool isShape2D(WidgetShape s) { return info(s).is2D; }
int shapeParameterCount(WidgetShape s) { return info(s).parameters; }

bool shapeFromName(const std::string& name, WidgetShape* out) {
  for (const auto& i : kShapes)
    if (name == i.name) {
      *out = i.shape;
      return true;
    }
  return false;
}

std::vector<std::string> shapeNames() {
  std::vector<std::string> n;
  for (const auto& i : kShapes) n.push_back(i.name);
  return n;
}

const char* axesName(WidgetAxes a) {
  switch (a) {
    case WidgetAxes::Value: return "value";
    case WidgetAxes::ValueGradient: return "value-gradient";
    case WidgetAxes::TwoChannels: return "two-channels";
  }
  return "value";
}

bool axesFromName(const std::string& name, WidgetAxes* out) {
  const auto a = enumFromName(
      name, {WidgetAxes::Value, WidgetAxes::ValueGradient, WidgetAxes::TwoChannels}, axesName);
  if (a) *out = *a;
  return a.has_value();
}

bool Widget::is2D() const { return isShape2D(shape); }

double Widget::shapeAt(double x, double y) const {
  switch (shape) {
    case WidgetShape::Trapezoid:
      if (x < p[0] || x > p[3]) return 0.0;
      if (x < p[1]) return rise(x, p[0], p[1]);
      if (x <= p[2]) return 1.0;
      return 1.0 - rise(x, p[2], p[3]);
    case WidgetShape::Gaussian: {
      const double d = (x - p[0]) / p[1];
      if (std::abs(d) > kGaussianCutSigmas) return 0.0;
      return std::exp(-0.5 * d * d);
    }
    case WidgetShape::Ramp: return rise(x, p[0], p[1]);
    case WidgetShape::Box: return (x >= p[0] && x <= p[1]) ? 1.0 : 0.0;
    case WidgetShape::Points: {
      const double peak = pointsPeak(opacityPoints);
      if (peak <= 0.0) return 0.0;
      return pointsOpacity(x) / peak;
    }
    case WidgetShape::Ellipse: {
      const double dx = (x - p[0]) / p[2], dy = (y - p[1]) / p[3];
      return std::max(0.0, 1.0 - (dx * dx + dy * dy));
    }
    case WidgetShape::Rectangle:
      return (x >= p[0] && x <= p[1] && y >= p[2] && y <= p[3]) ? 1.0 : 0.0;
    case WidgetShape::Triangle: {
      if (y < p[2] || y > p[3] || y <= 0.0) return 0.0;
      const double half = p[1] * y / p[3];
      const double d = std::abs(x - p[0]);
      return d >= half ? 0.0 : 1.0 - d / half;
    }
  }
  return 0.0;
}

double Widget::opacityAt(double x, double y) const {
  if (!enabled || role != WidgetRole::Visual) return 0.0;
  if (shape == WidgetShape::Points)
    return opacity * pointsOpacity(x);
  return opacity * shapeAt(x, y);
}

glm::dvec3 Widget::colourAt(double x) const {
  if (shape != WidgetShape::Points || colourPoints.empty()) return colour;
  return piecewise(colourPoints, x, [](const ColourPoint& q) { return q.rgb; });
}

glm::dvec2 Widget::keyRange() const {
  switch (shape) {
    case WidgetShape::Trapezoid: return {p[0], p[3]};
    case WidgetShape::Gaussian:
      return {p[0] - kGaussianCutSigmas * p[1], p[0] + kGaussianCutSigmas * p[1]};
    case WidgetShape::Ramp:
    case WidgetShape::Box: return {p[0], p[1]};
    case WidgetShape::Points: {
      double lo = opacityPoints.front().value, hi = opacityPoints.back().value;
      if (!colourPoints.empty()) {
        lo = std::min(lo, colourPoints.front().value);
        hi = std::max(hi, colourPoints.back().value);
      }
      return {lo, hi};
    }
    case WidgetShape::Ellipse: return {p[0] - p[2], p[0] + p[2]};
    case WidgetShape::Rectangle: return {p[0], p[1]};
    case WidgetShape::Triangle: return {p[0] - p[1], p[0] + p[1]};
  }
  return {0.0, 0.0};
}

glm::dvec2 Widget::yRange() const {
  switch (shape) {
    case WidgetShape::Ellipse: return {p[1] - p[3], p[1] + p[3]};
    case WidgetShape::Rectangle: return {p[2], p[3]};
    case WidgetShape::Triangle: return {p[2], p[3]};
    default: return {0.0, 0.0};
  }
}

double Widget::maxShape(double x0, double x1) const {
  if (x1 < x0) std::swap(x0, x1);
  switch (shape) {
    case WidgetShape::Trapezoid:
    case WidgetShape::Gaussian:
    case WidgetShape::Ellipse:
    case WidgetShape::Triangle: {
      // Unimodal along x with the top at `top`: the maximum over an interval is at the point
      // of the interval nearest to it.
      const double top = shape == WidgetShape::Trapezoid ? std::clamp(x0, p[1], p[2]) : p[0];
      const double x = std::clamp(top, x0, x1);
      if (shape == WidgetShape::Ellipse) return shapeAt(x, p[1]);
      if (shape == WidgetShape::Triangle) return shapeAt(x, p[3]);
      return shapeAt(x);
    }
    case WidgetShape::Ramp: return rise(x1, p[0], p[1]);
    case WidgetShape::Box:
    case WidgetShape::Rectangle: {
      const glm::dvec2 r = keyRange();
      return (x1 >= r.x && x0 <= r.y) ? 1.0 : 0.0;
    }
    case WidgetShape::Points: {
      // Every point inside counts with its own opacity: at a step (two points at one value)
      // shapeAt returns one side only, and the other side is as close as one likes.
      const double peak = pointsPeak(opacityPoints);
      if (peak <= 0.0) return 0.0;
      double m = std::max(shapeAt(x0), shapeAt(x1));
      for (const auto& q : opacityPoints)
        if (q.value >= x0 && q.value <= x1) m = std::max(m, q.opacity / peak);
      return m;
    }
  }
  return 1.0;
}

double Widget::pointsOpacity(double x) const {
  if (shape != WidgetShape::Points || opacityPoints.empty()) return 0.0;
  return piecewise(opacityPoints, x, [](const OpacityPoint& q) { return q.opacity; });
}

double Widget::maxOpacity(double x0, double x1) const {
  if (!enabled || role != WidgetRole::Visual) return 0.0;
  if (shape != WidgetShape::Points) return opacity * maxShape(x0, x1);
  // From the points' own opacities, as opacityAt computes them (no normalisation round trip,
  // which could land one ulp below the value it bounds).
  if (x1 < x0) std::swap(x0, x1);
  auto at = [&](double x) {
    return pointsOpacity(x);
  };
  double m = std::max(at(x0), at(x1));
  for (const auto& q : opacityPoints)
    if (q.value >= x0 && q.value <= x1) m = std::max(m, q.opacity);
  return opacity * m;
}

void Widget::validate(const std::string& where) const {
  auto bad = [&](const std::string& what) { throw Error(where + ": " + what); };
  const int n = shapeParameterCount(shape);
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(p[std::size_t(i)]))
      bad(std::string(shapeName(shape)) + " parameter " + std::to_string(i) + " is not finite");
  if (!(opacity >= 0.0 && opacity <= 1.0)) bad("opacity must be in [0, 1]");
  for (int c = 0; c < 3; ++c)
    if (!(colour[c] >= 0.0 && colour[c] <= 1.0)) bad("colour must be in [0, 1]");
  if (is2D() && axes == WidgetAxes::Value)
    bad(std::string("a 2D ") + shapeName(shape) + " needs axes 'value-gradient' or 'two-channels'");
  if (!is2D() && axes != WidgetAxes::Value)
    bad(std::string("a 1D ") + shapeName(shape) + " widget has axes 'value', not '" +
        axesName(axes) + "'");
  auto ordered = [&](int a, int b, const char* what) {
    if (p[std::size_t(a)] > p[std::size_t(b)]) bad(std::string(shapeName(shape)) + ": " + what);
  };
  switch (shape) {
    case WidgetShape::Trapezoid:
      ordered(0, 1, "control values are inverted (x0 > x1)");
      ordered(1, 2, "control values are inverted (x1 > x2)");
      ordered(2, 3, "control values are inverted (x2 > x3)");
      if (!(p[3] > p[0])) bad("trapezoid has zero width (x0 == x3)");
      break;
    case WidgetShape::Gaussian:
      if (!(p[1] > 0.0)) bad("gaussian width (sigma) must be > 0");
      break;
    case WidgetShape::Ramp:
    case WidgetShape::Box:
      ordered(0, 1, "lo > hi (inverted)");
      if (!(p[1] > p[0])) bad(std::string(shapeName(shape)) + " has zero width (lo == hi)");
      break;
    case WidgetShape::Points:
      if (opacityPoints.empty()) bad("points widget has no opacity points");
      for (std::size_t i = 0; i < opacityPoints.size(); ++i) {
        const auto& q = opacityPoints[i];
        if (!std::isfinite(q.value)) bad("opacity point " + std::to_string(i) + " is not finite");
        if (!(q.opacity >= 0.0 && q.opacity <= 1.0))
          bad("opacity point " + std::to_string(i) + " has opacity outside [0, 1]");
        if (i > 0 && q.value < opacityPoints[i - 1].value)
          bad("opacity point values must not decrease (point " + std::to_string(i) + ")");
      }
      for (std::size_t i = 0; i < colourPoints.size(); ++i) {
        const auto& q = colourPoints[i];
        if (!std::isfinite(q.value)) bad("colour point " + std::to_string(i) + " is not finite");
        for (int c = 0; c < 3; ++c)
          if (!(q.rgb[c] >= 0.0 && q.rgb[c] <= 1.0))
            bad("colour point " + std::to_string(i) + " has colour outside [0, 1]");
        if (i > 0 && q.value < colourPoints[i - 1].value)
          bad("colour point values must not decrease (point " + std::to_string(i) + ")");
      }
      break;
    case WidgetShape::Ellipse:
      if (!(p[2] > 0.0 && p[3] > 0.0)) bad("ellipse radii must be > 0");
      break;
    case WidgetShape::Rectangle:
      ordered(0, 1, "x0 > x1 (inverted)");
      ordered(2, 3, "y0 > y1 (inverted)");
      if (!(p[1] > p[0] && p[3] > p[2])) bad("rectangle has zero width or height");
      break;
    case WidgetShape::Triangle:
      if (!(p[1] > 0.0)) bad("triangle half-width must be > 0");
      if (!(p[3] > 0.0)) bad("triangle top y1 must be > 0");
      ordered(2, 3, "y0 > y1 (inverted)");
      if (!(p[3] > p[2])) bad("triangle has zero height (y0 == y1)");
      break;
  }
}

}  // namespace easel
