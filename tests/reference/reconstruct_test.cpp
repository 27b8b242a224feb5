// Known answers for the CPU reference's reconstruction kernels.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "renderer/reference/reconstruct.h"

namespace easel {
namespace {

Volume linearRamp(std::array<int, 3> dims) {
  Volume v(dims, VoxelType::F32);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.setStored(i, j, k, 2.0 * i - 3.0 * j + 0.5 * k + 7.0);
  return v;
}

Volume noise(std::array<int, 3> dims, unsigned seed) {
  Volume v(dims, VoxelType::F32);
  std::mt19937 rng(seed);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.setStored(i, j, k, double(rng() % 1000) - 500.0);
  return v;
}

TEST(Reconstruct, TrilinearHitsVoxelValuesAtCentres) {
  const Volume v = noise({5, 4, 3}, 1);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i)
        EXPECT_DOUBLE_EQ(sampleTrilinear(v, glm::dvec3(i, j, k)), v.value(i, j, k));
}

TEST(Reconstruct, TrilinearAndBSplineReproduceLinearFunctionsInside) {
  const Volume v = linearRamp({8, 8, 8});
  for (double x : {2.0, 2.3, 3.75, 4.5})
    for (double y : {2.1, 3.0, 4.9})
      for (double z : {2.5, 3.3}) {
        const double exact = 2.0 * x - 3.0 * y + 0.5 * z + 7.0;
        EXPECT_NEAR(sampleTrilinear(v, {x, y, z}), exact, 1e-12);
        // A cubic B-spline reproduces polynomials up to degree 1 exactly.
        EXPECT_NEAR(sampleBSpline64(v, {x, y, z}), exact, 1e-12);
      }
}

TEST(Reconstruct, ClampToEdgeHoldsTheOutermostVoxel) {
  const Volume v = noise({3, 3, 3}, 2);
  EXPECT_DOUBLE_EQ(sampleTrilinear(v, {-0.5, 1, 1}), v.value(0, 1, 1));
  EXPECT_DOUBLE_EQ(sampleTrilinear(v, {2.5, 1, 1}), v.value(2, 1, 1));
  EXPECT_DOUBLE_EQ(sampleNearest(v, {2.49, -0.5, 0.51}), v.value(2, 0, 1));
}

TEST(Reconstruct, BSplineWeightsArePositiveAndSumToOne) {
  for (double f = 0.0; f < 1.0; f += 0.0625) {
    double w[4];
    bsplineWeights(f, w);
    EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-15);
    for (double x : w) EXPECT_GE(x, 0.0);
  }
}

TEST(Reconstruct, EightFetchBSplineEqualsSixtyFourTapSum) {
  // Including positions near and beyond the edges, where taps clamp.
  const Volume v = noise({6, 5, 7}, 3);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ux(-0.5, 5.5), uy(-0.5, 4.5), uz(-0.5, 6.5);
  double worst = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const glm::dvec3 p(ux(rng), uy(rng), uz(rng));
    worst = std::max(worst, std::abs(sampleBSpline8(v, p) - sampleBSpline64(v, p)));
  }
  EXPECT_LT(worst, 1e-10);  // values are ~500: this is rounding only
}

TEST(Reconstruct, NonFiniteVoxelPoisonsEveryKernelThatTouchesIt) {
  Volume v({4, 4, 4}, VoxelType::F32);
  v.as<float>()[1 + 4 * (1 + 4 * 1)] = std::nanf("");
  EXPECT_TRUE(std::isnan(sampleTrilinear(v, {1.0, 1.0, 1.0})));
  EXPECT_TRUE(std::isnan(sampleTrilinear(v, {1.5, 1.0, 1.0})));
  EXPECT_FALSE(std::isnan(sampleTrilinear(v, {2.5, 2.5, 2.5})));
  EXPECT_TRUE(std::isnan(sampleBSpline64(v, {2.5, 2.5, 2.5})));
}

}  // namespace
}  // namespace easel
