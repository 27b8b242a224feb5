// The condition formulas in double (tf/condition_program.h): ramps at their extremes, and/or,
// negation, the de-emphasis modes, conditioned evaluation, the limits of SpatialConditions.
#include "tf/condition_program.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/classify/conditions_test_util.h"

namespace easel {
namespace {

TEST(ConditionRamp, SmoothBetweenItsEndsAndAStepWhenTheyMeet) {
  EXPECT_EQ(conditionRamp(0.0, 0.1, 0.3), 0.0);
  EXPECT_EQ(conditionRamp(0.1, 0.1, 0.3), 0.0);
  EXPECT_DOUBLE_EQ(conditionRamp(0.2, 0.1, 0.3), 0.5);
  EXPECT_EQ(conditionRamp(0.3, 0.1, 0.3), 1.0);
  EXPECT_EQ(conditionRamp(1.0, 0.1, 0.3), 1.0);
  // Zero width: a strict step at the threshold, as "> t" reads.
  EXPECT_EQ(conditionRamp(0.2, 0.2, 0.2), 0.0);
  EXPECT_EQ(conditionRamp(0.20001, 0.2, 0.2), 1.0);
  EXPECT_EQ(conditionRamp(0.0, 0.0, 0.0), 0.0);  // "near blood > 0" needs some blood
  EXPECT_EQ(conditionRamp(1.0, 1.0, 1.0), 0.0);  // "> 1" can never be met
  EXPECT_EQ(conditionRamp(1.0, 0.95, 1.0), 1.0);  // a ramp clamped at full presence
  EXPECT_EQ(conditionRamp(std::nan(""), 0.1, 0.3), 0.0);  // NaN never satisfies a condition
  // Monotone: a larger presence never satisfies a `near` term less.
  double last = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double c = conditionRamp(i / 1000.0, 0.02, 0.08);
    EXPECT_GE(c, last);
    last = c;
  }
}

struct Nmd {
  double air = 0, blood = 0, bone = 0;
};

double factorOf(const std::string& rule, Nmd n, ConditionAnd conj = ConditionAnd::Min,
                double width = 0.0) {
  TransferFunction tf = test::withRules(test::airBloodBoneTf(), {rule});
  tf.conditions.conjunction = conj;
  tf.conditions.rampWidth = width;
  const ConditionProgram p = ConditionProgram::compile(tf.conditions);
  std::vector<double> values;
  for (const std::string& m : p.materials)
    values.push_back(m == "air" ? n.air : m == "blood" ? n.blood : n.bone);
  double f = -1.0;
  p.factors(values.data(), &f);
  return f;
}

TEST(ConditionProgram, TermsClausesAndRules) {
  // Zero ramp width: each term is a step at its threshold (near 0.05, inside 0.5 by default).
  EXPECT_EQ(factorOf("air near blood", {0, 0.06, 0}), 1.0);
  EXPECT_EQ(factorOf("air near blood", {0, 0.04, 0}), 0.0);
  EXPECT_EQ(factorOf("air near blood > 0.2", {0, 0.1, 0}), 0.0);
  EXPECT_EQ(factorOf("air inside blood", {0, 0.4, 0}), 0.0);
  EXPECT_EQ(factorOf("air inside blood", {0, 0.6, 0}), 1.0);
  EXPECT_EQ(factorOf("air not near bone", {0, 0, 0.5}), 0.0);
  EXPECT_EQ(factorOf("air near bone < 0.3", {0, 0, 0.1}), 1.0);
  EXPECT_EQ(factorOf("air near blood and not near bone", {0, 0.5, 0.5}), 0.0);
  EXPECT_EQ(factorOf("air near blood or near bone", {0, 0.0, 0.5}), 1.0);
  // and binds tighter than or.
  EXPECT_EQ(factorOf("air near bone or near blood and not near bone", {0, 0.5, 0.5}), 1.0);
  EXPECT_EQ(factorOf("air (near bone or near blood) and not near bone", {0, 0.5, 0.5}), 0.0);
}

TEST(ConditionProgram, MinAndProductConjunctions) {
  // Ramp width 0.2 around 0.05 is clamped to [0, 0.15]: 0.075 sits at its middle.
  const Nmd half{0, 0.075, 0.075};
  const double one = factorOf("air near blood", half, ConditionAnd::Min, 0.2);
  EXPECT_NEAR(one, 0.5, 1e-12);
  EXPECT_NEAR(factorOf("air near blood and near bone", half, ConditionAnd::Min, 0.2), 0.5, 1e-12);
  EXPECT_NEAR(factorOf("air near blood and near bone", half, ConditionAnd::Product, 0.2), 0.25,
              1e-12);
  EXPECT_NEAR(factorOf("air near blood or near bone", half, ConditionAnd::Product, 0.2), 0.5,
              1e-12);
}

TEST(ConditionProgram, FactorBoundsHoldOverTheirRanges) {
  TransferFunction tf = test::withRules(test::airBloodBoneTf(),
                                        {"air near blood > 0.3 and not near bone or inside bone"});
  tf.conditions.rampWidth = 0.4;
  for (ConditionAnd conj : {ConditionAnd::Min, ConditionAnd::Product}) {
    tf.conditions.conjunction = conj;
    const ConditionProgram p = ConditionProgram::compile(tf.conditions);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 2000; ++n) {
      double lo[2], hi[2], v[2];
      for (int c = 0; c < 2; ++c) {
        lo[c] = u(rng);
        hi[c] = lo[c] + (1.0 - lo[c]) * u(rng);
        v[c] = lo[c] + (hi[c] - lo[c]) * u(rng);
      }
      double bound = 0.0, f = 0.0;
      p.factorBounds(lo, hi, &bound);
      p.factors(v, &f);
      ASSERT_LE(f, bound + 1e-15);
    }
  }
  // The bound is what skipping uses: unmet everywhere (no blood, no bone) bounds air at its
  // context opacity.
  tf.conditions.minOpacity = 0.0;
  const ConditionProgram p = ConditionProgram::compile(tf.conditions);
  const double none[2] = {0.0, 0.0};
  double bound = 1.0;
  p.factorBounds(none, none, &bound);
  EXPECT_EQ(bound, 0.0);
  EXPECT_EQ(conditionedMaxOpacity(tf, p, &bound, -1100, -900), 0.0);
  EXPECT_GT(conditionedMaxOpacity(tf, p, &bound, -1100, 300), 0.0);  // blood is not conditioned
}

