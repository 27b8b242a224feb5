// Extremes (issue 12), case 7: classifier sums of exactly 0, exactly 1 and slightly above 1.
// P = normaliseWithNullClass(L): {P_0, P_1..P_M}, finite, in [0, 1], summing to 1 (within
// 1e-12), P_0 >= 0, and P_m == L_m exactly where sum L <= 1 (tf/classifiers.h).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/extremes/extremes_util.h"
#include "tf/classifiers.h"

namespace easel {
namespace {

// Compensated sum, so that the check is not limited by the test's own rounding.
long double exactSum(const std::vector<double>& v) {
  long double s = 0.0L, c = 0.0L;
  for (double x : v) {
    const long double y = (long double)x - c;
    const long double t = s + y;
    c = (t - s) - y;
    s = t;
  }
  return s;
}

// Checks one probability vector; returns |sum - 1|. The stated bound on the sum is 1e-12 for up
// to 1000 labels; beyond, normaliseWithNullClass's plain summation of the likelihoods (and so
// P_0 = 1 - that sum) is off by up to M ulps: the bound is M * 2^-52 there (double rounding).
double expectValidProbabilities(const std::vector<double>& likelihoods,
                                const std::vector<double>& p, const std::string& what) {
  EXPECT_EQ(p.size(), likelihoods.size() + 1) << what;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_TRUE(std::isfinite(p[i])) << what << " P" << i;
    EXPECT_GE(p[i], 0.0) << what << " P" << i;
    EXPECT_LE(p[i], 1.0) << what << " P" << i;
  }
  const double err = double(std::abs(exactSum(p) - 1.0L));
  const double bound = std::max(1e-12, double(likelihoods.size()) * 0x1p-52);
  EXPECT_LE(err, bound) << what;
  EXPECT_GE(p[0], 0.0) << what;
  double plain = 0.0;
  for (double l : likelihoods) plain += l;  // the sum as normaliseWithNullClass forms it
  if (plain <= 1.0) {
    for (std::size_t i = 0; i < likelihoods.size(); ++i)
      EXPECT_EQ(p[i + 1], likelihoods[i]) << what << ": left unchanged when the sum is <= 1";
  } else {
    EXPECT_LE(p[0], 1e-15) << what << ": an over-committed set leaves no null class";
  }
  return err;
}

TEST(ClassifierSums, NormalisationAtTheEdges) {
  struct Case {
    const char* name;
    std::vector<double> l;
  };
  const std::vector<Case> cases = {
      {"no labels", {}},
      {"sum exactly 0", {0.0, 0.0, 0.0}},
      {"sum exactly 1", {0.5, 0.25, 0.25}},
      {"single likelihood 1", {1.0}},
      {"0.1 + 0.2 + 0.7 (1 + 2.2e-16 in double)", {0.1, 0.2, 0.7}},
      {"one ulp above 1", {0.5, std::nextafter(0.5, 1.0)}},
      {"1 + 1e-15", {0.5, 0.5 + 1e-15}},
      {"1 + 1e-9", {0.25, 0.25, 0.5 + 1e-9}},
      {"1 and 1e-300 (rounds to 1)", {1.0, 1e-300}},
      {"1000 x 1e-300", std::vector<double>(1000, 1e-300)},
      {"10 x denormal 1e-320", std::vector<double>(10, 1e-320)},
      {"1e6 x 1e-6 (about 1)", std::vector<double>(1000000, 1e-6)},
      {"10 x 1 (sum 10)", std::vector<double>(10, 1.0)},
      {"DBL_MIN and 1", {DBL_MIN, 1.0}},
  };
  double worst = 0.0;
  for (const Case& c : cases) {
    const std::vector<double> p = normaliseWithNullClass(c.l);
    const double err = expectValidProbabilities(c.l, p, c.name);
    worst = std::max(worst, err);
    std::printf("[extremes] classifier sum, %s: |sum P - 1| %.3g, P0 %.3g\n", c.name, err, p[0]);
  }
  EXPECT_EQ(normaliseWithNullClass({0.0, 0.0})[0], 1.0) << "nothing labelled: all null class";
  EXPECT_EQ(normaliseWithNullClass({})[0], 1.0);
  ::testing::Test::RecordProperty("normalisation_worst_sum_error", std::to_string(worst));
}

// Labelled widgets that overlap: "bone" falls from 1 to 0 over [300, 400] where "vessel" rises
// from 0 to 1 over [300 - 1e-6, 400], so their shapes sum to between 1 and 1 + 1e-8 there
// (an exact crossing sums to exactly 1 in double: 1 - t + t rounds back), and a "muscle"
// Gaussian on top takes the sum to ~2. The vessel's likelihood comes from a classifier
// widget (which replaces its visual one). Every value from -100 to 800 in steps of 0.01.
TEST(ClassifierSums, OverlappingLabelledWidgets) {
  using test::widget;
  Widget vesselClassifier =
      widget(WidgetShape::Trapezoid, {300 - 1e-6, 400, 500, 600}, {1, 0, 0}, 1.0, "vessel");
  vesselClassifier.role = WidgetRole::Classifier;
  const TransferFunction crossing(
      {widget(WidgetShape::Trapezoid, {100, 200, 300, 400}, {1, 1, 0.9}, 0.8, "bone"),
       widget(WidgetShape::Box, {0, 700}, {0.9, 0.2, 0.2}, 0.3, "vessel"), vesselClassifier},
      CombineRule::MaxOpacity);
  const TransferFunction withMuscle(
      {widget(WidgetShape::Trapezoid, {100, 200, 300, 400}, {1, 1, 0.9}, 0.8, "bone"),
       widget(WidgetShape::Box, {0, 700}, {0.9, 0.2, 0.2}, 0.3, "vessel"), vesselClassifier,
       widget(WidgetShape::Gaussian, {350, 30, 0, 0}, {0.8, 0.3, 0.3}, 0.5, "muscle")},
      CombineRule::Additive);
  for (const TransferFunction* tf : {&crossing, &withMuscle}) {
    const MaterialClassifiers mc(*tf);
    const std::string name = tf == &crossing ? "bone/vessel crossing" : "bone/vessel/muscle";
    int above = 0, slightlyAbove = 0, exactlyOne = 0;
    double worst = 0.0, maxSum = 0.0;
    for (int n = -10000; n <= 80000; ++n) {
      const double x = n * 0.01;
      const std::vector<double> l = mc.likelihoods(x);
      double s = 0.0;
      for (double v : l) s += v;
      above += s > 1.0;
      slightlyAbove += s > 1.0 && s < 1.0 + 1e-8;
      exactlyOne += s == 1.0;
      maxSum = std::max(maxSum, s);
      const std::vector<double> p = mc.probabilities(x);
      // Only the first failure of a value is worth reading.
      const double err = expectValidProbabilities(l, p, name + " at " + std::to_string(x));
      worst = std::max(worst, err);
      if (::testing::Test::HasFailure()) return;
    }
    std::printf("[extremes] classifiers %s: sums > 1 at %d values (%d of them within 1e-8 of 1), "
                "exactly 1 at %d, max sum %.6f, worst |sum P - 1| %.3g\n",
                name.c_str(), above, slightlyAbove, exactlyOne, maxSum, worst);
    EXPECT_GT(exactlyOne, 0) << name;
    if (tf == &crossing) {
      EXPECT_GT(slightlyAbove, 0) << "the crossing is meant to sum slightly above 1";
    } else {
      EXPECT_GT(maxSum, 1.5);
    }
  }
}

}  // namespace
}  // namespace easel
