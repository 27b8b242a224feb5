#include "data/phantom/partial_volume_phantom.h"

#include <cmath>

#include <gtest/gtest.h>

namespace easel {
namespace {

using P = PartialVolumePhantom;

// Phi(u) = (1 + erf(u / sqrt 2)) / 2, from tables (not from std::erf, which is under test).
constexpr double kPhi1 = 0.8413447460685429;
constexpr double kPhiHalf = 0.6914624612740131;
constexpr double kPhiMinus2 = 0.022750131948179195;

PhantomOptions slabs(double sigma) {
  PhantomOptions o;
  o.dims = {96, 8, 8};
  o.spacing = {1.0, 1.0, 1.0};
  o.psfSigma = sigma;
  return o;
}

TEST(PartialVolumePhantom, BoundariesSplitTheBoxInThirds) {
  const P p(slabs(1.0));
  EXPECT_DOUBLE_EQ(p.airSoftBoundary(), -16.0);
  EXPECT_DOUBLE_EQ(p.softBoneBoundary(), 16.0);
  EXPECT_EQ(p.material({-16.001, 0, 0}), Material::Air);
  EXPECT_EQ(p.material({-16.0, 0, 0}), Material::SoftTissue);
  EXPECT_EQ(p.material({15.999, 0, 0}), Material::SoftTissue);
  EXPECT_EQ(p.material({16.0, 0, 0}), Material::Bone);
}

TEST(PartialVolumePhantom, BlurIsTheErfRampOfEachStep) {
  const P p(slabs(1.0));
  const double x1 = p.airSoftBoundary(), x2 = p.softBoneBoundary();
  const double a = P::kAirHU, s = P::kSoftTissueHU, b = P::kBoneHU;
  // 32 sigma between the edges: the other edge's tail is below 1e-200.
  EXPECT_NEAR(p.hu({x1, 0, 0}), 0.5 * (a + s), 1e-9);
  EXPECT_NEAR(p.hu({x1 + 1.0, 0, 0}), a + (s - a) * kPhi1, 1e-9);
  EXPECT_NEAR(p.hu({x1 - 1.0, 0, 0}), a + (s - a) * (1.0 - kPhi1), 1e-9);
  EXPECT_NEAR(p.hu({x1 - 2.0, 0, 0}), a + (s - a) * kPhiMinus2, 1e-9);
  EXPECT_NEAR(p.hu({x2, 0, 0}), 0.5 * (s + b), 1e-9);
  EXPECT_NEAR(p.hu({x2 + 0.5, 0, 0}), s + (b - s) * kPhiHalf, 1e-9);
  // Far from both edges the pure values.
  EXPECT_NEAR(p.hu({-40.0, 0, 0}), a, 1e-9);
  EXPECT_NEAR(p.hu({0.0, 0, 0}), s, 1e-9);
  EXPECT_NEAR(p.hu({40.0, 0, 0}), b, 1e-9);
}

TEST(PartialVolumePhantom, SigmaScalesTheRamp) {
  const P p(slabs(2.5));
  const double x1 = p.airSoftBoundary();
  EXPECT_NEAR(p.hu({x1 + 2.5, 0, 0}), P::kAirHU + (P::kSoftTissueHU - P::kAirHU) * kPhi1, 1e-9);
  EXPECT_NEAR(p.hu({x1 + 1.25, 3, -2}), P::kAirHU + (P::kSoftTissueHU - P::kAirHU) * kPhiHalf,
              1e-9);
}

TEST(PartialVolumePhantom, ZeroSigmaGivesHardSteps) {
  const P p(slabs(0.0));
  const double x1 = p.airSoftBoundary(), x2 = p.softBoneBoundary();
  EXPECT_EQ(p.hu({x1 - 1e-9, 0, 0}), P::kAirHU);
  EXPECT_EQ(p.hu({x1, 0, 0}), P::kSoftTissueHU);
  EXPECT_EQ(p.hu({x2 - 1e-9, 0, 0}), P::kSoftTissueHU);
  EXPECT_EQ(p.hu({x2, 0, 0}), P::kBoneHU);
}

// Blurring moves mass across an edge but keeps it: the integral of blurred minus sharp is 0.
TEST(PartialVolumePhantom, BlurConservesTheIntegral) {
  const P blurred(slabs(1.5)), sharp(slabs(0.0));
  double sum = 0.0;
  const double dx = 1e-3;
  for (double x = -40.0; x < 40.0; x += dx)
    sum += (blurred.hu({x, 0, 0}) - sharp.hu({x, 0, 0})) * dx;
  EXPECT_NEAR(sum, 0.0, 2.0);  // HU*mm; the sharp edges' discretisation error is ~dx * 1000
}

TEST(PartialVolumePhantom, ProfileIsMonotoneAndIndependentOfYZ) {
  const P p(slabs(1.0));
  const Volume v = p.sample();
  for (int i = 1; i < v.dims()[0]; ++i) EXPECT_GE(v.value(i, 0, 0), v.value(i - 1, 0, 0));
  for (int k = 0; k < v.dims()[2]; ++k)
    for (int j = 0; j < v.dims()[1]; ++j)
      for (int i = 0; i < v.dims()[0]; ++i) ASSERT_EQ(v.value(i, j, k), v.value(i, 0, 0));
  EXPECT_EQ(v.value(0, 0, 0), P::kAirHU);
  EXPECT_EQ(v.value(48, 0, 0), P::kSoftTissueHU);
  EXPECT_EQ(v.value(95, 0, 0), P::kBoneHU);
}

}  // namespace
}  // namespace easel
