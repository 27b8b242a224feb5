// Material classifiers (tf/classifiers.h) and semantic labels (tf/labels.h): likelihoods per
// label, classifier widgets replacing visual ones, the null-class normalisation and the
// thesis's equivalence (where the likelihoods sum to at most 1, adding the null class leaves
// them unchanged), its extremes, and the label vocabulary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "tf/classifiers.h"
#include "tf/labels.h"
#include "tests/tf/tf_test_util.h"

namespace easel {
namespace {

constexpr double kTol = 1e-12;

Widget labelled(WidgetShape shape, std::array<double, 4> p, const std::string& label,
                double opacity = 1.0, WidgetRole role = WidgetRole::Visual) {
  Widget w = test::makeWidget(shape, p, {1, 1, 1}, opacity);
  w.label = label;
  w.role = role;
  return w;
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

// ---------------------------------------------------------------------------------------------
// Likelihoods from a transfer function

// bone: a ramp 150..1000 and a gaussian at 0 (sigma 50); soft tissue: a faint trapezoid;
// plus an unlabelled widget and a disabled labelled one.
TransferFunction tissues() {
  Widget unlabelled = labelled(WidgetShape::Box, {-2000, 3000, 0, 0}, "", 0.01);
  Widget off = labelled(WidgetShape::Box, {-2000, 3000, 0, 0}, "metal");
  off.enabled = false;
  return TransferFunction(
      {labelled(WidgetShape::Ramp, {150, 1000, 0, 0}, "bone", 0.7),
       labelled(WidgetShape::Trapezoid, {-200, -20, 100, 220}, "soft-tissue", 0.05),
       labelled(WidgetShape::Gaussian, {0, 50, 0, 0}, "bone", 0.3), unlabelled, off},
      CombineRule::MaxOpacity, "tissues");
}

TEST(MaterialClassifiers, LabelsAreSortedDistinctAndExcludeDisabledWidgets) {
  const TransferFunction tf = tissues();
  EXPECT_EQ(tf.labels(), (std::vector<std::string>{"bone", "soft-tissue"}));
  const MaterialClassifiers c(tf);
  EXPECT_EQ(c.labels(), (std::vector<std::string>{"bone", "soft-tissue"}));
  EXPECT_EQ(c.indexOf("bone"), 0);
  EXPECT_EQ(c.indexOf("soft-tissue"), 1);
  EXPECT_EQ(c.indexOf("metal"), -1);  // disabled
  EXPECT_EQ(c.indexOf("air"), -1);
  EXPECT_EQ(c.indexOf(""), -1);
  EXPECT_EQ(c.indexOf("zzz"), -1);
  // Classifier-role labels count too.
  const TransferFunction withClassifier(
      {labelled(WidgetShape::Box, {0, 1, 0, 0}, "lung", 1.0, WidgetRole::Classifier),
       labelled(WidgetShape::Box, {0, 1, 0, 0}, "air"),
       labelled(WidgetShape::Box, {2, 3, 0, 0}, "air")},
      CombineRule::MaxOpacity);
  EXPECT_EQ(withClassifier.labels(), (std::vector<std::string>{"air", "lung"}));
  // No labelled widgets: no classes, only the null class.
  const TransferFunction plain({labelled(WidgetShape::Box, {0, 1, 0, 0}, "")},
                               CombineRule::MaxOpacity);
  const MaterialClassifiers none(plain);
  EXPECT_TRUE(none.labels().empty());
  EXPECT_TRUE(none.likelihoods(0.5).empty());
  EXPECT_EQ(none.probabilities(0.5), std::vector<double>{1.0});
}

TEST(MaterialClassifiers, LikelihoodIsTheLargestShapeOfTheLabelsWidgets) {
  const MaterialClassifiers c(tissues());
  // At 0: bone's gaussian peaks (its ramp is 0); soft tissue on its plateau. The widgets'
  // opacities (0.3, 0.05) do not matter: a likelihood is the shape, peak 1.
  std::vector<double> l = c.likelihoods(0);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], 1.0);
  EXPECT_EQ(l[1], 1.0);
  // At 25: gaussian exp(-0.125); soft tissue 1.
  l = c.likelihoods(25);
  EXPECT_NEAR(l[0], std::exp(-0.125), kTol);
  EXPECT_EQ(l[1], 1.0);
  // At 160: ramp 10/850 against gaussian exp(-0.5 * 3.2^2); soft tissue 1 - 60/120.
  l = c.likelihoods(160);
  EXPECT_NEAR(l[0], std::max(10.0 / 850.0, std::exp(-0.5 * 3.2 * 3.2)), kTol);
  EXPECT_NEAR(l[1], 0.5, kTol);
  // At 575: ramp half-way; soft tissue 0.
  l = c.likelihoods(575);
  EXPECT_NEAR(l[0], 0.5, kTol);
  EXPECT_EQ(l[1], 0.0);
  // Far above: the ramp holds 1.
  EXPECT_EQ(c.likelihoods(5000)[0], 1.0);
  // Far below: nothing.
  EXPECT_EQ(c.likelihoods(-5000), (std::vector<double>{0.0, 0.0}));
}

TEST(MaterialClassifiers, ClassifierWidgetsReplaceTheVisualWidgetsOfTheirLabel) {
  Widget visualBone = labelled(WidgetShape::Ramp, {150, 1000, 0, 0}, "bone", 0.7);
  Widget classifierBone =
      labelled(WidgetShape::Box, {300, 2000, 0, 0}, "bone", 1.0, WidgetRole::Classifier);
  Widget visualLung = labelled(WidgetShape::Box, {-900, -500, 0, 0}, "lung", 0.1);
  const TransferFunction tf({visualBone, classifierBone, visualLung}, CombineRule::MaxOpacity);
  const MaterialClassifiers c(tf);
  ASSERT_EQ(c.labels(), (std::vector<std::string>{"bone", "lung"}));
  // The visual ramp would give 50/850 at 200 and 1 at 2500; the classifier box gives 0 there.
  EXPECT_EQ(c.likelihoods(200)[0], 0.0);
  EXPECT_EQ(c.likelihoods(500)[0], 1.0);
  EXPECT_EQ(c.likelihoods(2500)[0], 0.0);
  // Lung has no classifier widget: its visual widget classifies it.
  EXPECT_EQ(c.likelihoods(-700)[1], 1.0);
  // Drawing is unchanged: the classifier widget is never drawn.
  EXPECT_NEAR(tf.evaluate(575).a, 0.35, kTol);
  EXPECT_NEAR(tf.evaluate(200).a, 0.7 * 50.0 / 850.0, kTol);
  EXPECT_EQ(tf.evaluate(1500).a, 0.7);

  // A disabled classifier widget replaces nothing.
  classifierBone.enabled = false;
  const MaterialClassifiers d(
      TransferFunction({visualBone, classifierBone, visualLung}, CombineRule::MaxOpacity));
  EXPECT_NEAR(d.likelihoods(200)[0], 50.0 / 850.0, kTol);
  EXPECT_EQ(d.likelihoods(2500)[0], 1.0);
}

TEST(MaterialClassifiers, TwoDimensionalLikelihoods) {
  Widget e;
  e.shape = WidgetShape::Ellipse;
  e.axes = WidgetAxes::ValueGradient;
  e.p = {100, 50, 10, 5};
  e.label = "blood";
  const MaterialClassifiers c(TransferFunction({e}, CombineRule::MaxOpacity));
  EXPECT_EQ(c.likelihoods(100, 50)[0], 1.0);
  EXPECT_EQ(c.likelihoods(105, 52.5)[0], 0.5);
  EXPECT_EQ(c.likelihoods(100, 0)[0], 0.0);
  const std::vector<double> p = c.probabilities(105, 52.5);
  EXPECT_EQ(p, (std::vector<double>{0.5, 0.5}));
}

TEST(MaterialClassifiers, ProbabilitiesSumToOneWithANonNegativeNullClass) {
  // Overlapping labels that over-commit (sum > 1) in places.
  const TransferFunction tf(
      {labelled(WidgetShape::Trapezoid, {-100, 0, 100, 200}, "soft-tissue"),
       labelled(WidgetShape::Ramp, {50, 400, 0, 0}, "bone"),
       labelled(WidgetShape::Gaussian, {150, 40, 0, 0}, "contrast"),
       labelled(WidgetShape::Box, {120, 180, 0, 0}, "calcium", 1.0, WidgetRole::Classifier)},
      CombineRule::Additive);
  const MaterialClassifiers c(tf);
  ASSERT_EQ(c.labels().size(), 4u);
  int overCommitted = 0, underCommitted = 0;
  for (double x = -300; x <= 600; x += 0.5) {
    const std::vector<double> l = c.likelihoods(x);
    const std::vector<double> p = c.probabilities(x);
    ASSERT_EQ(p.size(), 5u);
    EXPECT_NEAR(sum(p), 1.0, kTol) << x;
    EXPECT_GE(p[0], 0.0) << x;
    for (double q : p) {
      EXPECT_GE(q, 0.0) << x;
      EXPECT_LE(q, 1.0) << x;
    }
    EXPECT_EQ(p, normaliseWithNullClass(l)) << x;
    if (sum(l) > 1.0) ++overCommitted;
    else ++underCommitted;
  }
  EXPECT_GT(overCommitted, 100);  // the sweep exercises both branches
  EXPECT_GT(underCommitted, 100);
}

// BUG: MaterialClassifiers keeps `const Widget*` into its own widgets_ copy, but its implicit
// copy constructor and copy assignment copy those pointers verbatim, so a copy still reads the
// original's widgets (tf/classifiers.h, members_ / widgets_; tf/classifiers.cpp constructor):
// after `MaterialClassifiers b = a; a = c;` b.likelihoods(5) is 0 (c's box at 1000..2000)
// instead of 1 (a's box at 0..10), and once `a` is destroyed b reads freed memory. The header
// says the copy exists so that "classifiers outlive the function they came from"; they should
// equally outlive (and not follow) the classifier object they were copied from.
TEST(MaterialClassifiers, ACopyDoesNotDependOnTheOriginal) {
  const TransferFunction nearTf({labelled(WidgetShape::Box, {0, 10, 0, 0}, "bone")},
                              CombineRule::MaxOpacity);
  const TransferFunction farTf({labelled(WidgetShape::Box, {1000, 2000, 0, 0}, "bone")},
                             CombineRule::MaxOpacity);
  MaterialClassifiers a(nearTf);
  const MaterialClassifiers b = a;
  ASSERT_EQ(b.likelihoods(5), std::vector<double>{1.0});
  const MaterialClassifiers c(farTf);
  a = c;  // same number of widgets: vector assignment reuses a's storage, element by element
  EXPECT_EQ(a.likelihoods(5), std::vector<double>{0.0});
  EXPECT_EQ(b.likelihoods(5), std::vector<double>{1.0}) << "the copy follows the original";
  EXPECT_EQ(b.likelihoods(1500), std::vector<double>{0.0}) << "the copy follows the original";
}

TEST(MaterialClassifiers, OutliveTheFunctionTheyCameFrom) {
  const MaterialClassifiers c = [] { return MaterialClassifiers(tissues()); }();
  EXPECT_EQ(c.likelihoods(0), (std::vector<double>{1.0, 1.0}));
  EXPECT_NEAR(c.likelihoods(575)[0], 0.5, kTol);
}

// ---------------------------------------------------------------------------------------------
// normaliseWithNullClass

TEST(NullClass, UnderCommittedLikelihoodsAreUnchangedAndTheNullClassTakesTheRest) {
  const std::vector<double> l = {0.2, 0.3};
  const std::vector<double> p = normaliseWithNullClass(l);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[1], 0.2);  // exactly
  EXPECT_EQ(p[2], 0.3);
  EXPECT_EQ(p[0], 1.0 - (0.2 + 0.3));
  // Summing to exactly 1: unchanged, null class 0.
  EXPECT_EQ(normaliseWithNullClass({0.5, 0.25, 0.25}), (std::vector<double>{0.0, 0.5, 0.25, 0.25}));
}

