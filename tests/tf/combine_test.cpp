// Transfer functions (tf/transfer_function.h): the two combination rules where widgets overlap,
// their order independence, what contributes nothing, the colour where nothing is opaque, the
// legacy piecewise-linear functions, tables (bake, bake2D, TfLut) and opacity bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "data/error.h"
#include "tf/transfer_function.h"
#include "tests/tf/tf_test_util.h"

namespace easel {
namespace {

constexpr double kTol = 1e-12;

using test::makeWidget;
Widget box(double lo, double hi, glm::dvec3 colour, double opacity) {
  return makeWidget(WidgetShape::Box, {lo, hi, 0, 0}, colour, opacity);
}
Widget ramp(double lo, double hi, glm::dvec3 colour, double opacity) {
  return makeWidget(WidgetShape::Ramp, {lo, hi, 0, 0}, colour, opacity);
}
Widget trapezoid(std::array<double, 4> p, glm::dvec3 colour, double opacity) {
  return makeWidget(WidgetShape::Trapezoid, p, colour, opacity);
}
Widget gaussian(double c, double sigma, glm::dvec3 colour, double opacity) {
  return makeWidget(WidgetShape::Gaussian, {c, sigma, 0, 0}, colour, opacity);
}

const glm::dvec3 kRed{1, 0, 0}, kGreen{0, 1, 0}, kBlue{0, 0, 1};

using test::errorOf;

// The i-th of n + 1 evenly spaced values from a to b, with both ends exact (so that rounding
// never samples outside the interval a bound is asked for).
double along(double a, double b, int i, int n) { return i == n ? b : a + (b - a) * i / n; }

void expectNear4(const glm::dvec4& got, const glm::dvec4& want, double tol, const std::string& at) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], tol) << at << " component " << c;
}

// ---------------------------------------------------------------------------------------------
// Combination rules

TEST(Combine, MaxOpacityTakesTheMaxAndWeightsColourByOpacity) {
  const TransferFunction tf({box(0, 10, kRed, 0.6), box(5, 15, kBlue, 0.2)},
                            CombineRule::MaxOpacity);
  EXPECT_EQ(tf.combineRule(), CombineRule::MaxOpacity);
  // Overlap: alpha = max(0.6, 0.2); colour = (0.6 red + 0.2 blue) / 0.8.
  expectNear4(tf.evaluate(7), {0.75, 0, 0.25, 0.6}, kTol, "x=7");
  // Each alone.
  expectNear4(tf.evaluate(2), {1, 0, 0, 0.6}, kTol, "x=2");
  expectNear4(tf.evaluate(12), {0, 0, 1, 0.2}, kTol, "x=12");
  // Partial shapes: a ramp at half height against a box.
  const TransferFunction r({ramp(0, 10, kRed, 0.8), box(0, 10, kGreen, 0.1)},
                           CombineRule::MaxOpacity);
  // ramp: 0.4 red, box: 0.1 green -> alpha 0.4, colour (0.8, 0.2, 0).
  expectNear4(r.evaluate(5), {0.8, 0.2, 0, 0.4}, kTol, "ramp x=5");
}

TEST(Combine, AdditiveSumsOpacityClampedAtOneWithTheSameColour) {
  const TransferFunction tf({box(0, 10, kRed, 0.6), box(5, 15, kBlue, 0.2)},
                            CombineRule::Additive);
  EXPECT_EQ(tf.combineRule(), CombineRule::Additive);
  expectNear4(tf.evaluate(7), {0.75, 0, 0.25, 0.8}, kTol, "x=7");
  expectNear4(tf.evaluate(2), {1, 0, 0, 0.6}, kTol, "x=2");
  // 0.7 + 0.6 clamps at 1; the colour stays the opacity-weighted mean.
  const TransferFunction dense({box(0, 10, kRed, 0.7), box(0, 10, kGreen, 0.6)},
                               CombineRule::Additive);
  expectNear4(dense.evaluate(5), {0.7 / 1.3, 0.6 / 1.3, 0, 1.0}, kTol, "x=5");
  // Three widgets.
  const TransferFunction three(
      {box(0, 10, kRed, 0.1), box(0, 10, kGreen, 0.2), box(0, 10, kBlue, 0.3)},
      CombineRule::Additive);
  expectNear4(three.evaluate(5), {1.0 / 6, 2.0 / 6, 3.0 / 6, 0.6}, kTol, "three");
}

