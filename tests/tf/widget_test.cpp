// Widgets (tf/widget.h): every 1D and 2D primitive at hand-computed points (inside, on its
// edges, outside), key and y ranges, maxShape against dense sampling, and validate()'s errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "data/error.h"
#include "tf/widget.h"
#include "tests/tf/tf_test_util.h"

namespace easel {
namespace {

constexpr double kTol = 1e-12;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

Widget make(WidgetShape shape, std::array<double, 4> p,
            WidgetAxes axes = WidgetAxes::Value) {
  Widget w;
  w.shape = shape;
  w.axes = axes;
  w.p = p;
  return w;
}
Widget trapezoid(double a, double b, double c, double d) {
  return make(WidgetShape::Trapezoid, {a, b, c, d});
}
Widget gaussian(double centre, double sigma) {
  return make(WidgetShape::Gaussian, {centre, sigma, 0, 0});
}
Widget ramp(double lo, double hi) { return make(WidgetShape::Ramp, {lo, hi, 0, 0}); }
Widget box(double lo, double hi) { return make(WidgetShape::Box, {lo, hi, 0, 0}); }
Widget points(std::vector<OpacityPoint> o, std::vector<ColourPoint> c = {}) {
  Widget w;
  w.shape = WidgetShape::Points;
  w.opacityPoints = std::move(o);
  w.colourPoints = std::move(c);
  return w;
}
Widget ellipse(double cx, double cy, double rx, double ry) {
  return make(WidgetShape::Ellipse, {cx, cy, rx, ry}, WidgetAxes::ValueGradient);
}
Widget rectangle(double x0, double x1, double y0, double y1) {
  return make(WidgetShape::Rectangle, {x0, x1, y0, y1}, WidgetAxes::ValueGradient);
}
Widget triangle(double x, double halfWidth, double y0, double y1) {
  return make(WidgetShape::Triangle, {x, halfWidth, y0, y1}, WidgetAxes::ValueGradient);
}

using test::errorOf;

// ---------------------------------------------------------------------------------------------
// 1D primitives

TEST(WidgetShape1D, TrapezoidKnownAnswers) {
  const Widget w = trapezoid(0, 10, 20, 40);
  EXPECT_FALSE(w.is2D());
  EXPECT_EQ(w.shapeAt(-1), 0.0);
  EXPECT_EQ(w.shapeAt(0), 0.0);      // foot of the rising edge
  EXPECT_EQ(w.shapeAt(2.5), 0.25);
  EXPECT_EQ(w.shapeAt(5), 0.5);
  EXPECT_EQ(w.shapeAt(10), 1.0);     // shoulder
  EXPECT_EQ(w.shapeAt(15), 1.0);
  EXPECT_EQ(w.shapeAt(20), 1.0);     // shoulder
  EXPECT_EQ(w.shapeAt(30), 0.5);
  EXPECT_EQ(w.shapeAt(35), 0.25);
  EXPECT_EQ(w.shapeAt(40), 0.0);     // foot of the falling edge
  EXPECT_EQ(w.shapeAt(41), 0.0);
  EXPECT_EQ(w.shapeAt(-1e9), 0.0);
  EXPECT_EQ(w.shapeAt(1e9), 0.0);
  // The shape ignores y for a 1D widget.
  EXPECT_EQ(w.shapeAt(5, 123.0), 0.5);
}

TEST(WidgetShape1D, TrapezoidWithVerticalEdges) {
  // x0 == x1 and x2 == x3: a box-like trapezoid whose edges are steps; the edge value is inside.
  const Widget w = trapezoid(10, 10, 20, 20);
  EXPECT_EQ(w.shapeAt(9.999), 0.0);
  EXPECT_EQ(w.shapeAt(10), 1.0);
  EXPECT_EQ(w.shapeAt(15), 1.0);
  EXPECT_EQ(w.shapeAt(20), 1.0);
  EXPECT_EQ(w.shapeAt(20.001), 0.0);
  // Vertical left edge, sloped right edge.
  const Widget left = trapezoid(0, 0, 0, 10);
  EXPECT_EQ(left.shapeAt(-1e-9), 0.0);
  EXPECT_EQ(left.shapeAt(0), 1.0);
  EXPECT_EQ(left.shapeAt(5), 0.5);
  EXPECT_EQ(left.shapeAt(10), 0.0);
  // Sloped left edge, vertical right edge.
  const Widget right = trapezoid(0, 10, 10, 10);
  EXPECT_EQ(right.shapeAt(5), 0.5);
  EXPECT_EQ(right.shapeAt(10), 1.0);
  EXPECT_EQ(right.shapeAt(10.000001), 0.0);
  EXPECT_NO_THROW(w.validate("w"));
  EXPECT_NO_THROW(left.validate("w"));
  EXPECT_NO_THROW(right.validate("w"));
}

TEST(WidgetShape1D, GaussianKnownAnswersAndFourSigmaCut) {
  const Widget w = gaussian(100, 10);
  EXPECT_EQ(w.shapeAt(100), 1.0);
  EXPECT_NEAR(w.shapeAt(110), std::exp(-0.5), kTol);  // one sigma
  EXPECT_NEAR(w.shapeAt(90), std::exp(-0.5), kTol);
  EXPECT_NEAR(w.shapeAt(120), std::exp(-2.0), kTol);  // two sigma
  EXPECT_NEAR(w.shapeAt(70), std::exp(-4.5), kTol);   // three sigma
  // Exactly at the cut it is still the Gaussian; beyond it, zero.
  EXPECT_NEAR(w.shapeAt(140), std::exp(-8.0), kTol);
  EXPECT_NEAR(w.shapeAt(60), std::exp(-8.0), kTol);
  EXPECT_EQ(w.shapeAt(140.001), 0.0);
  EXPECT_EQ(w.shapeAt(59.999), 0.0);
  EXPECT_EQ(w.shapeAt(1e6), 0.0);
  EXPECT_EQ(kGaussianCutSigmas, 4.0);
  // exp(-8) is under a tenth of one 8-bit level, as the header promises.
  EXPECT_LT(std::exp(-0.5 * kGaussianCutSigmas * kGaussianCutSigmas), 0.1 / 255.0);
}

TEST(WidgetShape1D, RampKnownAnswers) {
  const Widget w = ramp(0, 100);
  EXPECT_EQ(w.shapeAt(-1), 0.0);
  EXPECT_EQ(w.shapeAt(0), 0.0);
  EXPECT_EQ(w.shapeAt(25), 0.25);
  EXPECT_EQ(w.shapeAt(50), 0.5);
  EXPECT_EQ(w.shapeAt(100), 1.0);
  EXPECT_EQ(w.shapeAt(101), 1.0);  // held above hi
  EXPECT_EQ(w.shapeAt(1e9), 1.0);
}

TEST(WidgetShape1D, BoxKnownAnswers) {
  const Widget w = box(-5, 5);
  EXPECT_EQ(w.shapeAt(-5.0001), 0.0);
  EXPECT_EQ(w.shapeAt(-5), 1.0);  // both edges are inside
  EXPECT_EQ(w.shapeAt(0), 1.0);
  EXPECT_EQ(w.shapeAt(5), 1.0);
  EXPECT_EQ(w.shapeAt(5.0001), 0.0);
}

TEST(WidgetShape1D, PointsShapeIsNormalisedOpacityIsNot) {
  Widget w = points({{0, 0.0}, {10, 0.5}, {20, 0.25}},
                    {{0, {1, 0, 0}}, {20, {0, 0, 1}}});
  w.opacity = 0.8;
  // Shape: the points' opacity divided by their peak (0.5), held beyond the ends.
  EXPECT_EQ(w.shapeAt(-10), 0.0);
  EXPECT_EQ(w.shapeAt(0), 0.0);
  EXPECT_EQ(w.shapeAt(5), 0.5);
  EXPECT_EQ(w.shapeAt(10), 1.0);
  EXPECT_EQ(w.shapeAt(15), 0.75);
  EXPECT_EQ(w.shapeAt(20), 0.5);
  EXPECT_EQ(w.shapeAt(30), 0.5);
  // Opacity: `opacity` times the points' own opacity (not normalised).
  EXPECT_NEAR(w.opacityAt(10), 0.8 * 0.5, kTol);
  EXPECT_NEAR(w.opacityAt(15), 0.8 * 0.375, kTol);
  EXPECT_NEAR(w.opacityAt(100), 0.8 * 0.25, kTol);
  // Colour: piecewise linear through the colour points, clamped.
  const glm::dvec3 c5 = w.colourAt(5);
  EXPECT_NEAR(c5.r, 0.75, kTol);
  EXPECT_NEAR(c5.g, 0.0, kTol);
  EXPECT_NEAR(c5.b, 0.25, kTol);
  EXPECT_EQ(w.colourAt(-1), glm::dvec3(1, 0, 0));
  EXPECT_EQ(w.colourAt(25), glm::dvec3(0, 0, 1));
  // Without colour points, the widget's colour.
  Widget plain = points({{0, 1.0}, {1, 1.0}});
  plain.colour = {0.25, 0.5, 0.75};
  EXPECT_EQ(plain.colourAt(0.5), glm::dvec3(0.25, 0.5, 0.75));
  // All-zero points: a zero shape, not 0/0.
  const Widget zero = points({{0, 0.0}, {10, 0.0}});
  EXPECT_EQ(zero.shapeAt(5), 0.0);
  EXPECT_EQ(zero.opacityAt(5), 0.0);
}

TEST(WidgetShape1D, ColourOfNonPointsWidgetsIsConstant) {
  Widget w = ramp(0, 1);
  w.colour = {0.1, 0.2, 0.3};
  EXPECT_EQ(w.colourAt(-100), glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(w.colourAt(0.5), glm::dvec3(0.1, 0.2, 0.3));
}

TEST(WidgetOpacity, IsOpacityTimesShapeAndZeroWhenDisabledOrClassifier) {
  Widget w = trapezoid(0, 10, 20, 40);
  w.opacity = 0.5;
  EXPECT_EQ(w.opacityAt(5), 0.25);
  EXPECT_EQ(w.opacityAt(15), 0.5);
  Widget off = w;
  off.enabled = false;
  EXPECT_EQ(off.opacityAt(15), 0.0);
  EXPECT_EQ(off.shapeAt(15), 1.0);  // the shape itself is unaffected
  Widget classifier = w;
  classifier.role = WidgetRole::Classifier;
  classifier.label = "bone";
  EXPECT_EQ(classifier.opacityAt(15), 0.0);
  EXPECT_EQ(classifier.shapeAt(15), 1.0);
}

// ---------------------------------------------------------------------------------------------
// 2D primitives

TEST(WidgetShape2D, EllipseIsOneMinusNormalisedRadiusSquared) {
  const Widget w = ellipse(100, 50, 10, 5);
  EXPECT_TRUE(w.is2D());
  EXPECT_EQ(w.shapeAt(100, 50), 1.0);
  EXPECT_EQ(w.shapeAt(105, 50), 0.75);    // d = 0.5 along x
  EXPECT_EQ(w.shapeAt(95, 50), 0.75);
  EXPECT_EQ(w.shapeAt(100, 52.5), 0.75);  // d = 0.5 along y
  EXPECT_EQ(w.shapeAt(105, 52.5), 0.5);   // d^2 = 0.25 + 0.25
  EXPECT_EQ(w.shapeAt(110, 50), 0.0);     // on the rim
  EXPECT_EQ(w.shapeAt(100, 55), 0.0);
  EXPECT_EQ(w.shapeAt(120, 50), 0.0);     // outside: clamped at 0, not negative
  EXPECT_EQ(w.shapeAt(100, 60), 0.0);
  EXPECT_EQ(w.shapeAt(109, 54), 0.0);     // 0.81 + 0.64 > 1
}

TEST(WidgetShape2D, RectangleIsOneInsideEdgesIncluded) {
  const Widget w = rectangle(0, 10, 20, 30);
  EXPECT_EQ(w.shapeAt(5, 25), 1.0);
  EXPECT_EQ(w.shapeAt(0, 20), 1.0);
  EXPECT_EQ(w.shapeAt(10, 30), 1.0);
  EXPECT_EQ(w.shapeAt(0, 30), 1.0);
  EXPECT_EQ(w.shapeAt(-0.001, 25), 0.0);
  EXPECT_EQ(w.shapeAt(10.001, 25), 0.0);
  EXPECT_EQ(w.shapeAt(5, 19.999), 0.0);
  EXPECT_EQ(w.shapeAt(5, 30.001), 0.0);
}

TEST(WidgetShape2D, TriangleIsKnissArch) {
  // Apex at (100, 0); the half width grows linearly with y, reaching 20 at y1 = 40; cut below
  // y0 = 10; across it a tent: 1 on the axis, 0 at the sides.
  const Widget w = triangle(100, 20, 10, 40);
  // At y1 (half width 20).
  EXPECT_EQ(w.shapeAt(100, 40), 1.0);
  EXPECT_EQ(w.shapeAt(110, 40), 0.5);
  EXPECT_EQ(w.shapeAt(90, 40), 0.5);
  EXPECT_EQ(w.shapeAt(115, 40), 0.25);
  EXPECT_EQ(w.shapeAt(120, 40), 0.0);
  EXPECT_EQ(w.shapeAt(80, 40), 0.0);
  // At y = 20 (half width 10).
  EXPECT_EQ(w.shapeAt(100, 20), 1.0);
  EXPECT_EQ(w.shapeAt(105, 20), 0.5);
  EXPECT_EQ(w.shapeAt(95, 20), 0.5);
  EXPECT_EQ(w.shapeAt(110, 20), 0.0);
  EXPECT_EQ(w.shapeAt(115, 20), 0.0);  // inside at y1, outside at y = 20
  // At y0 = 10 (half width 5; the cut edge is inside).
  EXPECT_EQ(w.shapeAt(100, 10), 1.0);
  EXPECT_EQ(w.shapeAt(102.5, 10), 0.5);
  // Below y0 and above y1: nothing, even on the axis.
  EXPECT_EQ(w.shapeAt(100, 9.999), 0.0);
  EXPECT_EQ(w.shapeAt(100, 5), 0.0);
  EXPECT_EQ(w.shapeAt(100, 0), 0.0);
  EXPECT_EQ(w.shapeAt(100, 40.001), 0.0);
  // An arch that starts at the apex (y0 = 0) is 0 at y = 0 itself (zero half width).
  const Widget full = triangle(0, 10, 0, 10);
  EXPECT_EQ(full.shapeAt(0, 0), 0.0);
  EXPECT_EQ(full.shapeAt(0, 5), 1.0);
  EXPECT_EQ(full.shapeAt(2.5, 5), 0.5);
}

// ---------------------------------------------------------------------------------------------
// Ranges

TEST(WidgetRanges, KeyRangeOfEveryShape) {
  EXPECT_EQ(trapezoid(0, 10, 20, 40).keyRange(), glm::dvec2(0, 40));
  EXPECT_EQ(gaussian(100, 10).keyRange(), glm::dvec2(60, 140));
  EXPECT_EQ(ramp(0, 100).keyRange(), glm::dvec2(0, 100));
  EXPECT_EQ(box(-5, 5).keyRange(), glm::dvec2(-5, 5));
  EXPECT_EQ(points({{0, 0}, {20, 1}}).keyRange(), glm::dvec2(0, 20));
  // Colour points widen the range: the colour still changes there.
  EXPECT_EQ(points({{0, 0}, {20, 1}}, {{-5, {1, 0, 0}}, {30, {0, 1, 0}}}).keyRange(),
            glm::dvec2(-5, 30));
  EXPECT_EQ(points({{0, 0}, {20, 1}}, {{5, {1, 0, 0}}, {10, {0, 1, 0}}}).keyRange(),
            glm::dvec2(0, 20));
  EXPECT_EQ(ellipse(100, 50, 10, 5).keyRange(), glm::dvec2(90, 110));
  EXPECT_EQ(rectangle(0, 10, 20, 30).keyRange(), glm::dvec2(0, 10));
  EXPECT_EQ(triangle(100, 20, 10, 40).keyRange(), glm::dvec2(80, 120));
}

TEST(WidgetRanges, YRangeOf2DShapesAndZeroFor1D) {
  EXPECT_EQ(ellipse(100, 50, 10, 5).yRange(), glm::dvec2(45, 55));
  EXPECT_EQ(rectangle(0, 10, 20, 30).yRange(), glm::dvec2(20, 30));
  EXPECT_EQ(triangle(100, 20, 10, 40).yRange(), glm::dvec2(10, 40));
  for (const Widget& w : {trapezoid(0, 1, 2, 3), gaussian(0, 1), ramp(0, 1), box(0, 1),
                          points({{0, 0}, {1, 1}})})
    EXPECT_EQ(w.yRange(), glm::dvec2(0, 0)) << shapeName(w.shape);
}

TEST(WidgetRanges, ShapeIsConstantInXOutsideTheKeyRange) {
  const std::vector<Widget> ws = {trapezoid(0, 10, 20, 40), gaussian(100, 10), ramp(0, 100),
                                  box(-5, 5),
                                  points({{0, 0.2}, {10, 1}, {20, 0.4}}, {{-5, {1, 0, 0}},
                                                                          {30, {0, 1, 0}}})};
  for (const Widget& w : ws) {
    const glm::dvec2 r = w.keyRange();
    const double below = w.shapeAt(r.x), above = w.shapeAt(r.y);
    for (double d : {1e-9, 0.5, 10.0, 1e6}) {
      EXPECT_EQ(w.shapeAt(r.x - d), w.shapeAt(r.x - 1e6)) << shapeName(w.shape);
      EXPECT_EQ(w.shapeAt(r.y + d), w.shapeAt(r.y + 1e6)) << shapeName(w.shape);
      EXPECT_EQ(w.colourAt(r.x - d), w.colourAt(r.x)) << shapeName(w.shape);
      EXPECT_EQ(w.colourAt(r.y + d), w.colourAt(r.y)) << shapeName(w.shape);
    }
    // ... and continuous with the ends, except where an edge is a step into the range.
    if (w.shape != WidgetShape::Box && w.shape != WidgetShape::Gaussian) {
      EXPECT_EQ(w.shapeAt(r.x - 1), below) << shapeName(w.shape);
      EXPECT_EQ(w.shapeAt(r.y + 1), above) << shapeName(w.shape);
    }
  }
  // 2D shapes are 0 outside their key range (any y) and outside their y range (any x).
  for (const Widget& w : {ellipse(100, 50, 10, 5), rectangle(0, 10, 20, 30),
                          triangle(100, 20, 10, 40)}) {
    const glm::dvec2 r = w.keyRange(), yr = w.yRange();
    for (double y = yr.x - 5; y <= yr.y + 5; y += 0.25) {
      EXPECT_EQ(w.shapeAt(r.x - 0.001, y), 0.0) << shapeName(w.shape);
      EXPECT_EQ(w.shapeAt(r.y + 0.001, y), 0.0) << shapeName(w.shape);
    }
    for (double x = r.x - 5; x <= r.y + 5; x += 0.25) {
      EXPECT_EQ(w.shapeAt(x, yr.x - 0.001), 0.0) << shapeName(w.shape);
      EXPECT_EQ(w.shapeAt(x, yr.y + 0.001), 0.0) << shapeName(w.shape);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// maxShape

TEST(WidgetMaxShape, KnownAnswers) {
  const Widget t = trapezoid(0, 10, 20, 40);
  EXPECT_EQ(t.maxShape(2, 4), 0.4);
  EXPECT_EQ(t.maxShape(4, 2), 0.4);  // reversed bounds
  EXPECT_EQ(t.maxShape(30, 50), 0.5);
  EXPECT_EQ(t.maxShape(5, 25), 1.0);
  EXPECT_EQ(t.maxShape(12, 18), 1.0);
  EXPECT_EQ(t.maxShape(-10, -1), 0.0);
  EXPECT_EQ(t.maxShape(41, 100), 0.0);
  EXPECT_EQ(t.maxShape(-100, 100), 1.0);
  EXPECT_EQ(t.maxShape(5, 5), 0.5);  // a point
  const Widget g = gaussian(100, 10);
  EXPECT_NEAR(g.maxShape(110, 120), std::exp(-0.5), kTol);
  EXPECT_NEAR(g.maxShape(70, 90), std::exp(-0.5), kTol);
  EXPECT_EQ(g.maxShape(0, 1000), 1.0);
  EXPECT_EQ(g.maxShape(141, 1000), 0.0);
  const Widget r = ramp(0, 100);
  EXPECT_EQ(r.maxShape(0, 50), 0.5);
  EXPECT_EQ(r.maxShape(-50, -1), 0.0);
  EXPECT_EQ(r.maxShape(99, 1e6), 1.0);
  const Widget b = box(-5, 5);
  EXPECT_EQ(b.maxShape(6, 7), 0.0);
  EXPECT_EQ(b.maxShape(4, 7), 1.0);
  EXPECT_EQ(b.maxShape(5, 7), 1.0);   // touching the edge
  EXPECT_EQ(b.maxShape(-9, -5), 1.0);
  const Widget p = points({{0, 0.0}, {10, 0.5}, {20, 0.25}});
  EXPECT_EQ(p.maxShape(0, 5), 0.5);
  EXPECT_EQ(p.maxShape(5, 30), 1.0);   // the peak at 10 is inside
  EXPECT_EQ(p.maxShape(15, 30), 0.75);
  EXPECT_EQ(p.maxShape(-10, -5), 0.0);
  // 2D: over x in [x0, x1], any y.
  const Widget e = ellipse(100, 50, 10, 5);
  EXPECT_EQ(e.maxShape(0, 1000), 1.0);
  EXPECT_EQ(e.maxShape(105, 200), 0.75);
  EXPECT_EQ(e.maxShape(111, 200), 0.0);
  const Widget tr = triangle(100, 20, 10, 40);
  EXPECT_EQ(tr.maxShape(110, 200), 0.5);  // widest at y1: 1 - 10/20
  EXPECT_EQ(tr.maxShape(0, 1000), 1.0);
  EXPECT_EQ(tr.maxShape(121, 200), 0.0);
  const Widget re = rectangle(0, 10, 20, 30);
  EXPECT_EQ(re.maxShape(5, 6), 1.0);
  EXPECT_EQ(re.maxShape(11, 12), 0.0);
}

// The largest of shapeAt over [x0, x1] by brute force: a dense grid plus the shape's knots
// (its parameters and point values) that fall inside, where piecewise shapes take their maxima.
double sampledMax1D(const Widget& w, double x0, double x1) {
  if (x1 < x0) std::swap(x0, x1);
  std::vector<double> xs = {x0, x1};
  const int n = 4000;
  for (int i = 1; i < n; ++i) xs.push_back(std::min(x1, x0 + (x1 - x0) * i / n));
  for (double k : w.p) xs.push_back(k);
  for (const auto& q : w.opacityPoints) xs.push_back(q.value);
  double m = 0.0;
  for (double x : xs)
    if (x >= x0 && x <= x1) m = std::max(m, w.shapeAt(x));
  return m;
}

TEST(WidgetMaxShape, OneDimensionalIsExactAgainstDenseSampling) {
  const std::vector<Widget> ws = {
      trapezoid(0, 10, 20, 40), trapezoid(10, 10, 20, 20), trapezoid(-50, -50, -50, 0),
      gaussian(100, 10),        gaussian(-3, 0.25),        ramp(0, 100),
      ramp(-1, -0.5),           box(-5, 5),
      points({{0, 0.0}, {10, 0.5}, {20, 0.25}, {35, 0.9}, {50, 0.0}}),
      points({{-10, 0.3}, {5, 0.8}, {40, 0.1}})};
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> u(-150.0, 200.0);
  int checked = 0;
  for (const Widget& w : ws) {
    for (int k = 0; k < 300; ++k) {
      double a = u(rng), b = u(rng);
      if (k % 3 == 0) b = a + (b - a) * 0.01;  // short intervals too
      const double m = w.maxShape(a, b);
      const double s = sampledMax1D(w, a, b);
      EXPECT_GE(m, s) << shapeName(w.shape) << " on [" << a << ", " << b << "]";
      EXPECT_NEAR(m, s, 1e-9) << shapeName(w.shape) << " on [" << a << ", " << b << "]";
      EXPECT_GE(m, 0.0);
      EXPECT_LE(m, 1.0);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3000);
}

// Repeated point values are allowed (values must only not decrease) and make a step, as legacy
// tables do. shapeAt takes one side of the step at the repeated value itself; the other side
// is approached arbitrarily closely, so an upper bound must include it.
// BUG: Widget::maxShape (tf/widget.cpp, case WidgetShape::Points) evaluates shapeAt() at the
// interval ends and at the point values inside, so it misses the side of a step that shapeAt
// never returns: for points {(-10, 0.3), (-10, 0.8), (5, 0.1)} it returns 0.4167 on [-20, 0]
// although shapeAt(-9.9999) = 0.99996; for {(0, 0), (10, 0.9), (10, 0.1), (20, 0)} it returns
// 0.5 on [5, 15] (and 0.111 on [0, 20]) although shapeAt(9.9999) = 0.99999.
// TransferFunction::maxOpacity inherits it, so empty-space skipping can skip visible samples
// next to a step.
TEST(WidgetMaxShape, PointsWithAStepAreBoundedOnBothSides) {
  const Widget front = points({{-10, 0.3}, {-10, 0.8}, {5, 0.1}});
  EXPECT_NO_THROW(front.validate("w"));
  EXPECT_GT(front.shapeAt(-9.9999), 0.9999);
  EXPECT_GE(front.maxShape(-20, 0), front.shapeAt(-9.9999));
  EXPECT_GE(front.maxShape(-20, 0), sampledMax1D(front, -20, 0));

  const Widget inner = points({{0, 0.0}, {10, 0.9}, {10, 0.1}, {20, 0.0}});
  EXPECT_NO_THROW(inner.validate("w"));
  EXPECT_GT(inner.shapeAt(9.9999), 0.9999);
  EXPECT_GE(inner.maxShape(0, 20), inner.shapeAt(9.9999));
  EXPECT_GE(inner.maxShape(5, 15), inner.shapeAt(9.9999));
  EXPECT_GE(inner.maxShape(5, 15), sampledMax1D(inner, 5, 15));
}

TEST(WidgetMaxShape, TwoDimensionalIsAnUpperBoundOverAnyY) {
  const std::vector<Widget> ws = {ellipse(100, 50, 10, 5), ellipse(0, 0, 3, 30),
                                  rectangle(0, 10, 20, 30), triangle(100, 20, 10, 40),
                                  triangle(-20, 5, 0, 8)};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-40.0, 140.0);
  for (const Widget& w : ws) {
    const glm::dvec2 yr = w.yRange();
    for (int k = 0; k < 100; ++k) {
      double a = u(rng), b = u(rng);
      if (b < a) std::swap(a, b);
      double sampled = 0.0;
      for (int i = 0; i <= 400; ++i)
        for (int j = 0; j <= 100; ++j) {
          const double x = a + (b - a) * i / 400, y = yr.x + (yr.y - yr.x) * j / 100;
          sampled = std::max(sampled, w.shapeAt(x, y));
        }
      EXPECT_GE(w.maxShape(a, b), sampled) << shapeName(w.shape) << " on [" << a << ", " << b
                                           << "]";
      EXPECT_LE(w.maxShape(a, b), 1.0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// validate()

const std::string kWhere = "bone.json:12 (/widgets/2)";

void expectInvalid(const Widget& w, const std::string& fragment) {
  const std::string m = errorOf([&] { w.validate(kWhere); });
  EXPECT_EQ(m.rfind(kWhere + ": ", 0), 0u) << m;
  EXPECT_HAS(m, fragment);
}

TEST(WidgetValidate, ValidWidgetsPass) {
  for (const Widget& w : {trapezoid(0, 10, 20, 40), gaussian(0, 1), ramp(0, 1), box(0, 1),
                          points({{0, 0}, {1, 1}}, {{0, {0, 0, 0}}, {1, {1, 1, 1}}}),
                          ellipse(0, 0, 1, 1), rectangle(0, 1, 0, 1), triangle(0, 1, 0, 1)})
    EXPECT_NO_THROW(w.validate(kWhere)) << shapeName(w.shape);
  Widget edge = ramp(0, 1);
  edge.opacity = 0.0;
  edge.colour = {0, 1, 0};
  EXPECT_NO_THROW(edge.validate(kWhere));
  edge.opacity = 1.0;
  EXPECT_NO_THROW(edge.validate(kWhere));
  Widget twoChannels = ellipse(0, 0, 1, 1);
  twoChannels.axes = WidgetAxes::TwoChannels;
  EXPECT_NO_THROW(twoChannels.validate(kWhere));
}

TEST(WidgetValidate, NonFiniteParameters) {
  expectInvalid(trapezoid(0, kNaN, 20, 40), "trapezoid parameter 1 is not finite");
  expectInvalid(gaussian(kInf, 1), "gaussian parameter 0 is not finite");
  expectInvalid(gaussian(0, kNaN), "gaussian parameter 1 is not finite");
  expectInvalid(ramp(0, -kInf), "ramp parameter 1 is not finite");
  expectInvalid(ellipse(0, 0, 1, kNaN), "ellipse parameter 3 is not finite");
  expectInvalid(points({{kNaN, 0.5}}), "opacity point 0 is not finite");
  expectInvalid(points({{0, 0.5}}, {{kInf, {0, 0, 0}}}), "colour point 0 is not finite");
  Widget w = ramp(0, 1);
  w.opacity = kNaN;
  expectInvalid(w, "opacity must be in [0, 1]");
  w = ramp(0, 1);
  w.colour.g = kNaN;
  expectInvalid(w, "colour must be in [0, 1]");
}

TEST(WidgetValidate, InvertedControlValues) {
  expectInvalid(trapezoid(10, 0, 20, 40), "control values are inverted (x0 > x1)");
  expectInvalid(trapezoid(0, 20, 10, 40), "control values are inverted (x1 > x2)");
  expectInvalid(trapezoid(0, 10, 40, 20), "control values are inverted (x2 > x3)");
  expectInvalid(ramp(10, 0), "lo > hi (inverted)");
  expectInvalid(box(10, 0), "lo > hi (inverted)");
  expectInvalid(rectangle(10, 0, 0, 1), "x0 > x1 (inverted)");
  expectInvalid(rectangle(0, 1, 5, 2), "y0 > y1 (inverted)");
  expectInvalid(triangle(0, 1, 5, 2), "y0 > y1 (inverted)");
  expectInvalid(points({{5, 0.5}, {4, 0.5}}), "must not decrease (point 1)");
  expectInvalid(points({{0, 0.5}}, {{5, {0, 0, 0}}, {4, {0, 0, 0}}}),
                "colour point values must not decrease (point 1)");
}

TEST(WidgetValidate, ZeroWidths) {
  expectInvalid(trapezoid(3, 3, 3, 3), "trapezoid has zero width");
  expectInvalid(box(5, 5), "box has zero width");
  expectInvalid(ramp(1, 1), "ramp has zero width");
  expectInvalid(gaussian(0, 0), "gaussian width (sigma) must be > 0");
  expectInvalid(gaussian(0, -1), "gaussian width (sigma) must be > 0");
  expectInvalid(ellipse(0, 0, 0, 1), "ellipse radii must be > 0");
  expectInvalid(ellipse(0, 0, 1, 0), "ellipse radii must be > 0");
  expectInvalid(rectangle(0, 0, 0, 1), "rectangle has zero width or height");
  expectInvalid(rectangle(0, 1, 2, 2), "rectangle has zero width or height");
  expectInvalid(triangle(0, 0, 0, 1), "triangle half-width must be > 0");
  expectInvalid(triangle(0, 1, 0, 0), "triangle top y1 must be > 0");
  expectInvalid(triangle(0, 1, 3, 3), "triangle has zero height");
  expectInvalid(points({}), "points widget has no opacity points");
}

TEST(WidgetValidate, OpacityAndColourOutsideUnitRange) {
  Widget w = ramp(0, 1);
  w.opacity = 1.5;
  expectInvalid(w, "opacity must be in [0, 1]");
  w.opacity = -0.1;
  expectInvalid(w, "opacity must be in [0, 1]");
  w = ramp(0, 1);
  w.colour = {0.5, -0.1, 0.5};
  expectInvalid(w, "colour must be in [0, 1]");
  w.colour = {0.5, 0.5, 1.0000001};
  expectInvalid(w, "colour must be in [0, 1]");
  expectInvalid(points({{0, 1.5}}), "opacity point 0 has opacity outside [0, 1]");
  expectInvalid(points({{0, 0.5}}, {{0, {0, -0.1, 0}}}),
                "colour point 0 has colour outside [0, 1]");
}

TEST(WidgetValidate, AxesMustMatchTheShapesDimension) {
  Widget e = ellipse(0, 0, 1, 1);
  e.axes = WidgetAxes::Value;
  expectInvalid(e, "a 2D ellipse needs axes 'value-gradient' or 'two-channels'");
  Widget r = rectangle(0, 1, 0, 1);
  r.axes = WidgetAxes::Value;
  expectInvalid(r, "a 2D rectangle needs axes");
  Widget t = trapezoid(0, 1, 2, 3);
  t.axes = WidgetAxes::ValueGradient;
  expectInvalid(t, "1D trapezoid");
  expectInvalid(t, "'value-gradient'");
  Widget g = gaussian(0, 1);
  g.axes = WidgetAxes::TwoChannels;
  expectInvalid(g, "'two-channels'");
}

// ---------------------------------------------------------------------------------------------
// Names

TEST(WidgetNames, ShapesAndAxesRoundTripThroughTheirNames) {
  const std::vector<std::string> names = shapeNames();
  EXPECT_EQ(names, (std::vector<std::string>{"trapezoid", "gaussian", "ramp", "box", "points",
                                             "ellipse", "rectangle", "triangle"}));
  for (const std::string& n : names) {
    WidgetShape s = WidgetShape::Trapezoid;
    ASSERT_TRUE(shapeFromName(n, &s)) << n;
    EXPECT_EQ(shapeName(s), n);
  }
  WidgetShape unused = WidgetShape::Box;
  EXPECT_FALSE(shapeFromName("Trapezoid", &unused));
  EXPECT_FALSE(shapeFromName("", &unused));
  EXPECT_EQ(unused, WidgetShape::Box);  // untouched on failure

  for (WidgetAxes a : {WidgetAxes::Value, WidgetAxes::ValueGradient, WidgetAxes::TwoChannels}) {
    WidgetAxes back = WidgetAxes::Value;
    ASSERT_TRUE(axesFromName(axesName(a), &back));
    EXPECT_EQ(back, a);
  }
  EXPECT_STREQ(axesName(WidgetAxes::ValueGradient), "value-gradient");
  EXPECT_STREQ(axesName(WidgetAxes::TwoChannels), "two-channels");
  WidgetAxes ax = WidgetAxes::Value;
  EXPECT_FALSE(axesFromName("gradient", &ax));

  EXPECT_FALSE(isShape2D(WidgetShape::Trapezoid));
  EXPECT_FALSE(isShape2D(WidgetShape::Points));
  EXPECT_TRUE(isShape2D(WidgetShape::Ellipse));
  EXPECT_TRUE(isShape2D(WidgetShape::Rectangle));
  EXPECT_TRUE(isShape2D(WidgetShape::Triangle));
  EXPECT_EQ(shapeParameterCount(WidgetShape::Trapezoid), 4);
  EXPECT_EQ(shapeParameterCount(WidgetShape::Gaussian), 2);
  EXPECT_EQ(shapeParameterCount(WidgetShape::Ramp), 2);
  EXPECT_EQ(shapeParameterCount(WidgetShape::Box), 2);
  EXPECT_EQ(shapeParameterCount(WidgetShape::Points), 0);
  EXPECT_EQ(shapeParameterCount(WidgetShape::Ellipse), 4);
  EXPECT_EQ(shapeParameterCount(WidgetShape::Rectangle), 4);
  EXPECT_EQ(shapeParameterCount(WidgetShape::Triangle), 4);
}

}  // namespace
}  // namespace easel