TEST(NullClass, ThesisEquivalenceAddingTheNullClassLeavesThemUnchanged) {
  // For likelihoods summing to S <= 1, completing them with L_0 = 1 - S and normalising the
  // completed set by its sum (which is 1) changes nothing: the null-class normalisation equals
  // the plain one there. Checked exactly (the likelihoods) and to rounding (the completed set).
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t m = 1 + std::size_t(trial % 9);
    std::vector<double> l(m);
    for (double& v : l) v = u(rng);
    const double target = u(rng);  // scale so that the sum is `target` <= 1
    const double s0 = sum(l);
    for (double& v : l) v *= target / s0;
    if (sum(l) > 1.0) continue;
    const std::vector<double> p = normaliseWithNullClass(l);
    ASSERT_EQ(p.size(), m + 1);
    double total = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      EXPECT_EQ(p[i + 1], l[i]) << "trial " << trial;  // bit for bit
      total += l[i];
    }
    EXPECT_EQ(p[0], 1.0 - total) << "trial " << trial;
    // The completed set normalised by its own sum.
    std::vector<double> completed = {1.0 - total};
    completed.insert(completed.end(), l.begin(), l.end());
    const double cs = sum(completed);
    for (std::size_t i = 0; i <= m; ++i) EXPECT_NEAR(completed[i] / cs, p[i], 1e-15);
    ++checked;
  }
  EXPECT_GT(checked, 1900);
}