TEST(Combine, ColourMixerIsTheOnePlaceTheRulesAreWritten) {
  for (CombineRule rule : {CombineRule::MaxOpacity, CombineRule::Additive}) {
    ColourMixer m(rule);
    EXPECT_EQ(m.result(), glm::dvec4(0.0));  // nothing added
    m.add(kRed, 0.0);                        // zero opacity adds nothing
    m.add(kGreen, -1.0);
    EXPECT_EQ(m.result(), glm::dvec4(0.0));
    m.add(kRed, 0.5);
    m.add(kBlue, 0.75);
    const glm::dvec4 r = m.result();
    EXPECT_NEAR(r.r, 0.4, kTol);
    EXPECT_NEAR(r.b, 0.6, kTol);
    EXPECT_EQ(r.a, rule == CombineRule::Additive ? 1.0 : 0.75);
  }
  EXPECT_STREQ(combineRuleName(CombineRule::MaxOpacity), "max-opacity");
  EXPECT_STREQ(combineRuleName(CombineRule::Additive), "additive");
  CombineRule rule = CombineRule::MaxOpacity;
  EXPECT_TRUE(combineRuleFromName("additive", &rule));
  EXPECT_EQ(rule, CombineRule::Additive);
  EXPECT_TRUE(combineRuleFromName("max-opacity", &rule));
  EXPECT_EQ(rule, CombineRule::MaxOpacity);
  EXPECT_FALSE(combineRuleFromName("max", &rule));
}

TEST(Combine, BothRulesAreIndependentOfWidgetOrder) {
  const std::vector<Widget> ws = {
      trapezoid({0, 20, 40, 60}, {0.9, 0.1, 0.1}, 0.5), gaussian(30, 8, {0.1, 0.8, 0.2}, 0.35),
      ramp(10, 50, {0.2, 0.3, 0.9}, 0.7), box(25, 45, {0.5, 0.5, 0.0}, 0.15)};
  for (CombineRule rule : {CombineRule::MaxOpacity, CombineRule::Additive}) {
    const TransferFunction reference(ws, rule);
    std::vector<int> order(ws.size());
    std::iota(order.begin(), order.end(), 0);
    int permutations = 0;
    do {
      std::vector<Widget> permuted;
      for (int i : order) permuted.push_back(ws[std::size_t(i)]);
      const TransferFunction tf(permuted, rule);
      for (double x = -10; x <= 80; x += 0.5)
        expectNear4(tf.evaluate(x), reference.evaluate(x), kTol,
                    std::string(combineRuleName(rule)) + " x=" + std::to_string(x));
      EXPECT_EQ(tf.valueDomain(), reference.valueDomain());
      ++permutations;
    } while (std::next_permutation(order.begin(), order.end()));
    EXPECT_EQ(permutations, 24);
  }
}

TEST(Combine, DisabledAndClassifierWidgetsContributeNothing) {
  const std::vector<Widget> base = {box(0, 10, kRed, 0.6), box(5, 15, kBlue, 0.2)};
  Widget disabled = box(-100, 100, kGreen, 1.0);
  disabled.enabled = false;
  Widget classifier = box(-100, 100, kGreen, 1.0);
  classifier.role = WidgetRole::Classifier;
  classifier.label = "bone";
  for (CombineRule rule : {CombineRule::MaxOpacity, CombineRule::Additive}) {
    const TransferFunction reference(base, rule);
    std::vector<Widget> more = base;
    more.push_back(disabled);
    more.push_back(classifier);
    const TransferFunction tf(more, rule);
    for (double x = -150; x <= 150; x += 0.25)
      EXPECT_EQ(tf.evaluate(x), reference.evaluate(x)) << "x=" << x;
    EXPECT_EQ(tf.valueDomain(), reference.valueDomain());
    EXPECT_EQ(tf.maxOpacity(-150, -101), 0.0);
    EXPECT_EQ(tf.maxOpacity(-150, 150), reference.maxOpacity(-150, 150));
  }
  // Only invisible widgets: transparent black everywhere.
  const TransferFunction none({disabled, classifier}, CombineRule::MaxOpacity);
  EXPECT_EQ(none.evaluate(0), glm::dvec4(0.0));
  EXPECT_EQ(none.valueDomain(), glm::dvec2(0, 1));
  EXPECT_EQ(none.maxOpacity(-1e9, 1e9), 0.0);
}

