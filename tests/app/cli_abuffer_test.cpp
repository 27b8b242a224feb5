// easel render on hybrid scenes (translucent meshes through the A-buffer): the methods, the DCH
// outputs, --explain's one program per non-empty bucket, the reference, and the refusals.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "data/image.h"
#include "data/io/load_volume.h"
#include "tests/app/cli_run.h"

namespace easel::test {
namespace {

// The torso phantom inside two nested translucent octahedra (OBJ written here).
std::string hybridScene() {
  const auto obj = [](const std::string& name, double r) {
    const auto p = scratch(name);
    std::ofstream(p) << "v " << r << " 0 0\nv " << -r << " 0 0\nv 0 " << r << " 0\nv 0 " << -r
                     << " 0\nv 0 0 " << r << "\nv 0 0 " << -r << "\n"
                     << "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
    return p.string();
  };
  return writeFile("hybrid.json", R"({"version": 1,
    "volumes": [{"phantom": "torso", "dims": [32, 32, 32], "spacing": [6, 6, 6],
                 "transfer_function": "ct-bone"}],
    "meshes": [{"file": ")" + obj("outer.obj", 150.0) + R"(", "color": [0.9, 0.6, 0.3, 0.3]},
               {"file": ")" + obj("inner.obj", 70.0) + R"(", "color": [0.2, 0.5, 1.0, 0.5]}]})");
}

TEST(CliABuffer, MethodsAgreeWithTheReferenceAndExplainTheirBuckets) {
  const std::string scene = hybridScene();
  const auto ref = scratch("hybrid-ref.png");
  CliRun r = easel("render " + scene + " --size 48x48 --reference -o " + ref.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const std::string m : {"static", "ppao", "ppdp", "ppao+ppdp"}) {
    const auto out = scratch("hybrid-" + m + ".png");
    r = easel("render " + scene + " --size 48x48 --abuffer " + m + " --explain -o " +
              out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("abuffer-" + m), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("one program per non-empty bucket"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(m == "ppdp" ? "peel  array    8" : "program abuffer-a"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(", 0 dropped"), std::string::npos) << r.output;  // at most 6 deep
    // 8-bit images of float against double: the edge pixels may differ.
    const ImageError e = compareImages(readImage(out), readImage(ref));
    EXPECT_LE(e.fractionOver1of255, 0.02) << m;
  }
}

TEST(CliABuffer, DchWritesTheHistogramAndItsPictures) {
  const auto csv = scratch("hybrid-dch.csv");
  const CliRun r = easel("render " + hybridScene() + " --size 40x40 --dch " + csv.string() +
                         " -o " + scratch("hybrid-dch.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "depth_complexity,pixels");
  long pixels = 0;
  while (std::getline(in, line)) pixels += std::stol(line.substr(line.find(',') + 1));
  EXPECT_EQ(pixels, 40 * 40);
  const auto stem = csv.parent_path() / csv.stem();
  EXPECT_EQ(readImage(stem.string() + "-complexity.png").width, 40);
  EXPECT_GT(readImage(stem.string() + "-histogram.png").width, 0);
}

// The viewer draws hybrid scenes through the same A-buffer: its screenshot is the headless
// render of the same scene.
TEST(CliABuffer, ViewerShowsHybridScenes) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const auto shot = scratch("hybrid-view.png"), headless = scratch("hybrid-headless.png");
  const std::string cmd = std::string("xvfb-run -a -s '-screen 0 640x480x24' ") + EASEL_EXE +
                          " view " + hybridScene() + " --size 48x48 --screenshot " +
                          shot.string() + " --exit > " + scratch("hybrid-view.log").string() +
                          " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << scratch("hybrid-view.log");
  const CliRun h = easel("render " + hybridScene() + " --size 48x48 -o " + headless.string());
  ASSERT_EQ(h.exitCode, 0) << h.output;
  EXPECT_LE(compareImages(readImage(shot), readImage(headless)).maxError, 1.0 / 255.0);
}

TEST(CliABuffer, RefusalsSayWhatToChange) {
  CliRun r = easel("render phantom:torso --size 16x16 --dch " + scratch("no.csv").string() +
                   " -o " + scratch("no.png").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--abuffer"), std::string::npos) << r.output;
  r = easel("render " + hybridScene() + " --size 64x64 --abuffer-pool-max 0.001 -o " +
            scratch("capped.png").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("more than its cap"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the A-buffer pool limit setting"), std::string::npos) << r.output;
  r = easel("render " + hybridScene() + " --abuffer ppx -o " + scratch("x.png").string());
  EXPECT_NE(r.exitCode, 0);
}

}  // namespace
}  // namespace easel::test