TEST(NullClass, OverCommittedLikelihoodsAreDividedByTheirSum) {
  const std::vector<double> p = normaliseWithNullClass({0.6, 0.9});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[1], 0.4, kTol);
  EXPECT_NEAR(p[2], 0.6, kTol);
  EXPECT_EQ(p[0], 0.0);
  EXPECT_NEAR(p[2] / p[1], 1.5, kTol);  // relative magnitudes kept
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<double> l(2 + std::size_t(trial % 7));
    for (double& v : l) v = 0.55 + 0.45 * u(rng);  // two or more: the sum is > 1
    const double s = sum(l);
    ASSERT_GT(s, 1.0);
    const std::vector<double> q = normaliseWithNullClass(l);
    EXPECT_GE(q[0], 0.0);
    EXPECT_LT(q[0], 1e-15);
    EXPECT_NEAR(sum(q), 1.0, kTol);
    for (std::size_t i = 0; i < l.size(); ++i) {
      EXPECT_NEAR(q[i + 1], l[i] / s, kTol);
      EXPECT_NEAR(q[i + 1] / q[1], l[i] / l[0], 1e-12);
    }
  }
}

TEST(NullClass, Extremes) {
  // All zero: everything is the null class.
  EXPECT_EQ(normaliseWithNullClass({0, 0, 0}), (std::vector<double>{1, 0, 0, 0}));
  // One likelihood exactly 1: it takes everything.
  EXPECT_EQ(normaliseWithNullClass({0, 1, 0}), (std::vector<double>{0, 0, 1, 0}));
  EXPECT_EQ(normaliseWithNullClass({1}), (std::vector<double>{0, 1}));
  // Many labels, each 1: each 1/M.
  for (std::size_t m : {2u, 3u, 7u, 1000u}) {
    const std::vector<double> p = normaliseWithNullClass(std::vector<double>(m, 1.0));
    ASSERT_EQ(p.size(), m + 1);
    EXPECT_GE(p[0], 0.0);
    EXPECT_LT(p[0], 1e-12);
    for (std::size_t i = 1; i <= m; ++i) EXPECT_NEAR(p[i], 1.0 / double(m), 1e-15) << m;
    EXPECT_NEAR(sum(p), 1.0, kTol);
  }
  // Tiny values: no underflow to 0/0.
  for (double tiny : {1e-300, 4.9e-324}) {
    const std::vector<double> p = normaliseWithNullClass({tiny, tiny, 0.0});
    ASSERT_EQ(p.size(), 4u);
    for (double q : p) EXPECT_TRUE(std::isfinite(q)) << tiny;
    EXPECT_EQ(p[0], 1.0);
    EXPECT_EQ(p[1], tiny);
    EXPECT_EQ(p[2], tiny);
    EXPECT_EQ(p[3], 0.0);
  }
  // A tiny likelihood beside an over-committed set keeps its proportion.
  const std::vector<double> mixed = normaliseWithNullClass({1.0, 1.0, 1e-300});
  EXPECT_NEAR(mixed[1], 0.5, kTol);
  EXPECT_NEAR(mixed[3], 0.5e-300, 1e-312);
  // Empty: only the null class.
  EXPECT_EQ(normaliseWithNullClass({}), std::vector<double>{1.0});
}

