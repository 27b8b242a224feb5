// Boundary-aware reconstruction's pieces against known answers: kernel normalisation at every
// denominator down to 0, the weights' derivatives, the features a function defines and the
// errors it gets, and the reference sampler at the extremes (solid material, a sharp air-bone
// edge, a feature absent from the data, eight features, overlapping classifiers, NaN voxels).
#include "classify/boundary_aware.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "data/error.h"
#include "renderer/reference/feature_opacity.h"
#include "tests/classify/boundary_test_util.h"

namespace easel {
namespace {

using test::filledVolume;

TEST(BoundaryKernel, NoDenominatorBlowsUp) {
  for (double den : {0.0, 1e-300, 1e-30, 1e-12, 0.1299}) {
    KernelSums s;
    s.num = 1e-27;  // as a voxel of 1000 HU with probability 1e-30 would give
    s.den = den;
    s.weight = 1.0;
    s.gradNum = glm::dvec3(1e-27);
    s.gradDen = glm::dvec3(den);
    const FeatureValue v = normaliseKernel(s, kMinValidityLow, 0.6);
    EXPECT_FALSE(v.defined) << den;
    EXPECT_EQ(v.validity, 0.0) << den;
    EXPECT_TRUE(std::isfinite(v.z) && std::isfinite(v.gradient.x)) << den;
  }
  KernelSums none;  // an empty footprint
  EXPECT_FALSE(normaliseKernel(none, 0.4, 0.6).defined);
}

TEST(BoundaryKernel, NormalisesRelativeToTheOrigin) {
  KernelSums s;
  s.origin = 1000.0;
  s.weight = 2.0;
  s.den = 1.6;           // D = 0.8: fully valid
  s.num = 1.6 * -960.0;  // every weighted voxel 960 below the origin
  s.gradDen = glm::dvec3(0.2, 0.0, -0.4);
  s.gradNum = glm::dvec3(0.2, 0.0, -0.4) * -960.0;
  const FeatureValue v = normaliseKernel(s, 0.4, 0.6);
  ASSERT_TRUE(v.defined);
  EXPECT_DOUBLE_EQ(v.validity, 1.0);
  EXPECT_DOUBLE_EQ(v.z, 40.0);
  EXPECT_NEAR(glm::length(v.gradient), 0.0, 1e-12);  // uniform neighbourhood: flat
  EXPECT_NEAR(smoothstep(0.4, 0.6, 0.5), 0.5, 1e-15);
}

TEST(BoundaryKernel, WeightDerivativesMatchFiniteDifferences) {
  BoundaryAwareSettings gauss, tent;
  gauss.sigma = 0.8;
  tent.wideKernel = WideKernel::Tent;
  const double h = 1e-6;
  for (double d : {-1.7, -0.6, -0.2, 0.3, 0.9, 1.4, 1.9}) {
    // The weights are functions of d = x_i - p: their derivative in p is -dw/dd.
    auto fd = [&](auto w) { return -(w(d + h).w - w(d - h).w) / (2 * h); };
    EXPECT_NEAR(wideWeight(gauss, d).dw, fd([&](double x) { return wideWeight(gauss, x); }), 1e-6);
    EXPECT_NEAR(wideWeight(tent, d).dw, fd([&](double x) { return wideWeight(tent, x); }), 1e-6);
    if (std::abs(d) < 1.0) {
      EXPECT_NEAR(trilinearWeight(d).dw, fd([](double x) { return trilinearWeight(x); }), 1e-6);
    }
  }
  EXPECT_EQ(trilinearWeight(1.0).w, 0.0);
  EXPECT_EQ(wideWeight(tent, 2.0).w, 0.0);
}

TEST(BoundaryFeatures, OnePerLabelWithADrawnWidget) {
  const BoundaryFeatures f = BoundaryFeatures::of(test::softTissueShellTf(), 256, "test");
  EXPECT_EQ(f.labels, (std::vector<std::string>{"bone", "soft-tissue"}));  // air only classifies
  EXPECT_EQ(f.lo, -2000.0);  // the air classifier's range is in the domain
  EXPECT_EQ(f.hi, 2100.0);
  // Each visual table is its own widget alone.
  EXPECT_NEAR(f.visual[1].sample(40.0).a, 0.05, 1e-7);
  EXPECT_EQ(f.visual[1].sample(1000.0).a, 0.0);
  EXPECT_NEAR(f.visual[0].sample(1000.0).a, 0.02, 1e-7);
}

TEST(BoundaryFeatures, RefusesWhatItCannotReconstruct) {
  auto message = [](const TransferFunction& tf) {
    try {
      BoundaryFeatures::of(tf, 256, "scene.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Widget unlabelled = test::softWidget();
  unlabelled.label.clear();
  EXPECT_NE(
      message(TransferFunction({unlabelled}, CombineRule::MaxOpacity))
          .find("scene.json: boundary-aware reconstruction: widget 0 (trapezoid) has no label"),
      std::string::npos);
  EXPECT_NE(message(TransferFunction({test::airWidget()}, CombineRule::MaxOpacity))
                .find("draws no labelled widget"),
            std::string::npos);
  std::vector<Widget> nine;
  for (int i = 0; i < 9; ++i) {
    Widget w = test::softWidget();
    w.p = {100.0 * i, 100.0 * i + 10, 100.0 * i + 20, 100.0 * i + 30};
    w.label = "material-" + std::to_string(i);
    nine.push_back(w);
  }
  EXPECT_NE(message(TransferFunction(nine, CombineRule::MaxOpacity)).find("9 labels"),
            std::string::npos);
  Widget ellipse;
  ellipse.shape = WidgetShape::Ellipse;
  ellipse.axes = WidgetAxes::TwoChannels;
  ellipse.p = {40, 10, 50, 20};
  ellipse.label = "soft-tissue";
  // Over two channels it is a feature like any other: its visual is a 2D table over the
  // feature's signal in both channels.
  const BoundaryFeatures two =
      BoundaryFeatures::of(TransferFunction({ellipse}, CombineRule::MaxOpacity), 64, "two.json");
  EXPECT_TRUE(two.overChannels);
  EXPECT_EQ(two.visual2D.size(), 1u);
}

TEST(BoundarySettings, ValidationNamesTheSetting) {
  BoundaryAwareSettings s;
  EXPECT_NO_THROW(s.validate("x"));
  auto fails = [](BoundaryAwareSettings b, const char* what) {
    try {
      b.validate("scene.json: /render");
    } catch (const Error& e) {
      return std::string(e.what()).find(what) != std::string::npos;
    }
    return false;
  };
  s.sigma = 0.0;
  EXPECT_TRUE(fails(s, "sigma"));
  s.sigma = 4.5;
  EXPECT_TRUE(fails(s, "sigma"));
  s = {};
  s.solidLow = 0.9, s.solidHigh = 0.8;
  EXPECT_TRUE(fails(s, "solid support band"));
  s = {};
  s.validityLow = 0.05;
  EXPECT_TRUE(fails(s, "validity band"));
  s.validityLow = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(fails(s, "validity band"));
}

struct Reference {
  std::shared_ptr<const BoundaryAwareData> data;
  std::unique_ptr<BoundaryAwareReference> sampler;
  Reference(const Volume& v, const TransferFunction& tf, BoundaryAwareSettings s = {}) {
    data = computeBoundaryAware(v, tf, 1024, "test", 1);
    sampler = std::make_unique<BoundaryAwareReference>(v, *data, s);
  }
  std::vector<FeatureContribution> at(const glm::dvec3& p) const {
    std::vector<FeatureContribution> out;
    EXPECT_TRUE(sampler->sample(p, &out));
    return out;
  }
};

TEST(BoundaryReference, SolidMaterialIsThePlainWidget) {
  const Volume v = filledVolume({12, 12, 12}, [](int, int, int) { return 40.0f; });
  const Reference r(v, test::softTissueShellTf());
  const auto c = r.at({5.3, 6.1, 4.7});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(r.data->features.labels[std::size_t(c[0].feature)], "soft-tissue");
  EXPECT_NEAR(c[0].alpha, 0.05, 1e-7);
  EXPECT_DOUBLE_EQ(c[0].beta, 1.0);
  EXPECT_EQ(glm::length(c[0].gradient), 0.0);  // exactly flat: no shading speckle
}

// Voxels exactly -1000 | 1000 HU: interpolation passes through soft tissue, the voxels never do.
TEST(BoundaryReference, SharpAirBoneEdgeHasNoSoftTissue) {
  const Volume v =
      filledVolume({16, 8, 8}, [](int i, int, int) { return i < 8 ? -1000.0f : 1000.0f; });
  const TransferFunction tf = test::softTissueShellTf();
  const RenderJob standard = test::boundaryJob(v, tf, Reconstruction::Standard);
  const RenderJob aware = test::boundaryJob(v, tf, Reconstruction::BoundaryAware);
  const FeatureOpacity softStandard(standard, "soft-tissue"), softAware(aware, "soft-tissue");
  double plain = 0.0, boundary = 0.0;
  for (double x = 6.0; x <= 9.0; x += 0.01) {
    plain += softStandard.at({x, 3.5, 3.5});
    boundary += softAware.at({x, 3.5, 3.5});
  }
  EXPECT_GT(plain, 0.0);
  EXPECT_EQ(boundary, 0.0);
}

TEST(BoundaryReference, AFeatureAbsentFromTheDataContributesNothing) {
  const Volume v =
      filledVolume({12, 12, 12}, [](int i, int, int) { return i < 6 ? 40.0f : 1000.0f; });
  Widget blood =
      test::labelled(WidgetShape::Trapezoid, {2500, 2600, 2800, 2900}, {1, 0, 0}, 0.3, "blood");
  const TransferFunction tf({test::airWidget(), test::softWidget(), test::boneWidget(), blood},
                            CombineRule::MaxOpacity);
  const Reference r(v, tf);
  for (double x = 0.0; x <= 11.0; x += 0.25)
    for (const FeatureContribution& c : r.at({x, 5.5, 5.5})) {
      EXPECT_NE(r.data->features.labels[std::size_t(c.feature)], "blood");
      EXPECT_TRUE(std::isfinite(c.alpha) && std::isfinite(c.rgb.r) && std::isfinite(c.gradient.x));
    }
}

TEST(BoundaryReference, EightFeaturesInTwoGroups) {
  const TransferFunction tf = test::eightFeatureTf(100.0, CombineRule::Additive);
  // Slabs of 0, 100, ..., 700 along x, two voxels each.
  const Volume v = filledVolume({16, 6, 6}, [](int i, int, int) { return float(100 * (i / 2)); });
  const Reference r(v, tf);
  ASSERT_EQ(r.data->support.size(), 2u);
  ASSERT_EQ(r.data->probabilities.size(), 2u);
  std::vector<bool> seen(8, false);
  for (double x = 0.5; x <= 14.5; x += 2.0) {
    const auto c = r.at({x, 2.5, 2.5});
    ASSERT_FALSE(c.empty()) << x;
    for (const FeatureContribution& f : c) seen[std::size_t(f.feature)] = true;
  }
  for (int m = 0; m < 8; ++m) EXPECT_TRUE(seen[std::size_t(m)]) << m;
}

TEST(BoundaryReference, OverlappingClassifiersShareAVoxel) {
  // Soft tissue and a "muscle" widget over the same values: P = 1/2 each at 40 HU.
  Widget muscle = test::softWidget(0.05);
  muscle.label = "muscle";
  muscle.colour = {0.8, 0.2, 0.2};
  const TransferFunction tf({test::softWidget(), muscle}, CombineRule::MaxOpacity);
  const Volume v = filledVolume({10, 10, 10}, [](int, int, int) { return 40.0f; });
  const Reference r(v, tf);
  EXPECT_NEAR(r.data->probabilities[0].at(0, 3, 3, 3), 128.0 / 255.0, 1e-12);
  const auto c = r.at({4.5, 4.5, 4.5});
  ASSERT_EQ(c.size(), 2u);  // both: D = 1/2 is within the validity band
  EXPECT_NEAR(c[0].alpha, c[1].alpha, 1e-12);
  EXPECT_GT(c[0].alpha, 0.0);
  EXPECT_LT(c[0].alpha, 0.05);
}

TEST(BoundaryReference, NonFiniteVoxelsMakeTheSampleTransparent) {
  const Volume v = filledVolume({10, 10, 10}, [](int i, int j, int k) {
    return i == 5 && j == 5 && k == 5 ? std::numeric_limits<float>::quiet_NaN() : 40.0f;
  });
  const Reference r(v, test::softTissueShellTf());
  std::vector<FeatureContribution> out;
  EXPECT_FALSE(r.sampler->sample({4.5, 4.5, 4.5}, &out));
  EXPECT_TRUE(r.sampler->sample({1.5, 1.5, 1.5}, &out));
  EXPECT_EQ(out.size(), 1u);
}

// A feature whose support is 0 is skipped without summing its kernels: exact because such a
// feature's kernels hold less than kMinValidityLow of it (docs/boundary-aware.md, "Skipping").
TEST(BoundaryReference, ZeroSupportHidesNoValidFeature) {
  // One voxel whose soft-tissue probability (0.125) averages to under half a quantum in its
  // blocks, among air.
  Widget soft = test::softWidget();
  const Volume v = filledVolume({12, 12, 12}, [](int i, int j, int k) {
    return i == 6 && j == 6 && k == 6 ? -137.5f : -1000.0f;  // P(soft) = 12.5/100
  });
  const TransferFunction tf({test::airWidget(), soft}, CombineRule::MaxOpacity);
  const Reference r(v, tf);
  EXPECT_EQ(r.sampler->support({6.0, 6.0, 6.0})[0], 0.0);
  // The most any kernel there can hold of it (every weight on that voxel) stays below validity.
  EXPECT_LT(r.data->probabilities[0].at(0, 6, 6, 6), kMinValidityLow);
  EXPECT_GT(r.data->probabilities[0].at(0, 6, 6, 6), 0.12);
  EXPECT_TRUE(r.at({6.0, 6.0, 6.0}).empty());
}

}  // namespace
}  // namespace easel

namespace easel {
namespace {

std::string refusal(const RenderJob& job) {
  try {
    job.checkSupported();
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(BoundaryJob, RefusesCombinationsThatDoNotExist) {
  const Volume v = filledVolume({8, 8, 8}, [](int, int, int) { return 40.0f; });
  const TransferFunction tf = test::softTissueShellTf();
  RenderJob job = test::boundaryJob(v, tf, Reconstruction::BoundaryAware, 16);
  EXPECT_EQ(refusal(job), "accepted");
  job.settings.classification = Classification::Pre;
  EXPECT_NE(refusal(job).find("use classification \"post\""), std::string::npos);
  job.settings.classification = Classification::Post;
  job.settings.kernel = Kernel::TricubicBSpline;
  EXPECT_NE(refusal(job).find("use kernel \"trilinear\""), std::string::npos);
  job.settings.kernel = Kernel::Trilinear;
  job.settings.tfTableSize = 512;  // the features were derived for another table
  EXPECT_NE(refusal(job).find("no feature support over this volume"), std::string::npos);
  job.settings.tfTableSize = kDefaultTfTableSize;
  job.boundary.reset();
  EXPECT_NE(refusal(job).find("computeBoundaryAware"), std::string::npos);
  job.settings.boundaryAware.sigma = -1.0;
  EXPECT_NE(refusal(job).find("sigma"), std::string::npos);
}

}  // namespace
}  // namespace easel

namespace easel {
namespace {

// A (value, gradient magnitude) widget maps each feature's own signal and its gradient: soft
// tissue drawn only where it is flat.
TransferFunction flatSoftTissueTf() {
  Widget flat = test::softWidget(0.1);
  flat.shape = WidgetShape::Rectangle;
  flat.axes = WidgetAxes::ValueGradient;
  flat.p = {-150.0, 200.0, 0.0, 30.0};
  return TransferFunction({test::airWidget(), flat, test::boneWidget()}, CombineRule::MaxOpacity,
                          "flat soft tissue");
}

TEST(BoundaryGradient, FeaturesAreMappedOverTheirOwnGradient) {
  const TransferFunction tf = flatSoftTissueTf();
  const BoundaryFeatures f = BoundaryFeatures::of(tf, 256, "test");
  ASSERT_TRUE(f.overGradient);
  EXPECT_EQ(f.visual2D.size(), 2u);
  EXPECT_NEAR(f.visualAt(1, 40.0, 10.0).a, 0.1, 1e-7);
  EXPECT_EQ(f.visualAt(1, 40.0, 60.0).a, 0.0);
  // Flat soft tissue is drawn; a soft-tissue ramp of 50 HU per voxel is not.
  const Volume flat = test::filledVolume({10, 10, 10}, [](int, int, int) { return 40.0f; });
  const Volume ramp =
      test::filledVolume({10, 10, 10}, [](int i, int, int) { return float(-60 + 50 * (i % 4)); });
  auto softAlpha = [&](const Volume& v) {
    const auto data = computeBoundaryAware(v, tf, 256, "test", 1);
    const BoundaryAwareReference r(v, *data, {});
    std::vector<FeatureContribution> out;
    EXPECT_TRUE(r.sample({4.3, 4.5, 4.5}, &out));
    for (const FeatureContribution& c : out)
      if (data->features.labels[std::size_t(c.feature)] == "soft-tissue") return c.alpha;
    return 0.0;
  };
  EXPECT_NEAR(softAlpha(flat), 0.1, 1e-6);
  EXPECT_EQ(softAlpha(ramp), 0.0);
}

}  // namespace
}  // namespace easel