TEST(ConditionProgram, DeEmphasisModes) {
  ConditionProgram p;
  p.minOpacity = 0.2;
  glm::dvec3 rgb(1.0, 0.0, 0.0);
  double a = 0.5;
  p.mode = DeEmphasis::Opacity;
  deEmphasise(p, 0.0, rgb, a);
  EXPECT_DOUBLE_EQ(a, 0.1);  // the context kept at min_opacity
  EXPECT_EQ(rgb, glm::dvec3(1.0, 0.0, 0.0));
  a = 0.5;
  deEmphasise(p, 1.0, rgb, a);
  EXPECT_DOUBLE_EQ(a, 0.5);  // a satisfied condition leaves the sample alone
  p.mode = DeEmphasis::Saturation;
  deEmphasise(p, 0.0, rgb, a);
  EXPECT_DOUBLE_EQ(a, 0.5);
  EXPECT_NEAR(rgb.r, kLuminance.r, 1e-15);
  EXPECT_NEAR(rgb.g, kLuminance.r, 1e-15);  // grey of the same luminance
  p.mode = DeEmphasis::Both;
  rgb = {0.0, 1.0, 0.0};
  a = 1.0;
  deEmphasise(p, 0.5, rgb, a);
  EXPECT_DOUBLE_EQ(a, 0.6);
  EXPECT_NEAR(rgb.g, 0.5 * kLuminance.g + 0.5, 1e-15);
}

TEST(ConditionProgram, ConditionedEvaluationLeavesOtherWidgetsAlone) {
  TransferFunction tf = test::withRules(test::airBloodBoneTf(), {"air near blood"});
  tf.conditions.minOpacity = 0.1;
  const ConditionProgram p = ConditionProgram::compile(tf.conditions);
  ASSERT_EQ(p.subjects, (std::vector<std::string>{"air"}));
  const double satisfied = 1.0, unmet = 0.0;
  for (double x : {-1000.0, -960.0, 300.0, 1000.0}) {
    const glm::dvec4 plain = tf.evaluate(x);
    const glm::dvec4 full = evaluateConditioned(tf, p, &satisfied, x);
    if (plain.a > 0.0) {
      EXPECT_EQ(full, plain) << x;
    }
  }
  // Unmet: air keeps min_opacity of its opacity; blood and bone are untouched.
  EXPECT_NEAR(evaluateConditioned(tf, p, &unmet, -1000.0).a, 0.05 * 0.1, 1e-17);
  EXPECT_EQ(evaluateConditioned(tf, p, &unmet, 300.0), tf.evaluate(300.0));
}

TEST(SpatialConditions, LimitsAreClearErrors) {
  TransferFunction tf = test::airBloodBoneTf();
  SpatialConditions c;
  c.rules = {parseSpatialRule("air near blood", tf.labels(), "t"),
             parseSpatialRule("air near bone", tf.labels(), "t")};
  EXPECT_HAS(test::errorOf([&] { c.validate("lung.json"); }), "two rules condition 'air'");
  c.rules.pop_back();
  c.nmd.blockSize = 7;
  EXPECT_HAS(test::errorOf([&] { c.validate("lung.json"); }), "must be even");
  c.nmd.blockSize = 18;
  EXPECT_HAS(test::errorOf([&] { c.validate("lung.json"); }), "within [4, 16]");
  c.nmd.blockSize = 8;
  c.minOpacity = std::nan("");
  EXPECT_HAS(test::errorOf([&] { c.validate("lung.json"); }), "min_opacity");
  c.minOpacity = 0.1;
  EXPECT_NO_THROW(c.validate("lung.json"));
  // Five materials do not fit one RGBA8 texture.
  std::vector<Widget> w = tf.widgets();
  for (const char* label : {"fat", "metal", "lung"})
    w.push_back(test::labelled(WidgetShape::Box, {-50, -40, 0, 0}, {1, 1, 1}, 0.1, label));
  TransferFunction many(w, CombineRule::MaxOpacity);
  SpatialConditions m;
  m.rules = {parseSpatialRule("air near blood or near bone or near fat or near metal or near lung",
                              many.labels(), "t")};
  EXPECT_HAS(test::errorOf([&] { m.validate("many.json"); }), "at most 4");
}

}  // namespace
}  // namespace easel
