// findDualEnergyPairs / loadDualEnergyStudy on series written by vtk-dicom at test time: two
// series of one study at two KVPs, with the unrelated series and mismatches a real export has.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "data/error.h"
#include "data/io/dicom_dual_energy.h"
#include "tests/data/dicom/synthetic_series.h"
#include "tests/support/error_message.h"

namespace easel {
namespace {
namespace fs = std::filesystem;
using test::SyntheticSeries;

constexpr const char* kStudy = "1.2.826.0.1.3680043.2.1125.40";
constexpr const char* kFrame = "1.2.826.0.1.3680043.2.1125.40.9";

class DualEnergy : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::freshTempDir("dect"); }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path dir;
};

// One half of a dual-energy acquisition: its own series UID, files and voxel values (the 140 kV
// series' stored values are offset by 10000, and its rescale differs).
SyntheticSeries half(double kvp, const std::string& seriesSuffix) {
  SyntheticSeries s;
  s.patientMatrix = glm::translate(glm::dmat4(1.0), glm::dvec3(-12.0, 30.0, 100.0));
  s.studyUid = kStudy;
  s.seriesUid = std::string(kStudy) + "." + seriesSuffix;
  s.frameOfReferenceUid = kFrame;
  s.kvp = kvp;
  s.filePrefix = "S" + seriesSuffix;
  s.description = std::to_string(int(kvp)) + " kV";
  if (kvp > 100.0) {
    s.valueOffset = 10000;
    s.slope = 0.5;
    s.intercept = -1000.0;
  }
  return s;
}

std::string allWarnings(const Volume& v) {
  std::string s;
  for (const std::string& w : v.warnings) s += w + "\n";
  return s;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Channel 0 must hold the low series' voxels and channel 1 the high one's, each with its own
// rescale, at the same voxel.
void expectChannels(const Volume& v, const SyntheticSeries& low, const SyntheticSeries& high) {
  ASSERT_EQ(v.components(), 2);
  ASSERT_EQ(v.dims()[0], low.nx);
  ASSERT_EQ(v.dims()[1], low.ny);
  ASSERT_EQ(v.dims()[2], low.nz);
  EXPECT_EQ(v.channels[0], (Volume::Channel{"80 kV", low.slope, low.intercept}));
  EXPECT_EQ(v.channels[1], (Volume::Channel{"140 kV", high.slope, high.intercept}));
  int bad = 0;
  for (int k = 0; k < low.nz; ++k)
    for (int j = 0; j < low.ny; ++j)
      for (int i = 0; i < low.nx; ++i) {
        const double a = v.stored(i, j, k, 0), b = v.stored(i, j, k, 1);
        if (b - a != high.valueOffset - low.valueOffset && bad++ < 3)
          ADD_FAILURE() << "voxel (" << i << "," << j << "," << k << "): " << a << " and " << b;
      }
  EXPECT_EQ(bad, 0);
  // Where the low series' voxel code says it was written.
  const int code = int(v.stored(3, 2, 1, 0));
  EXPECT_EQ(test::syntheticIndex(low, code), glm::ivec3(3, 2, 1));
  EXPECT_DOUBLE_EQ(v.value(3, 2, 1, 1),
                   high.slope * test::syntheticValue(high, 3, 2, 1) + high.intercept);
}

TEST_F(DualEnergy, TwoSeriesAtTwoKvpsLoadAsTwoChannelsLowFirst) {
  const SyntheticSeries low = half(80, "1"), high = half(140, "2");
  test::writeSynthetic(dir, low);
  test::writeSynthetic(dir, high);

  const auto list = listDicomSeries(dir);
  ASSERT_EQ(list.size(), 2u);
  for (const DicomSeriesInfo& s : list) {
    EXPECT_EQ(s.studyUid, kStudy);
    EXPECT_EQ(s.frameOfReferenceUid, kFrame);
    EXPECT_TRUE(s.kvp == 80.0 || s.kvp == 140.0) << s.kvp;
  }
  const auto pairs = findDualEnergyPairs(dir);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].low.seriesUid, low.seriesUid);
  EXPECT_EQ(pairs[0].high.seriesUid, high.seriesUid);

  const Volume v = loadDualEnergyStudy(dir);
  expectChannels(v, low, high);
  EXPECT_TRUE(v.warnings.empty()) << allWarnings(v);
  EXPECT_TRUE(contains(v.source, low.seriesUid) && contains(v.source, high.seriesUid)) << v.source;
}

