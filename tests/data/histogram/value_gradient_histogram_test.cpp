// The value x gradient-magnitude histogram (data/value_gradient_histogram.h) against known
// answers: a linear ramp has one gradient inside (its faces, where the differences clamp, half
// of it, as the renderer reads them), a constant volume none; world spacing and rescale scale
// it; non-finite voxels and their neighbours are not counted; bad bins and channels are errors.
#include "data/value_gradient_histogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "data/error.h"

namespace easel {
namespace {

// value = slope * i along x (stored), spacing `dx` mm.
Volume ramp(int n, double slope, double dx) {
  Volume v({n, 4, 3}, VoxelType::F32);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < n; ++i) v.setStored(i, j, k, slope * i);
  v.setGeometry({dx, 1.0, 1.0}, {0.0, 0.0, 0.0}, glm::dmat3(1.0));
  return v;
}

TEST(ValueGradientHistogram, ALinearRampHasOneGradientInsideAndHalfAtItsClampedFaces) {
  const Volume v = ramp(10, 20.0, 2.0);  // 20 per voxel over 2 mm: 10 per mm
  EXPECT_DOUBLE_EQ(gradientMagnitudeAt(v, 4, 1, 1), 10.0);
  EXPECT_DOUBLE_EQ(gradientMagnitudeAt(v, 0, 1, 1), 5.0);  // (v1 - v0) / 2 at the face
  EXPECT_DOUBLE_EQ(maxGradientMagnitude(v), 10.0);
  const ValueGradientHistogram h = valueGradientHistogram(v, 10, 8);
  EXPECT_DOUBLE_EQ(h.maxGradient, 10.0);
  EXPECT_EQ(h.y.lo, 0.0);
  EXPECT_DOUBLE_EQ(h.y.hi(), 10.0);
  EXPECT_EQ(h.total(), 10u * 4u * 3u);
  EXPECT_EQ(h.nonFinite, 0u);
  std::uint64_t top = 0, half = 0;
  for (int ix = 0; ix < h.x.count; ++ix) {
    top += h.at(ix, 7);
    half += h.at(ix, 4);
  }
  EXPECT_EQ(top, 8u * 4u * 3u);  // every interior voxel in the last bin
  EXPECT_EQ(half, 2u * 4u * 3u);  // the two faces at 5 per mm
  EXPECT_EQ(top + half, h.total());
  // Each value has its voxels in one x bin: 12 per value.
  EXPECT_EQ(h.at(h.x.binOf(60.0), 7), 12u);
}

TEST(ValueGradientHistogram, AConstantVolumeHasGradientZero) {
  Volume v({5, 5, 5}, VoxelType::I16);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i) v.setStored(i, j, k, 40.0);
  const ValueGradientHistogram h = valueGradientHistogram(v, 16, 16);
  EXPECT_EQ(h.maxGradient, 0.0);
  EXPECT_DOUBLE_EQ(h.y.hi(), 1.0);
  EXPECT_EQ(h.x.count, 1);
  EXPECT_EQ(h.at(0, 0), 125u);
  EXPECT_EQ(h.total(), 125u);
}

TEST(ValueGradientHistogram, RescaleAndOrientationAreInWorldUnits) {
  Volume v = ramp(6, 1.0, 0.5);
  v.rescaleSlope = 3.0;  // 3 per voxel over 0.5 mm: 6 per mm
  v.rescaleIntercept = -100.0;
  EXPECT_DOUBLE_EQ(gradientMagnitudeAt(v, 2, 0, 0), 6.0);
  // A rotation about z keeps the magnitude.
  v.setGeometry({0.5, 1.0, 1.0}, {0.0, 0.0, 0.0},
                glm::dmat3(0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0));
  EXPECT_NEAR(gradientMagnitudeAt(v, 2, 0, 0), 6.0, 1e-12);
  const ValueGradientHistogram h = valueGradientHistogram(v, 6, 4);
  EXPECT_NEAR(h.maxGradient, 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(h.x.lo, -100.0);  // float data: from the rescaled minimum
}

TEST(ValueGradientHistogram, NonFiniteVoxelsAndTheirNeighboursAreNotCounted) {
  Volume v = ramp(7, 1.0, 1.0);
  v.setStored(3, 1, 1, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(gradientMagnitudeAt(v, 3, 1, 1)));
  EXPECT_TRUE(std::isnan(gradientMagnitudeAt(v, 2, 1, 1)));  // reads the NaN
  const ValueGradientHistogram h = valueGradientHistogram(v, 8, 8);
  EXPECT_EQ(h.nonFinite, 7u);  // the voxel and its six neighbours
  EXPECT_EQ(h.total() + h.nonFinite, 7u * 4u * 3u);
}

TEST(ValueGradientHistogram, BadBinsAndChannelsAreErrors) {
  const Volume v = ramp(4, 1.0, 1.0);
  EXPECT_THROW(valueGradientHistogram(v, 0, 8), Error);
  EXPECT_THROW(valueGradientHistogram(v, 8, kMaxValueGradientBins + 1), Error);
  EXPECT_THROW(valueGradientHistogram(v, 8, 8, 1), Error);
  EXPECT_THROW(maxGradientMagnitude(v, -1), Error);
}

}  // namespace
}  // namespace easel
