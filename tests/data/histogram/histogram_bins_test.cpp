// The bin layout: integer data never aliases, float data spans min..max, refusals name the
// problem.
#include "data/histogram.h"

#include <cmath>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "data/error.h"

namespace easel {
namespace {

TEST(HistogramBins, U8WithEnoughBinsGivesEachStoredValueItsOwnCentredBin) {
  for (int bins : {256, 257, 1000, kMaxHistogramBins}) {
    const HistogramBins b = chooseHistogramBins({0, 255}, VoxelType::U8, 1.0, 0.0, bins);
    EXPECT_EQ(b.count, 256) << bins;
    EXPECT_EQ(b.lo, -0.5);
    EXPECT_EQ(b.width, 1.0);
    for (int s = 0; s < 256; ++s) {
      ASSERT_EQ(b.binOf(s), s);
      const ValueRange r = b.binRange(s);
      EXPECT_EQ(0.5 * (r.min + r.max), double(s));
    }
  }
}

// 256 values in 24 bins: 11 values per bin (the last gets the 3 left over) instead of a comb of
// 10s and 11s.
TEST(HistogramBins, IntegerBinsSpanEqualWholeNumbersOfStoredValues) {
  const HistogramBins b = chooseHistogramBins({0, 255}, VoxelType::U8, 1.0, 0.0, 24);
  EXPECT_EQ(b.count, 24);
  EXPECT_EQ(b.width, 11.0);
  std::map<int, int> perBin;
  for (int s = 0; s < 256; ++s) ++perBin[b.binOf(s)];
  ASSERT_EQ(perBin.size(), 24u);
  for (int i = 0; i < 23; ++i) EXPECT_EQ(perBin[i], 11) << i;
  EXPECT_EQ(perBin[23], 256 - 23 * 11);
}

TEST(HistogramBins, CountDropsBelowTheRequestWhenValuesDoNotDivideEvenly) {
  // 65536 values, 1000 bins: 66 per bin, so 993 bins cover them.
  const HistogramBins b = chooseHistogramBins({-32768, 32767}, VoxelType::I16, 1.0, 0.0, 1000);
  EXPECT_EQ(b.width, 66.0);
  EXPECT_EQ(b.count, 993);
  EXPECT_EQ(b.binOf(-32768), 0);
  EXPECT_EQ(b.binOf(32767), 992);
}

// CT stored as uint16 with intercept -1024: the bins are in HU and anchored on whole HU.
TEST(HistogramBins, U16WithInterceptMinus1024GivesHuAnchoredBins) {
  const HistogramBins full = chooseHistogramBins({0, 4095}, VoxelType::U16, 1.0, -1024.0, 4096);
  EXPECT_EQ(full.count, 4096);
  EXPECT_EQ(full.lo, -1024.5);
  EXPECT_EQ(full.binOf(-1024), 0);
  EXPECT_EQ(full.binOf(0), 1024);
  EXPECT_EQ(full.binRange(1024).min, -0.5);
  EXPECT_EQ(full.binRange(1024).max, 0.5);

  const HistogramBins coarse = chooseHistogramBins({0, 4095}, VoxelType::U16, 1.0, -1024.0, 256);
  EXPECT_EQ(coarse.count, 256);
  EXPECT_EQ(coarse.width, 16.0);
  EXPECT_EQ(coarse.binRange(64).min, -0.5);  // water's bin starts at 0 HU
  EXPECT_EQ(coarse.binOf(0), 64);
  EXPECT_EQ(coarse.binOf(15), 64);
  EXPECT_EQ(coarse.binOf(16), 65);
  EXPECT_EQ(coarse.binOf(-1000), 1);
}

TEST(HistogramBins, FractionalAndNegativeSlopesKeepOneStoredStepPerBin) {
  const HistogramBins half = chooseHistogramBins({0, 10}, VoxelType::I16, 0.5, 100.0, 64);
  EXPECT_EQ(half.count, 11);
  EXPECT_EQ(half.width, 0.5);
  for (int s = 0; s <= 10; ++s) EXPECT_EQ(half.binOf(s * 0.5 + 100.0), s);

  const HistogramBins flipped = chooseHistogramBins({0, 10}, VoxelType::I16, -2.0, 0.0, 64);
  EXPECT_EQ(flipped.count, 11);
  EXPECT_EQ(flipped.lo, -21.0);
  EXPECT_EQ(flipped.binOf(0.0), 10);   // stored 0 is the largest value
  EXPECT_EQ(flipped.binOf(-20.0), 0);  // stored 10 the smallest
}

// A PET-style slope that is not a power of two: edges half-way between values keep every value
// well inside its bin, so floating-point rounding cannot move one.
TEST(HistogramBins, NonDyadicSlopeStillBinsEveryStoredValueExactly) {
  const HistogramBins b = chooseHistogramBins({0, 999}, VoxelType::U16, 0.1, -3.7, 100);
  EXPECT_EQ(b.count, 100);
  for (int s = 0; s <= 999; ++s) ASSERT_EQ(b.binOf(s * 0.1 - 3.7), s / 10) << s;
}

TEST(HistogramBins, FloatBinsSpanMinToMaxWithTheMaximumInTheLastBin) {
  const HistogramBins b = chooseHistogramBins({-1.0, 3.0}, VoxelType::F32, 1.0, 0.0, 4);
  EXPECT_EQ(b.lo, -1.0);
  EXPECT_EQ(b.width, 1.0);
  EXPECT_EQ(b.count, 4);
  EXPECT_EQ(b.hi(), 3.0);
  EXPECT_EQ(b.binOf(-1.0), 0);
  EXPECT_EQ(b.binOf(0.0), 1);  // an edge belongs to the bin above it
  EXPECT_EQ(b.binOf(1.999), 2);
  EXPECT_EQ(b.binOf(2.999), 3);
  EXPECT_EQ(b.binOf(3.0), 3);
}

TEST(HistogramBins, OutsideValuesClampAndNanHasNoBin) {
  const HistogramBins b = chooseHistogramBins({0.0, 1.0}, VoxelType::F32, 1.0, 0.0, 10);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(b.binOf(-5.0), 0);
  EXPECT_EQ(b.binOf(5.0), 9);
  EXPECT_EQ(b.binOf(-inf), 0);
  EXPECT_EQ(b.binOf(inf), 9);
  EXPECT_EQ(b.binOf(std::nan("")), -1);
}

TEST(HistogramBins, ASingleValueGetsOneBinCentredOnIt) {
  const HistogramBins u8 = chooseHistogramBins({7, 7}, VoxelType::U8, 1.0, 0.0, 256);
  EXPECT_EQ(u8.count, 1);
  EXPECT_EQ(u8.lo, 6.5);
  EXPECT_EQ(u8.width, 1.0);
  const HistogramBins f = chooseHistogramBins({2.5, 2.5}, VoxelType::F32, 1.0, 0.0, 256);
  EXPECT_EQ(f.count, 1);
  EXPECT_EQ(f.lo, 2.0);
  const HistogramBins zeroSlope = chooseHistogramBins({0, 100}, VoxelType::I16, 0.0, 5.0, 16);
  EXPECT_EQ(zeroSlope.count, 1);
  EXPECT_EQ(zeroSlope.binOf(5.0), 0);
}

TEST(HistogramBins, OneBinHoldsTheWholeRange) {
  const HistogramBins b = chooseHistogramBins({0, 255}, VoxelType::U8, 1.0, 0.0, 1);
  EXPECT_EQ(b.count, 1);
  EXPECT_EQ(b.binOf(0), 0);
  EXPECT_EQ(b.binOf(255), 0);
  const HistogramBins f = chooseHistogramBins({-1.0, 1.0}, VoxelType::F32, 1.0, 0.0, 1);
  EXPECT_EQ(f.binOf(1.0), 0);
}

void expectRefused(int bins) {
  try {
    chooseHistogramBins({0, 255}, VoxelType::U8, 1.0, 0.0, bins);
    FAIL() << bins << " bins accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("histogram bins"), std::string::npos) << m;
    EXPECT_NE(m.find(std::to_string(bins)), std::string::npos) << m;
  }
}

TEST(HistogramBins, AbsurdBinCountsAreRefusedNamingTheCount) {
  expectRefused(0);
  expectRefused(-3);
  expectRefused(kMaxHistogramBins + 1);
  expectRefused(std::numeric_limits<int>::max());
}

TEST(HistogramBins, NonFiniteRescaleIsRefused) {
  EXPECT_THROW(chooseHistogramBins({0, 1}, VoxelType::U8, std::nan(""), 0.0, 8), Error);
  EXPECT_THROW(chooseHistogramBins({0, 1}, VoxelType::U8, 1.0, HUGE_VAL, 8), Error);
}

TEST(HistogramHeights, LinearIsCountOverPeakAndLogIsLog1pOverLog1pPeak) {
  Histogram h;
  h.bins = {0.0, 1.0, 4};
  h.counts = {0, 1, 10, 100};
  EXPECT_EQ(h.total(), 111u);
  EXPECT_EQ(h.peak(), 100u);
  const auto lin = h.heights(HistogramScale::Linear);
  const auto log = h.heights(HistogramScale::Log);
  const double expectedLin[] = {0.0, 0.01, 0.1, 1.0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(lin[i], expectedLin[i]);
    EXPECT_DOUBLE_EQ(log[i], std::log1p(double(h.counts[i])) / std::log1p(100.0));
  }
  EXPECT_DOUBLE_EQ(log[1], std::log(2.0) / std::log(101.0));
}

TEST(HistogramHeights, EmptyHistogramHasZeroHeights) {
  Histogram h;
  h.bins = {0.0, 1.0, 3};
  h.counts = {0, 0, 0};
  h.nonFinite = 12;
  for (auto s : {HistogramScale::Linear, HistogramScale::Log})
    for (double x : h.heights(s)) EXPECT_EQ(x, 0.0);
}

}  // namespace
}  // namespace easel
