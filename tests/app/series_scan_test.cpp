// The DICOM series picker's model on folders written at test time (two series, one, none): the
// scan runs off the calling thread and says what to open.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <map>
#include <thread>

#include "app/viewer/series_scan.h"
#include "tests/data/dicom/synthetic_series.h"

namespace easel {
namespace {

namespace fs = std::filesystem;

SeriesScan::State waitForScan(SeriesScan& scan) {
  for (int i = 0; i < 3000 && scan.poll() == SeriesScan::State::Scanning; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return scan.state();
}

test::SyntheticSeries series(const std::string& suffix, const std::string& description, int nz) {
  test::SyntheticSeries s;
  s.nz = nz;
  s.studyUid = "1.2.826.0.1.3680043.9.7777";
  s.seriesUid = s.studyUid + "." + suffix;
  s.description = description;
  s.filePrefix = "S" + suffix + "-";
  return s;
}

TEST(SeriesScan, ListsEverySeriesOfAFolderAndOpensTheOnePicked) {
  const fs::path dir = test::freshTempDir("picker");
  test::writeSynthetic(dir, series("1", "axial", 6));
  test::writeSynthetic(dir, series("2", "coronal", 4));
  SeriesScan scan;
  EXPECT_EQ(scan.state(), SeriesScan::State::Idle);
  scan.start(dir);
  ASSERT_EQ(waitForScan(scan), SeriesScan::State::Done) << scan.error();
  ASSERT_EQ(scan.series().size(), 2u);
  std::map<std::string, DicomSeriesInfo> byUid;
  for (const DicomSeriesInfo& s : scan.series()) byUid[s.seriesUid] = s;
  const DicomSeriesInfo& axial = byUid["1.2.826.0.1.3680043.9.7777.1"];
  EXPECT_EQ(axial.description, "axial");
  EXPECT_EQ(axial.sliceCount, 6);
  EXPECT_EQ(axial.modality, "CT");
  EXPECT_EQ(byUid["1.2.826.0.1.3680043.9.7777.2"].sliceCount, 4);
  EXPECT_FALSE(scan.only());  // several: the user picks
  const OpenRequest r = scan.request(1);
  EXPECT_EQ(r.input, dir.string());
  EXPECT_EQ(r.series, scan.series()[1].seriesUid);
  scan.reset();
  EXPECT_EQ(scan.state(), SeriesScan::State::Idle);
  EXPECT_TRUE(scan.series().empty());
  fs::remove_all(dir);
}

TEST(SeriesScan, TheOnlySeriesOpensWithoutAsking) {
  const fs::path dir = test::freshTempDir("picker-one");
  test::writeSynthetic(dir, series("5", "only", 3));
  SeriesScan scan;
  scan.start(dir);
  ASSERT_EQ(waitForScan(scan), SeriesScan::State::Done) << scan.error();
  ASSERT_TRUE(scan.only());
  EXPECT_EQ(*scan.only(), (OpenRequest{dir.string(), "1.2.826.0.1.3680043.9.7777.5"}));
  fs::remove_all(dir);
}

TEST(SeriesScan, AFolderWithoutSeriesSaysSoAndAMissingOneFails) {
  const fs::path dir = test::freshTempDir("picker-none");
  std::ofstream(dir / "notes.txt") << "not DICOM";
  SeriesScan scan;
  scan.start(dir);
  ASSERT_EQ(waitForScan(scan), SeriesScan::State::Done) << scan.error();
  EXPECT_TRUE(scan.series().empty());
  EXPECT_EQ(scan.noneMessage(), "no DICOM series in " + dir.string());
  scan.start(dir / "missing");
  EXPECT_EQ(waitForScan(scan), SeriesScan::State::Failed);
  EXPECT_NE(scan.error().find((dir / "missing").string()), std::string::npos) << scan.error();
  fs::remove_all(dir);
}

// A scan that is abandoned (the dialog closed, another folder opened) neither blocks nor leaks
// into the next one.
TEST(SeriesScan, AnAbandonedScanDoesNotReachTheNextOne) {
  const fs::path a = test::freshTempDir("picker-a"), b = test::freshTempDir("picker-b");
  test::writeSynthetic(a, series("7", "first", 3));
  test::writeSynthetic(b, series("8", "second", 3));
  SeriesScan scan;
  scan.start(a);
  scan.start(b);
  ASSERT_EQ(waitForScan(scan), SeriesScan::State::Done) << scan.error();
  ASSERT_EQ(scan.series().size(), 1u);
  EXPECT_EQ(scan.series()[0].description, "second");
  EXPECT_EQ(scan.directory(), b);
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
}  // namespace easel