TEST(Combine, WhereNothingIsOpaqueTheColourIsTheNearestWidgets) {
  Widget nearby = box(11, 13, kGreen, 1.0);  // disabled: never the nearest
  nearby.enabled = false;
  const TransferFunction tf({box(0, 10, kRed, 0.5), box(20, 30, kBlue, 0.5), nearby},
                            CombineRule::MaxOpacity);
  EXPECT_EQ(tf.evaluate(12), glm::dvec4(1, 0, 0, 0));   // 2 from red, 8 from blue
  EXPECT_EQ(tf.evaluate(14.9), glm::dvec4(1, 0, 0, 0));
  EXPECT_EQ(tf.evaluate(19), glm::dvec4(0, 0, 1, 0));   // 9 from red, 1 from blue
  EXPECT_EQ(tf.evaluate(-100), glm::dvec4(1, 0, 0, 0));
  EXPECT_EQ(tf.evaluate(1000), glm::dvec4(0, 0, 1, 0));
  // Inside a key range where the shape is 0 (a trapezoid's foot): that widget's colour.
  const TransferFunction foot({trapezoid({0, 10, 20, 30}, kGreen, 0.5), box(-5, -1, kRed, 0.5)},
                              CombineRule::Additive);
  EXPECT_EQ(foot.evaluate(0), glm::dvec4(0, 1, 0, 0));
  // A zero-opacity widget is still a widget with a colour.
  const TransferFunction clear({box(0, 1, kBlue, 0.0)}, CombineRule::MaxOpacity);
  EXPECT_EQ(clear.evaluate(0.5), glm::dvec4(0, 0, 1, 0));
}

// ---------------------------------------------------------------------------------------------
// Legacy piecewise-linear functions

// The scene format's original function: linear between control points, clamped at the ends.
glm::dvec4 legacy(const std::vector<ControlPoint>& cps, double x) {
  if (x <= cps.front().value) return cps.front().rgba;
  if (x >= cps.back().value) return cps.back().rgba;
  for (std::size_t i = 1; i < cps.size(); ++i)
    if (x < cps[i].value) {
      const double t = (x - cps[i - 1].value) / (cps[i].value - cps[i - 1].value);
      return cps[i - 1].rgba + (cps[i].rgba - cps[i - 1].rgba) * t;
    }
  return cps.back().rgba;
}

TEST(LegacyPoints, EqualTheClampedPiecewiseLinearFunction) {
  const std::vector<ControlPoint> cps = {{-1000, {0, 0, 0, 0}},
                                         {-100, {0.2, 0.1, 0.0, 0.0}},
                                         {0, {1, 0, 0, 0.5}},
                                         {100, {0, 1, 0, 1}},
                                         {1500, {1, 1, 1, 0.25}}};
  const TransferFunction tf(cps, "legacy");
  EXPECT_EQ(tf.name(), "legacy");
  ASSERT_EQ(tf.widgets().size(), 1u);
  EXPECT_EQ(tf.widgets()[0].shape, WidgetShape::Points);
  EXPECT_FALSE(tf.is2D());
  EXPECT_EQ(tf.valueDomain(), glm::dvec2(-1002.5, 1502.5));  // with the 1e-3 margin
  // Hand-computed points.
  expectNear4(tf.evaluate(-50), {0.6, 0.05, 0, 0.25}, kTol, "-50");
  expectNear4(tf.evaluate(50), {0.5, 0.5, 0, 0.75}, kTol, "50");
  expectNear4(tf.evaluate(100), {0, 1, 0, 1}, kTol, "100");
  expectNear4(tf.evaluate(-5000), {0, 0, 0, 0}, kTol, "below");
  expectNear4(tf.evaluate(9000), {1, 1, 1, 0.25}, kTol, "above");
  // Everywhere, including the transparent stretch where only the colour changes.
  for (double x = -1200; x <= 1700; x += 3.7)
    expectNear4(tf.evaluate(x), legacy(cps, x), kTol, "x=" + std::to_string(x));
  for (const auto& cp : cps) expectNear4(tf.evaluate(cp.value), cp.rgba, kTol, "at a point");
}

