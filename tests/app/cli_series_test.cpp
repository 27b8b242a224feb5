// The viewer's open path carries a DICOM series: `easel view DIR --series UID` and a script's
// "open" {file, series} on a folder holding two series show the one named, as `easel render`
// draws a scene whose volume names that series; the recent files remember it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "data/io/load_volume.h"
#include "tests/app/cli_run.h"
#include "tests/data/dicom/synthetic_series.h"

namespace easel {
namespace {

namespace fs = std::filesystem;
using test::easel;
using test::scratch;
using test::writeFile;

const char kStudy[] = "1.2.826.0.1.3680043.9.7777.50";

// Two series of one study that look different on screen: other extents, so the default camera
// frames another box.
test::SyntheticSeries seriesOfStudy(const std::string& suffix, int nx, int nz) {
  test::SyntheticSeries s;
  s.nx = nx;
  s.nz = nz;
  s.studyUid = kStudy;
  s.seriesUid = std::string(kStudy) + "." + suffix;
  s.description = "series " + suffix;
  s.filePrefix = "S" + suffix + "-";
  return s;
}

std::string render(const fs::path& dir, const std::string& series, const std::string& name) {
  const std::string scene = writeFile(name + ".json", R"({"version": 1, "volumes": [{"file": ")" +
                                                          dir.string() + R"(", "series": ")" +
                                                          series + R"("}]})");
  const std::string png = scratch(name + ".png").string();
  const test::CliRun r = easel("render " + scene + " --size 128x128 -o " + png);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return png;
}

TEST(CliSeries, ViewerOpensTheDicomSeriesNamedOnTheCommandLineAndInTheScript) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const fs::path dir = scratch("two-series");
  fs::remove_all(dir);
  const test::SyntheticSeries a = seriesOfStudy("1", 32, 8), b = seriesOfStudy("2", 16, 12);
  test::writeSynthetic(dir, a);
  test::writeSynthetic(dir, b);
  const std::string script = writeFile("series-events.json", R"([
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-series-first.png"},
    {"type": "open", "file": "cli-two-series", "series": ")" + b.seriesUid + R"("},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-series-picked.png"}])");
  const auto config = scratch("series-config"), log = scratch("series.log");
  fs::remove_all(config);
  const std::string cmd = "EASEL_CONFIG_DIR=" + config.string() +
                          " xvfb-run -a -s '-screen 0 640x480x24' " + EASEL_EXE + " view " +
                          dir.string() + " --series " + a.seriesUid +
                          " --size 128x128 --script " + script + " --exit > " + log.string() +
                          " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << log;
  std::stringstream out;
  out << std::ifstream(log).rdbuf();
  EXPECT_NE(out.str().find("easel: opened " + dir.string() + " (series " + b.seriesUid + ")"),
            std::string::npos)
      << out.str();
  const std::string headlessA = render(dir, a.seriesUid, "series-a"),
                    headlessB = render(dir, b.seriesUid, "series-b");
  const Image first = readImage(scratch("series-first.png")),
              picked = readImage(scratch("series-picked.png"));
  EXPECT_LE(compareImages(first, readImage(headlessA)).maxError, 1.0 / 255.0);
  EXPECT_LE(compareImages(picked, readImage(headlessB)).maxError, 1.0 / 255.0);
  EXPECT_GT(compareImages(readImage(headlessA), readImage(headlessB)).maxError, 0.1);
  std::stringstream recent;
  recent << std::ifstream(config / "recent.json").rdbuf();
  EXPECT_NE(recent.str().find("\"series\": \"" + b.seriesUid + "\""), std::string::npos)
      << recent.str();
}

TEST(CliSeries, ASeriesOnAnInputThatIsNoDicomFolderIsRefused) {
  const test::CliRun r = easel("view phantom:torso --series 1.2.3 --no-panel --exit");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("phantom:torso: a series (1.2.3) picks one of a DICOM folder's series"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace easel
