// Degenerate volumes and requests: constant, all NaN, one voxel, infinities, refused options.
#include <limits>

#include <gtest/gtest.h>

#include "data/error.h"
#include "data/volume_histograms.h"
#include "tests/data/histogram/histogram_test_util.h"

namespace easel {
namespace {

using test::bruteForce;
using test::wholeVolume;

Volume filled(std::array<int, 3> dims, VoxelType t, double value) {
  Volume v(dims, t);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.setStored(i, j, k, value);
  return v;
}

TEST(HistogramExtremes, ConstantVolumeIsOneFullBin) {
  for (VoxelType t : {VoxelType::U8, VoxelType::I16, VoxelType::F32}) {
    const Volume v = filled({5, 4, 3}, t, 42);
    const VolumeHistograms h(v, {256, 2});
    ASSERT_EQ(h.bins().count, 1) << voxelTypeName(t);
    EXPECT_EQ(h.bins().binOf(42.0), 0);
    EXPECT_EQ(h.global().counts[0], 60u);
    EXPECT_EQ(h.global().heights(HistogramScale::Log)[0], 1.0);
    for (const BrickSummary& b : h.bricks()) {
      EXPECT_EQ(b.range.min, 42.0);
      EXPECT_EQ(b.range.max, 42.0);
    }
  }
}

TEST(HistogramExtremes, AllNanVolumeHasEmptyBinsAndCountsEveryVoxelNonFinite) {
  const Volume v = filled({6, 5, 4}, VoxelType::F32, std::nan(""));
  const VolumeHistograms h(v, {64, 4});
  EXPECT_EQ(h.bins().count, 1);
  EXPECT_EQ(h.global().total(), 0u);
  EXPECT_EQ(h.global().nonFinite, 120u);
  for (double x : h.global().heights(HistogramScale::Log)) EXPECT_EQ(x, 0.0);
  for (const BrickSummary& b : h.bricks()) {
    EXPECT_EQ(b.finite, 0u);
    EXPECT_EQ(b.nonFinite, b.box.voxelCount());
  }
  const Histogram r = h.region(v, {{1, 1, 1}, {5, 4, 3}});
  EXPECT_EQ(r.total(), 0u);
  EXPECT_EQ(r.nonFinite, 24u);
}

TEST(HistogramExtremes, InfinitiesAreCountedApartAndDoNotStretchTheRange) {
  const double inf = std::numeric_limits<double>::infinity();
  Volume v({4, 1, 1}, VoxelType::F32);
  v.setStored(0, 0, 0, -inf);
  v.setStored(1, 0, 0, 1.0);
  v.setStored(2, 0, 0, 3.0);
  v.setStored(3, 0, 0, inf);
  const VolumeHistograms h(v, {2, 32});
  EXPECT_EQ(h.bins().lo, 1.0);
  EXPECT_EQ(h.bins().hi(), 3.0);
  EXPECT_EQ(h.global().counts, (std::vector<std::uint64_t>{1, 1}));
  EXPECT_EQ(h.global().nonFinite, 2u);
  EXPECT_EQ(h.region(v, {{0, 0, 0}, {2, 1, 1}}).nonFinite, 1u);
}

TEST(HistogramExtremes, OneVoxelVolume) {
  Volume v({1, 1, 1}, VoxelType::I16);
  v.setStored(0, 0, 0, -7);
  const VolumeHistograms h(v, {256, 32});
  EXPECT_EQ(h.bins().count, 1);
  EXPECT_EQ(h.global().counts[0], 1u);
  ASSERT_EQ(h.bricks().size(), 1u);
  EXPECT_EQ(h.bricks()[0].box.max, (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(h.region(v, wholeVolume(v)).counts[0], 1u);
}

TEST(HistogramExtremes, OneBinHoldsEveryFiniteVoxel) {
  const Volume v = test::randomVolume({9, 9, 9}, VoxelType::U16, 0, 60000, 3);
  const VolumeHistograms h(v, {1, 4});
  EXPECT_EQ(h.bins().count, 1);
  EXPECT_EQ(h.global().counts[0], 729u);
  EXPECT_EQ(h.region(v, {{1, 2, 3}, {8, 7, 6}}).counts[0], 7u * 5u * 3u);
}

std::string errorOf(const Volume& v, const HistogramOptions& o) {
  try {
    VolumeHistograms h(v, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(HistogramExtremes, AbsurdOptionsAreRefusedNamingWhatIsWrong) {
  const Volume v({4, 4, 4}, VoxelType::U8);
  EXPECT_NE(errorOf(v, {0, 32}).find("histogram bins must be 1..1048576, got 0"),
            std::string::npos);
  EXPECT_NE(errorOf(v, {-5, 32}).find("got -5"), std::string::npos);
  EXPECT_NE(errorOf(v, {(1 << 20) + 1, 32}).find("got 1048577"), std::string::npos);
  EXPECT_NE(errorOf(v, {16, -1}).find("brick size"), std::string::npos);
  EXPECT_NE(errorOf(v, {16, 2000}).find("brick size"), std::string::npos);
}

TEST(HistogramExtremes, BrickCountsBeyondTheMemoryLimitAreALimitError) {
  Volume v({64, 64, 64}, VoxelType::F32);
  v.setStored(1, 0, 0, 1.0);
  // 64^3 one-voxel bricks x 2048 bins x 4 bytes = 2 GiB.
  EXPECT_THROW(VolumeHistograms(v, {2048, 1}), LimitError);
  EXPECT_NE(errorOf(v, {2048, 1}).find("fewer bins or larger bricks"), std::string::npos);
  EXPECT_NO_THROW(VolumeHistograms(v, {2048, 0}));  // global only has no such limit
}

TEST(HistogramExtremes, RegionsOutsideTheVolumeAreRefusedWithTheDimensions) {
  const Volume v({8, 6, 4}, VoxelType::U8);
  const VolumeHistograms h(v, {16, 4});
  auto message = [&](const VoxelBox& b) {
    try {
      h.region(v, b);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string outside = message({{0, 0, 0}, {9, 6, 4}});
  EXPECT_NE(outside.find("along x"), std::string::npos) << outside;
  EXPECT_NE(outside.find("8 x 6 x 4"), std::string::npos) << outside;
  EXPECT_NE(message({{0, -1, 0}, {8, 6, 4}}).find("along y"), std::string::npos);
  const std::string empty = message({{0, 0, 2}, {8, 6, 2}});
  EXPECT_NE(empty.find("empty along z"), std::string::npos) << empty;
}

TEST(HistogramExtremes, RegionOfAnotherVolumeStateIsRefused) {
  Volume v({8, 6, 4}, VoxelType::U8);
  const VolumeHistograms h(v, {16, 4});
  v.setStored(0, 0, 0, 3);
  EXPECT_THROW(h.region(v, wholeVolume(v)), Error);
  const Volume other({8, 6, 5}, VoxelType::U8);
  EXPECT_THROW(h.region(other, {{0, 0, 0}, {8, 6, 4}}), Error);
}

}  // namespace
}  // namespace easel