TEST(LegacyPoints, ASinglePointIsConstantAndNoPointsIsAnError) {
  const TransferFunction one(std::vector<ControlPoint>{{42, {0.25, 0.5, 0.75, 0.5}}});
  for (double x : {-1e6, 41.0, 42.0, 43.0, 1e6})
    expectNear4(one.evaluate(x), {0.25, 0.5, 0.75, 0.5}, kTol, std::to_string(x));
  const std::string m =
      errorOf([] { TransferFunction(std::vector<ControlPoint>{}, "empty"); });
  EXPECT_HAS(m, "'empty' has no control points");
  const std::string bad = errorOf([] {
    TransferFunction(std::vector<ControlPoint>{{0, {0, 0, 0, 0}}, {-1, {0, 0, 0, 1}}}, "down");
  });
  EXPECT_HAS(bad, "transfer function 'down'");
  EXPECT_HAS(bad, "must not decrease");
}

// ---------------------------------------------------------------------------------------------
// Tables

TransferFunction mixed1D() {
  Widget pts;
  pts.shape = WidgetShape::Points;
  pts.opacityPoints = {{-300, 0.0}, {-250, 0.4}, {-200, 0.0}};
  pts.colourPoints = {{-300, {1, 1, 0}}, {-200, {0, 1, 1}}};
  pts.opacity = 0.5;
  return TransferFunction({trapezoid({0, 50, 150, 300}, {0.8, 0.3, 0.2}, 0.4),
                           gaussian(400, 30, {0.1, 0.2, 0.9}, 0.9), ramp(250, 700, kGreen, 0.3),
                           pts},
                          CombineRule::MaxOpacity, "mixed");
}

TEST(Bake, EntriesAreEvaluateAtEvenlySpacedValuesOverTheValueDomain) {
  const TransferFunction tf = mixed1D();
  EXPECT_EQ(tf.valueDomain(), glm::dvec2(-301, 701));  // [-300, 700] and a 1e-3 margin
  for (int n : {2, 3, 7, 256, 1024}) {
    const TfLut lut = tf.bake(n);
    EXPECT_EQ(lut.lo, -301.0);
    EXPECT_EQ(lut.hi, 701.0);
    ASSERT_EQ(lut.rgba.size(), std::size_t(n));
    for (int i = 0; i < n; ++i) {
      const double v = lut.lo + (lut.hi - lut.lo) * i / (n - 1);
      const glm::vec4 want(tf.evaluate(v));
      EXPECT_EQ(lut.rgba[std::size_t(i)], want) << "n=" << n << " i=" << i;
    }
    // The ends are the domain's ends exactly.
    EXPECT_EQ(lut.rgba.front(), glm::vec4(tf.evaluate(-301)));
    EXPECT_EQ(lut.rgba.back(), glm::vec4(tf.evaluate(701)));
  }
  EXPECT_EQ(tf.bake().rgba.size(), 1024u);
  EXPECT_HAS(errorOf([&] { (void)tf.bake(1); }), "at least 2 entries");
}

// The union of the key ranges, widened by 1e-3 of its width so that a table's end entries lie
// on the constant side of every edge (a box is 1 at its own lo).
TEST(Bake, ValueDomainIsTheUnionOfKeyRangesWithAMargin) {
  const TransferFunction tf({box(-10, 5, kRed, 1), gaussian(100, 10, kRed, 1)},
                            CombineRule::MaxOpacity);
  EXPECT_EQ(tf.valueDomain(), glm::dvec2(-10 - 0.15, 140 + 0.15));
  EXPECT_EQ(tf.evaluate(tf.valueDomain().x).a, 0.0);
  EXPECT_EQ(tf.bake(64).sample(-1e6).a, 0.0);  // not the box's 1 at its edge
  const TransferFunction empty;
  EXPECT_EQ(empty.valueDomain(), glm::dvec2(0, 1));
  EXPECT_EQ(empty.yDomain(), glm::dvec2(0, 1));
  EXPECT_EQ(empty.evaluate(3), glm::dvec4(0.0));
  EXPECT_FALSE(empty.is2D());
  // A single point has an empty key range: the domain is widened to one unit around it.
  const TransferFunction point(std::vector<ControlPoint>{{42, {1, 1, 1, 1}}});
  EXPECT_EQ(point.valueDomain(), glm::dvec2(41.5, 42.5));
}