TEST_F(DualEnergy, OrderIsByKvpNotByWhichSeriesWasWrittenFirst) {
  const SyntheticSeries low = half(80, "7"), high = half(140, "3");
  test::writeSynthetic(dir, high);
  test::writeSynthetic(dir, low);
  expectChannels(loadDualEnergyStudy(dir), low, high);
  // Given the wrong way round, the channels are still low kV first, with a warning.
  const Volume v = loadDualEnergyStudy(dir, high.seriesUid, low.seriesUid);
  expectChannels(v, low, high);
  EXPECT_TRUE(contains(allWarnings(v), "channels ordered by KVP")) << allWarnings(v);
}

TEST_F(DualEnergy, KvpIsNamedWithoutTrailingZeros) {
  SyntheticSeries low = half(80, "1"), high = half(140, "2");
  low.kvp = 80.5;
  test::writeSynthetic(dir, low);
  test::writeSynthetic(dir, high);
  const Volume v = loadDualEnergyStudy(dir);
  EXPECT_EQ(v.channelName(0), "80.5 kV");
  EXPECT_EQ(v.channelName(1), "140 kV");
}

TEST_F(DualEnergy, AnUnrelatedThirdSeriesLeavesOnePair) {
  const SyntheticSeries low = half(80, "1"), high = half(140, "2");
  test::writeSynthetic(dir, low);
  test::writeSynthetic(dir, high);
  SyntheticSeries other;  // another study, generated UIDs, no KVP
  other.filePrefix = "OTHER";
  test::writeSynthetic(dir, other);
  SyntheticSeries scout = half(120, "5");  // same study and frame, other kV, fewer slices
  scout.nz = 2;
  test::writeSynthetic(dir, scout);

  EXPECT_EQ(findDualEnergyPairs(dir).size(), 1u);
  const Volume v = loadDualEnergyStudy(dir);
  expectChannels(v, low, high);
  EXPECT_TRUE(contains(allWarnings(v), "the directory holds 4 series")) << allWarnings(v);
}

TEST_F(DualEnergy, TwoPairsAreListedWithHowToChoose) {
  const SyntheticSeries low = half(80, "1"), high = half(140, "2");
  SyntheticSeries low2 = half(80, "3"), high2 = half(140, "4");
  low2.frameOfReferenceUid = high2.frameOfReferenceUid = std::string(kFrame) + ".2";
  for (const auto& s : {low, high, low2, high2}) test::writeSynthetic(dir, s);

  EXPECT_EQ(findDualEnergyPairs(dir).size(), 2u);
  const std::string msg = test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir); });
  EXPECT_TRUE(contains(msg, "2 dual-energy pairs: 1) low " + low.seriesUid + " (80 kV) + high " +
                                high.seriesUid + " (140 kV)"))
      << msg;
  EXPECT_TRUE(contains(
      msg, "2) low " + low2.seriesUid + " (80 kV) + high " + high2.seriesUid + " (140 kV)"))
      << msg;
  EXPECT_TRUE(contains(msg, "giving its low and high SeriesInstanceUIDs")) << msg;
  // Choosing one of them by UID loads it.
  expectChannels(loadDualEnergyStudy(dir, low2.seriesUid, high2.seriesUid), low2, high2);
}

TEST_F(DualEnergy, DifferentFramesOfReferenceAreNoPair) {
  SyntheticSeries low = half(80, "1"), high = half(140, "2");
  high.frameOfReferenceUid = std::string(kFrame) + ".77";
  test::writeSynthetic(dir, low);
  test::writeSynthetic(dir, high);
  EXPECT_TRUE(findDualEnergyPairs(dir).empty());
  const std::string msg = test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir); });
  EXPECT_TRUE(contains(msg, dir.string() + ": no dual-energy pair")) << msg;
  EXPECT_TRUE(contains(msg, low.seriesUid + " \"80 kV\" (8 slices): 80 kV, frame of reference " +
                                kFrame + ", study " + kStudy))
      << msg;
  EXPECT_TRUE(contains(msg, high.seriesUid + " \"140 kV\" (8 slices): 140 kV, frame of reference " +
                                high.frameOfReferenceUid))
      << msg;
  // Asked for by UID, the pair is refused saying what differs.
  const std::string asked =
      test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir, low.seriesUid, high.seriesUid); });
  EXPECT_TRUE(contains(asked, "different frames of reference (FrameOfReferenceUID " +
                                  std::string(kFrame) + " vs " + high.frameOfReferenceUid))
      << asked;
}