// ---------------------------------------------------------------------------------------------
// Labels

TEST(Labels, VocabularyHasTheNamesLaterFeaturesLookUp) {
  const std::vector<std::string>& v = labelVocabulary();
  for (const char* name : {"air", "lung", "fat", "soft-tissue", "blood", "contrast", "bone",
                           "metal", "muscle", "vessel", "calcium", "skin"}) {
    EXPECT_NE(std::find(v.begin(), v.end(), name), v.end()) << name;
    EXPECT_TRUE(isVocabularyLabel(name)) << name;
  }
  // Every vocabulary entry is already canonical.
  for (const std::string& name : v) EXPECT_EQ(canonicalLabel(name), name);
  EXPECT_TRUE(isVocabularyLabel("Soft Tissue"));
  EXPECT_TRUE(isVocabularyLabel("BONE"));
  EXPECT_FALSE(isVocabularyLabel("my tumour"));
  EXPECT_FALSE(isVocabularyLabel(""));
}

TEST(Labels, CanonicalFormIsLowerCaseWithHyphens) {
  EXPECT_EQ(canonicalLabel("Soft Tissue"), "soft-tissue");
  EXPECT_EQ(canonicalLabel("soft_tissue"), "soft-tissue");
  EXPECT_EQ(canonicalLabel("SOFT-TISSUE"), "soft-tissue");
  EXPECT_EQ(canonicalLabel("  Soft Tissue "), "soft-tissue");  // ends trimmed
  EXPECT_EQ(canonicalLabel("White Matter"), "white-matter");
  EXPECT_EQ(canonicalLabel("My Tumour"), "my-tumour");  // free text keeps its words
  EXPECT_EQ(canonicalLabel(""), "");
  EXPECT_EQ(canonicalLabel(" _ "), "");
}

TEST(Labels, NearMissesGetASuggestionFreeTextDoesNot) {
  EXPECT_NE(labelSuggestion("boen").find("'bone'"), std::string::npos) << labelSuggestion("boen");
  EXPECT_EQ(labelSuggestion("Soft Tisue"), " (did you mean 'soft-tissue'?)");
  EXPECT_NE(labelSuggestion("contrst").find("'contrast'"), std::string::npos);
  EXPECT_EQ(labelSuggestion("bone"), "");       // a vocabulary label needs none
  EXPECT_EQ(labelSuggestion("Soft Tissue"), "");
  EXPECT_EQ(labelSuggestion("my tumour"), "");  // free text is allowed
  EXPECT_EQ(labelSuggestion("ai"), "");         // too short to guess
  EXPECT_EQ(labelSuggestion(""), "");
}

}  // namespace
}  // namespace easel