TEST(Bake, TwoDimensionalFunctionsRefuseToBakeIn1D) {
  const TransferFunction tf(
      {makeWidget(WidgetShape::Ellipse, {100, 20, 50, 10}, kRed, 0.5, WidgetAxes::ValueGradient)},
      CombineRule::MaxOpacity, "arch");
  EXPECT_TRUE(tf.is2D());
  EXPECT_EQ(tf.axes(), WidgetAxes::ValueGradient);
  const std::string m = errorOf([&] { (void)tf.bake(64); });
  EXPECT_HAS(m, "'arch' is 2D");
  EXPECT_HAS(m, "value-gradient");
}

TEST(Bake2D, EntriesAreEvaluateOnTheGrid) {
  const TransferFunction tf(
      {makeWidget(WidgetShape::Ellipse, {100, 2, 50, 5}, kRed, 0.5, WidgetAxes::ValueGradient),
       makeWidget(WidgetShape::Triangle, {300, 40, 1, 12}, kBlue, 0.8, WidgetAxes::ValueGradient),
       ramp(0, 400, kGreen, 0.05)},
      CombineRule::Additive);
  // y: the ellipse spans [-3, 7] and the arch [1, 12]; gradient magnitudes start at 0.
  // (y padded by 1e-3 of [-3, 12] at the top, clamped at 0 below; x by 1e-3 of [0, 400]).
  EXPECT_EQ(tf.yDomain(), glm::dvec2(0, 12.015));
  EXPECT_EQ(tf.valueDomain(), glm::dvec2(-0.4, 400.4));
  const TfLut2D t = tf.bake2D(33, 17);
  EXPECT_EQ(t.nx, 33);
  EXPECT_EQ(t.ny, 17);
  EXPECT_EQ(t.xlo, -0.4);
  EXPECT_EQ(t.xhi, 400.4);
  EXPECT_EQ(t.ylo, 0.0);
  EXPECT_EQ(t.yhi, 12.015);
  ASSERT_EQ(t.rgba.size(), 33u * 17u);
  for (int j = 0; j < 17; ++j)
    for (int i = 0; i < 33; ++i) {
      const double x = t.xlo + (t.xhi - t.xlo) * i / 32;
      const double y = t.ylo + (t.yhi - t.ylo) * j / 16;
      EXPECT_EQ(t.rgba[std::size_t(j) * 33 + std::size_t(i)], glm::vec4(tf.evaluate(x, y)))
          << i << "," << j;
      // Bilinear sampling at a grid point returns the entry.
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(t.sample(x, y)[c], double(t.rgba[std::size_t(j) * 33 + std::size_t(i)][c]),
                    1e-6);
    }
  EXPECT_HAS(errorOf([&] { (void)tf.bake2D(1, 8); }), "at least 2x2");
  EXPECT_HAS(errorOf([&] { (void)tf.bake2D(8192, 4096); }), "over the limit");
}

TEST(Bake2D, TwoChannelsYDomainIsNotClampedAtZero) {
  const TransferFunction tf(
      {makeWidget(WidgetShape::Rectangle, {0, 10, -5, 3}, kRed, 0.5, WidgetAxes::TwoChannels)},
      CombineRule::MaxOpacity);
  EXPECT_EQ(tf.axes(), WidgetAxes::TwoChannels);
  EXPECT_EQ(tf.yDomain(), glm::dvec2(-5.008, 3.008));
}