TEST_F(DualEnergy, SeriesOfDifferentStudiesAreRefusedByUid) {
  SyntheticSeries low = half(80, "1"), high = half(140, "2");
  high.studyUid = std::string(kStudy) + ".5";
  test::writeSynthetic(dir, low);
  test::writeSynthetic(dir, high);
  EXPECT_TRUE(findDualEnergyPairs(dir).empty());
  const std::string msg =
      test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir, low.seriesUid, high.seriesUid); });
  EXPECT_TRUE(contains(
      msg, "different studies (StudyInstanceUID " + std::string(kStudy) + " vs " + high.studyUid))
      << msg;
}

TEST_F(DualEnergy, ExplicitSeriesOnDifferentGridsAreRefusedNamingBoth) {
  SyntheticSeries low = half(80, "1"), high = half(140, "2");
  high.spacing.z = 3.0;
  high.patientMatrix = glm::translate(glm::dmat4(1.0), glm::dvec3(-12.0, 30.0, 90.0));
  test::writeSynthetic(dir, low);
  test::writeSynthetic(dir, high);
  const std::string msg =
      test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir, low.seriesUid, high.seriesUid); });
  EXPECT_TRUE(contains(msg, dir.string() + ": series " + high.seriesUid +
                                " (140 kV): not on the grid of 'series " + low.seriesUid +
                                " (80 kV)': "))
      << msg;
  EXPECT_TRUE(contains(msg, "spacing (0.8, 0.6, 3) vs (0.8, 0.6, 2.5) mm")) << msg;
  EXPECT_TRUE(contains(msg, "origin (-12, 30, 90) vs (-12, 30, 100) mm")) << msg;
}

TEST_F(DualEnergy, EqualKvpIsNoPairAndRefusedByUid) {
  const SyntheticSeries a = half(120, "1"), b = half(120, "2");
  test::writeSynthetic(dir, a);
  test::writeSynthetic(dir, b);
  EXPECT_TRUE(findDualEnergyPairs(dir).empty());
  const std::string msg =
      test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir, a.seriesUid, b.seriesUid); });
  EXPECT_TRUE(contains(msg, "were both taken at 120 kV (KVP): not a dual-energy pair")) << msg;
}

TEST_F(DualEnergy, MissingKvpPairsOnlyWhenGivenExplicitly) {
  SyntheticSeries low = half(80, "1"), high = half(140, "2");
  low.kvp = 0.0;  // not written
  test::writeSynthetic(dir, low);
  test::writeSynthetic(dir, high);
  for (const DicomSeriesInfo& s : listDicomSeries(dir))
    EXPECT_EQ(std::isnan(s.kvp), s.seriesUid == low.seriesUid) << s.seriesUid << " " << s.kvp;
  EXPECT_TRUE(findDualEnergyPairs(dir).empty());
  const std::string msg = test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir); });
  EXPECT_TRUE(contains(msg, low.seriesUid + " \"80 kV\" (8 slices): no KVP")) << msg;

  const Volume v = loadDualEnergyStudy(dir, low.seriesUid, high.seriesUid);
  ASSERT_EQ(v.components(), 2);
  EXPECT_EQ(v.channelName(0), "low energy");
  EXPECT_EQ(v.channelName(1), "high energy");
  EXPECT_DOUBLE_EQ(v.stored(0, 0, 0, 1) - v.stored(0, 0, 0, 0), 10000.0);
  EXPECT_TRUE(contains(allWarnings(v), "no KVP (0018,0060) in series " + low.seriesUid))
      << allWarnings(v);
}

TEST_F(DualEnergy, UnknownOrHalfGivenUidsAreRefused) {
  const SyntheticSeries low = half(80, "1"), high = half(140, "2");
  test::writeSynthetic(dir, low);
  test::writeSynthetic(dir, high);
  const std::string unknown =
      test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir, "1.2.3.999", high.seriesUid); });
  EXPECT_TRUE(contains(unknown,
                       "no series with SeriesInstanceUID 1.2.3.999 (given as the low kV "
                       "series); the directory holds: "))
      << unknown;
  EXPECT_TRUE(contains(unknown, low.seriesUid)) << unknown;
  const std::string halfGiven =
      test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir, low.seriesUid, ""); });
  EXPECT_TRUE(contains(halfGiven, "or neither; got only the low one, " + low.seriesUid))
      << halfGiven;
  const std::string same =
      test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir, low.seriesUid, low.seriesUid); });
  EXPECT_TRUE(contains(same, "given as both the low and the high kV series")) << same;
}

TEST_F(DualEnergy, EmptyDirectoryIsAnErrorNamingIt) {
  const std::string msg = test::inputErrorMessageOf([&] { loadDualEnergyStudy(dir); });
  EXPECT_EQ(msg, dir.string() + ": no DICOM image series, so no dual-energy pair");
}

}  // namespace
}  // namespace easel
