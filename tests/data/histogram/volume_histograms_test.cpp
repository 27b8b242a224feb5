// Global and local histograms: known answers, bricks that sum to the global histogram, and
// region queries against brute force.
#include "data/volume_histograms.h"

#include <gtest/gtest.h>

#include "data/error.h"
#include "tests/data/histogram/histogram_test_util.h"

namespace easel {

// Names the type in test listings instead of dumping its byte (found by ADL in easel).
void PrintTo(VoxelType t, std::ostream* os) { *os << voxelTypeName(t); }

namespace {

using test::bruteForce;
using test::randomVolume;
using test::wholeVolume;

TEST(VolumeHistograms, KnownCountsOfAHandMadeVolume) {
  Volume v({4, 3, 2}, VoxelType::U8);
  // 24 voxels: value = (i + j + k) % 3 * 10, i.e. eight each of 0, 10 and 20.
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) v.setStored(i, j, k, (i + j + k) % 3 * 10);
  const VolumeHistograms h(v, {21, 2});
  EXPECT_EQ(h.bins().count, 21);
  EXPECT_EQ(h.bins().lo, -0.5);
  EXPECT_EQ(h.global().total(), 24u);
  EXPECT_EQ(h.global().nonFinite, 0u);
  for (int b = 0; b < 21; ++b) EXPECT_EQ(h.global().counts[b], b % 10 == 0 ? 8u : 0u) << b;

  const VolumeHistograms three(v, {3, 2});  // 21 values in 3 bins of 7: 0 | 10 | 20
  EXPECT_EQ(three.global().counts, (std::vector<std::uint64_t>{8, 8, 8}));
}

TEST(VolumeHistograms, BricksTileTheVolumeWithAPartialLastBrick) {
  const Volume v({10, 7, 5}, VoxelType::U8);
  const VolumeHistograms h(v, {16, 4});
  EXPECT_EQ(h.brickGrid(), (std::array<int, 3>{3, 2, 2}));
  ASSERT_EQ(h.bricks().size(), 12u);
  const BrickSummary& last = h.bricks().back();
  EXPECT_EQ(last.box.min, (std::array<int, 3>{8, 4, 4}));
  EXPECT_EQ(last.box.max, (std::array<int, 3>{10, 7, 5}));
  EXPECT_EQ(last.finite, 2u * 3u * 1u);
  std::size_t voxels = 0;
  for (const BrickSummary& b : h.bricks()) voxels += b.box.voxelCount();
  EXPECT_EQ(voxels, v.voxelCount());
}

class RandomVolumeHistograms : public ::testing::TestWithParam<VoxelType> {};

// Odd dimensions so every axis ends in a partial brick; rescale so the bins are physical.
Volume randomOfType(VoxelType t) {
  switch (t) {
    case VoxelType::U8: return randomVolume({37, 29, 23}, t, 3, 250, 1);
    case VoxelType::I16: {
      Volume v = randomVolume({37, 29, 23}, t, -1200, 2500, 2);
      v.rescaleSlope = 0.5;
      v.rescaleIntercept = 10.0;
      return v;
    }
    case VoxelType::U16: {
      Volume v = randomVolume({37, 29, 23}, t, 0, 4095, 3);
      v.rescaleIntercept = -1024.0;
      return v;
    }
    case VoxelType::F32: {
      Volume v = randomVolume({37, 29, 23}, t, -500, 500, 4);
      v.setStored(0, 0, 0, 0.25);
      v.setStored(36, 28, 22, std::nan(""));
      return v;
    }
  }
  return {};
}

TEST_P(RandomVolumeHistograms, GlobalMatchesBruteForceAndBricksSumToIt) {
  const Volume v = randomOfType(GetParam());
  const VolumeHistograms h(v, {64, 8});
  const Histogram expected = bruteForce(v, h.bins(), wholeVolume(v));
  EXPECT_EQ(h.global().counts, expected.counts);
  EXPECT_EQ(h.global().nonFinite, expected.nonFinite);

  std::vector<std::uint64_t> sum(std::size_t(h.bins().count), 0);
  std::uint64_t nonFinite = 0;
  for (std::size_t b = 0; b < h.bricks().size(); ++b) {
    const BrickSummary& s = h.bricks()[b];
    const Histogram local = bruteForce(v, h.bins(), s.box);
    ASSERT_EQ(h.brickHistogram(b).counts, local.counts) << "brick " << b;
    ASSERT_EQ(s.nonFinite, local.nonFinite);
    ASSERT_EQ(s.finite, local.total());
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int k = s.box.min[2]; k < s.box.max[2]; ++k)
      for (int j = s.box.min[1]; j < s.box.max[1]; ++j)
        for (int i = s.box.min[0]; i < s.box.max[0]; ++i)
          if (std::isfinite(v.value(i, j, k))) {
            lo = std::min(lo, v.value(i, j, k));
            hi = std::max(hi, v.value(i, j, k));
          }
    ASSERT_EQ(s.range.min, lo) << "brick " << b;
    ASSERT_EQ(s.range.max, hi) << "brick " << b;
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += h.brickCounts(b)[i];
    nonFinite += s.nonFinite;
  }
  EXPECT_EQ(sum, h.global().counts);
  EXPECT_EQ(nonFinite, h.global().nonFinite);
}