TEST(TfLut, SampleInterpolatesLinearlyAndClamps) {
  TfLut lut;
  lut.lo = 0;
  lut.hi = 10;
  lut.rgba = {{0, 0, 0, 0}, {1, 0, 0, 0.5f}, {0, 1, 0, 1}};
  EXPECT_EQ(lut.sample(0), glm::dvec4(0, 0, 0, 0));
  EXPECT_EQ(lut.sample(2.5), glm::dvec4(0.5, 0, 0, 0.25));
  EXPECT_EQ(lut.sample(5), glm::dvec4(1, 0, 0, 0.5));
  EXPECT_EQ(lut.sample(7.5), glm::dvec4(0.5, 0.5, 0, 0.75));
  EXPECT_EQ(lut.sample(10), glm::dvec4(0, 1, 0, 1));
  EXPECT_EQ(lut.sample(-5), glm::dvec4(0, 0, 0, 0));
  EXPECT_EQ(lut.sample(1e9), glm::dvec4(0, 1, 0, 1));
  expectNear4(lut.sample(1), {0.2, 0, 0, 0.1}, kTol, "1");
  expectNear4(lut.sample(9), {0.2, 0.8, 0, 0.9}, kTol, "9");
}

TEST(TfLut, SampleOfABakedTableApproachesEvaluate) {
  const TransferFunction tf = mixed1D();
  const TfLut lut = tf.bake(16384);
  // Linear interpolation on a grid of 0.061 units: within 1e-3 of the function, whose slopes
  // change by at most ~0.03 per unit at its kinks (error <= h * 0.03 / 4 = 5e-4).
  for (double x = -400; x <= 800; x += 0.7)
    EXPECT_NEAR(lut.sample(x).a, tf.evaluate(x).a, 1e-3) << x;
}

TEST(TfLut, MaxOpacityKnownAnswersAndUpperBound) {
  TfLut lut;
  lut.lo = 0;
  lut.hi = 10;
  lut.rgba = {{0, 0, 0, 0}, {1, 0, 0, 0.5f}, {0, 1, 0, 1}};
  EXPECT_EQ(lut.maxOpacity(0, 0), 0.0);
  EXPECT_EQ(lut.maxOpacity(0, 2.5), 0.5);  // interpolation towards entry 1 included
  EXPECT_EQ(lut.maxOpacity(2.5, 0), 0.5);
  EXPECT_EQ(lut.maxOpacity(5, 5), 0.5);
  EXPECT_EQ(lut.maxOpacity(5.1, 6), 1.0);
  EXPECT_EQ(lut.maxOpacity(-10, -5), 0.0);  // clamped to the first entry
  EXPECT_EQ(lut.maxOpacity(12, 20), 1.0);   // clamped to the last

  const TfLut baked = mixed1D().bake(200);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-400, 800);
  for (int k = 0; k < 400; ++k) {
    double a = u(rng), b = u(rng);
    if (k % 2) b = a + (b - a) * 0.02;
    const double bound = baked.maxOpacity(a, b);
    double sampled = 0.0;
    for (int i = 0; i <= 500; ++i)
      sampled = std::max(sampled, baked.sample(along(a, b, i, 500)).a);
    EXPECT_GE(bound, sampled) << "[" << a << ", " << b << "]";
  }
}

std::vector<TransferFunction> boundCases() {
  Widget pts;
  pts.shape = WidgetShape::Points;
  pts.opacityPoints = {{-300, 0.0}, {-250, 0.4}, {-200, 0.0}, {-150, 0.9}, {-100, 0.0}};
  pts.opacity = 0.5;
  std::vector<Widget> ws = {trapezoid({0, 50, 150, 300}, kRed, 0.4),
                            gaussian(400, 30, kBlue, 0.9), ramp(250, 700, kGreen, 0.3),
                            box(600, 650, kRed, 0.95), pts};
  return {TransferFunction(ws, CombineRule::MaxOpacity),
          TransferFunction(ws, CombineRule::Additive),
          TransferFunction(std::vector<ControlPoint>{{-100, {0, 0, 0, 0}},
                                                     {0, {1, 0, 0, 0.5}},
                                                     {40, {1, 0, 0, 0.1}},
                                                     {100, {0, 1, 0, 1}}})};
}

TEST(MaxOpacity, IsAnUpperBoundOfEvaluateOverTheInterval) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-500, 900);
  for (const TransferFunction& tf : boundCases()) {
    for (int k = 0; k < 300; ++k) {
      double a = u(rng), b = u(rng);
      if (k % 3 == 0) b = a + (b - a) * 0.01;
      const double bound = tf.maxOpacity(a, b);
      double sampled = 0.0;
      const double lo = std::min(a, b), hi = std::max(a, b);
      // The grid is clamped so that rounding never samples outside [lo, hi].
      for (int i = 0; i <= 2000; ++i)
        sampled = std::max(sampled, tf.evaluate(std::min(hi, lo + (hi - lo) * i / 2000)).a);
      // Slack of 1e-15 relative: Points widgets are bounded through their normalised shape,
      // which can round 1 ulp low (see IsNotBelowAPointsWidgetsOpacityByRounding).
      EXPECT_GE(bound * (1 + 1e-15), sampled)
          << combineRuleName(tf.combineRule()) << " [" << a << ", " << b << "]";
      EXPECT_LE(bound, 1.0);
    }
  }
  // Known answers.
  const TransferFunction tf = boundCases()[0];
  EXPECT_EQ(tf.maxOpacity(-1000, -301), 0.0);
  EXPECT_NEAR(tf.maxOpacity(0, 25), 0.2, kTol);  // half-way up the trapezoid
  EXPECT_NEAR(tf.maxOpacity(-1000, 1000), 0.95, kTol);
  EXPECT_NEAR(boundCases()[1].maxOpacity(-1000, 1000), 1.0, kTol);  // the sum clamps
}

// BUG: TransferFunction::maxOpacity relies on Widget::maxShape, which misses one side of a
// step (repeated control value) in a Points widget (tf/widget.cpp, case WidgetShape::Points;
// see WidgetMaxShape.PointsWithAStepAreBoundedOnBothSides): for the legacy function below it
// returns 0.5 on [5, 15] although evaluate(9.9999).a = 0.99999, so empty-space skipping over
// such a block would drop visible samples.
TEST(MaxOpacity, IsAnUpperBoundAcrossALegacyStep) {
  const TransferFunction tf(std::vector<ControlPoint>{{0, {1, 1, 1, 0.0}},
                                                      {10, {1, 1, 1, 1.0}},
                                                      {10, {1, 1, 1, 0.1}},
                                                      {20, {1, 1, 1, 0.1}}});
  EXPECT_GT(tf.evaluate(9.9999).a, 0.9999);
  EXPECT_GE(tf.maxOpacity(5, 15), tf.evaluate(9.9999).a);
  // Its table is bounded correctly (the table has no step, only steep entries).
  const TfLut lut = tf.bake(64);
  double sampled = 0.0;
  for (int i = 0; i <= 1000; ++i) sampled = std::max(sampled, lut.sample(5 + 10.0 * i / 1000).a);
  EXPECT_GE(lut.maxOpacity(5, 15), sampled);
}

// BUG (minor, rounding): for a Points widget TransferFunction::maxOpacity computes
// peakOpacity * maxShape = (opacity * peak) * (raw / peak) (tf/transfer_function.cpp,
// peakOpacity(), and tf/widget.cpp, Widget::shapeAt's division by pointsPeak), while evaluate()
// uses opacity * raw (Widget::opacityAt); the two round differently, and the bound is 1 ulp
// below the opacity it bounds at about 2% of values: points {(-300, 0), (-250, 0.4), (-200, 0),
// (-150, 0.9), (-100, 0)}, opacity 0.5, at x = -299.886: evaluate 4.5599999999990364e-4,
// maxOpacity(x, x) 4.5599999999990359e-4. Harmless for skipping (a positive opacity still has a
// positive bound) but not an upper bound as documented.
TEST(MaxOpacity, IsNotBelowAPointsWidgetsOpacityByRounding) {
  Widget pts;
  pts.shape = WidgetShape::Points;
  pts.opacityPoints = {{-300, 0.0}, {-250, 0.4}, {-200, 0.0}, {-150, 0.9}, {-100, 0.0}};
  pts.opacity = 0.5;
  for (CombineRule rule : {CombineRule::MaxOpacity, CombineRule::Additive}) {
    const TransferFunction tf({pts}, rule);
    int below = 0;
    for (int i = 0; i <= 100000; ++i) {
      const double x = -300 + i * 0.002;
      below += tf.evaluate(x).a > tf.maxOpacity(x, x);
    }
    EXPECT_EQ(below, 0) << combineRuleName(rule) << ": values where the bound is below the opacity";
  }
}