TEST_P(RandomVolumeHistograms, RegionQueriesMatchBruteForce) {
  const Volume v = randomOfType(GetParam());
  const VolumeHistograms h(v, {50, 8});
  std::mt19937 rng(GetParam() == VoxelType::F32 ? 9 : 5);
  std::vector<VoxelBox> boxes = {wholeVolume(v),
                                 {{0, 0, 0}, {1, 1, 1}},
                                 {{36, 28, 22}, {37, 29, 23}},
                                 {{8, 8, 8}, {24, 16, 23}},      // into the partial z bricks
                                 {{8, 8, 8}, {24, 16, 16}},      // exactly two whole bricks
                                 {{0, 5, 0}, {37, 6, 23}}};      // a one-voxel slab
  for (int n = 0; n < 40; ++n) {
    VoxelBox b;
    for (int a = 0; a < 3; ++a) {
      const int d = v.dims()[a];
      const int x = int(rng() % unsigned(d)), y = int(rng() % unsigned(d));
      b.min[a] = std::min(x, y);
      b.max[a] = std::max(x, y) + 1;
    }
    boxes.push_back(b);
  }
  for (const VoxelBox& b : boxes) {
    const Histogram r = h.region(v, b);
    const Histogram expected = bruteForce(v, h.bins(), b);
    ASSERT_EQ(r.bins, h.bins());
    ASSERT_EQ(r.counts, expected.counts);
    ASSERT_EQ(r.nonFinite, expected.nonFinite);
    ASSERT_EQ(r.total() + r.nonFinite, b.voxelCount());
  }
  EXPECT_EQ(h.region(v, wholeVolume(v)).counts, h.global().counts);
}

INSTANTIATE_TEST_SUITE_P(Types, RandomVolumeHistograms,
                         ::testing::Values(VoxelType::U8, VoxelType::I16, VoxelType::U16,
                                           VoxelType::F32),
                         [](const auto& p) { return std::string(voxelTypeName(p.param)); });

TEST(VolumeHistograms, U16CtWithInterceptMinus1024CountsInHu) {
  Volume v({4, 1, 1}, VoxelType::U16);
  v.rescaleIntercept = -1024.0;
  const int stored[] = {1024, 1024, 24, 1424};  // 0, 0, -1000 and 400 HU
  for (int i = 0; i < 4; ++i) v.setStored(i, 0, 0, stored[i]);
  const VolumeHistograms h(v, {4096, 32});
  const HistogramBins& b = h.bins();
  EXPECT_EQ(b.lo, -1000.5);
  EXPECT_EQ(h.global().counts[std::size_t(b.binOf(0.0))], 2u);
  EXPECT_EQ(h.global().counts[std::size_t(b.binOf(-1000.0))], 1u);
  EXPECT_EQ(h.global().counts[std::size_t(b.binOf(400.0))], 1u);
  EXPECT_EQ(b.binRange(b.binOf(0.0)).min, -0.5);
}

TEST(VolumeHistograms, GlobalOnlyWhenBrickSizeIsZeroAndRegionsStayExact) {
  const Volume v = randomVolume({13, 11, 9}, VoxelType::I16, -100, 100, 7);
  const VolumeHistograms h(v, {32, 0});
  EXPECT_TRUE(h.bricks().empty());
  EXPECT_EQ(h.global().counts, bruteForce(v, h.bins(), wholeVolume(v)).counts);
  const VoxelBox box{{2, 3, 4}, {9, 10, 7}};
  EXPECT_EQ(h.region(v, box).counts, bruteForce(v, h.bins(), box).counts);
  // The same bins as with bricks: the layout depends on the values only.
  EXPECT_EQ(VolumeHistograms(v, {32, 4}).bins(), h.bins());
}

TEST(VolumeHistograms, OnlyComponentZeroIsCounted) {
  Volume v({3, 2, 1}, VoxelType::U8, 2);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      v.setStored(i, j, 0, 10 + i, 0);
      v.setStored(i, j, 0, 200, 1);
    }
  const VolumeHistograms h(v, {256, 2});
  EXPECT_EQ(h.bins().lo, 9.5);
  EXPECT_EQ(h.bins().count, 3);
  EXPECT_EQ(h.global().counts, (std::vector<std::uint64_t>{2, 2, 2}));
}

}  // namespace
}  // namespace easel