TEST(MaxOpacity, TwoDimensionalBoundCoversEveryY) {
  const TransferFunction tf(
      {makeWidget(WidgetShape::Ellipse, {100, 20, 50, 10}, kRed, 0.5, WidgetAxes::ValueGradient),
       makeWidget(WidgetShape::Triangle, {300, 40, 5, 60}, kBlue, 0.8, WidgetAxes::ValueGradient),
       makeWidget(WidgetShape::Rectangle, {350, 420, 0, 8}, kGreen, 0.3, WidgetAxes::ValueGradient)},
      CombineRule::MaxOpacity);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 500);
  for (int k = 0; k < 100; ++k) {
    double a = u(rng), b = u(rng);
    if (b < a) std::swap(a, b);
    double sampled = 0.0;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 60; ++j)
        sampled = std::max(sampled, tf.evaluate(along(a, b, i, 200), j * 1.0).a);
    EXPECT_GE(tf.maxOpacity(a, b), sampled) << "[" << a << ", " << b << "]";
  }
  const TfLut2D t = tf.bake2D(128, 32);
  for (int k = 0; k < 100; ++k) {
    double a = u(rng), b = u(rng);
    if (b < a) std::swap(a, b);
    double sampled = 0.0;
    for (int i = 0; i <= 100; ++i)
      for (int j = 0; j <= 30; ++j)
        sampled = std::max(sampled, t.sample(along(a, b, i, 100), along(t.ylo, t.yhi, j, 30)).a);
    EXPECT_GE(t.maxOpacity(a, b), sampled) << "[" << a << ", " << b << "]";
  }
}

// ---------------------------------------------------------------------------------------------
// Construction

TEST(TransferFunctionConstruction, MixingTwoDimensionalAxesThrows) {
  const Widget a =
      makeWidget(WidgetShape::Ellipse, {0, 0, 1, 1}, kRed, 0.5, WidgetAxes::ValueGradient);
  const Widget b =
      makeWidget(WidgetShape::Rectangle, {0, 1, 0, 1}, kRed, 0.5, WidgetAxes::TwoChannels);
  const std::string m = errorOf([&] { TransferFunction({a, b}, CombineRule::MaxOpacity, "mix"); });
  EXPECT_HAS(m, "'mix' mixes 2D widgets over value-gradient and over two-channels");
  // Same axes, and 1D widgets beside them, are fine.
  Widget c = b;
  c.axes = WidgetAxes::ValueGradient;
  const TransferFunction ok({a, c, box(0, 1, kRed, 1)}, CombineRule::MaxOpacity);
  EXPECT_EQ(ok.axes(), WidgetAxes::ValueGradient);
  EXPECT_TRUE(ok.is2D());
}

TEST(TransferFunctionConstruction, ValidatesEveryWidgetNamingIt) {
  Widget bad = box(5, 1, kRed, 0.5);
  bad.label = "bone";
  const std::string m =
      errorOf([&] { TransferFunction({box(0, 1, kRed, 1), bad}, CombineRule::Additive, "t"); });
  EXPECT_HAS(m, "transfer function 't', widget 1 ('bone')");
  EXPECT_HAS(m, "lo > hi");
}

TEST(TransferFunctionConstruction, WidgetsAreOrderedByZStably) {
  Widget a = box(0, 1, kRed, 1), b = box(0, 1, kGreen, 1), c = box(0, 1, kBlue, 1),
         d = box(0, 1, {1, 1, 0}, 1);
  a.z = 2;
  b.z = -1;
  c.z = 2;
  d.z = 0;
  const TransferFunction tf({a, b, c, d}, CombineRule::MaxOpacity, "z");
  ASSERT_EQ(tf.widgets().size(), 4u);
  EXPECT_EQ(tf.widgets()[0].colour, kGreen);         // z = -1
  EXPECT_EQ(tf.widgets()[1].colour, glm::dvec3(1, 1, 0));  // z = 0
  EXPECT_EQ(tf.widgets()[2].colour, kRed);           // z = 2, first in the list
  EXPECT_EQ(tf.widgets()[3].colour, kBlue);          // z = 2, second
  EXPECT_EQ(tf.name(), "z");
  TransferFunction renamed = tf;
  renamed.setName("other");
  EXPECT_EQ(renamed.name(), "other");
  EXPECT_EQ(tf.opacityUnitDistance, 1.0);
}

}  // namespace
}  // namespace easel
