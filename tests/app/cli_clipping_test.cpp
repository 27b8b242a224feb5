// --crop-box, --clip-plane and --no-clip on `easel render`: malformed values name the option and
// the bad part; a clipped render runs; the scene's keys reach the renderer.
#include <gtest/gtest.h>

#include "tests/app/cli_run.h"

namespace easel::test {
namespace {

TEST(CliClipping, MalformedValuesAreRefused) {
  const struct {
    std::string args, fragment;
  } cases[] = {
      {"--crop-box 1,2,3", "--crop-box '1,2,3': expected six comma-separated numbers"},
      {"--crop-box 0,0,0,1,1,x", "'x' is not a finite number"},
      {"--crop-box 0,0,0,1,1,1,1", "expected six comma-separated numbers"},
      {"--crop-box 0,5,0,1,1,1", "crop_box: min[1] = 5 > max[1] = 1"},
      {"--crop-box 0,0,0,1,1,nan", "'nan' is not a finite number"},
      {"--clip-plane 0,0,0,0,0,0", "clip_planes[0]: the normal has zero length"},
      {"--clip-plane 0,0,0,0,0,1,", "expected six comma-separated numbers"},
      {"--clip-plane 0,0,0,0,0,1 --clip-plane 0,0,0,0,0,1 --clip-plane 0,0,0,0,0,1 "
       "--clip-plane 0,0,0,0,0,1 --clip-plane 0,0,0,0,0,1",
       "5 planes, at most 4"},
      {"--no-clip --clip-plane 0,0,0,0,0,1", "--no-clip contradicts"},
  };
  for (const auto& c : cases) {
    const CliRun r = easel("render phantom:torso --size 16x16 -o " +
                           scratch("clip-bad.png").string() + " " + c.args);
    EXPECT_NE(r.exitCode, 0) << c.args;
    EXPECT_NE(r.output.find(c.fragment), std::string::npos) << c.args << "\n" << r.output;
  }
}

TEST(CliClipping, ClippedRenderRuns) {
  const std::string out = scratch("clipped.png").string();
  const CliRun r = easel("render phantom:torso --size 32x32 --step 2 -o " + out +
                         " --crop-box -100,-100,-100,100,100,20 --clip-plane 0,0,0,1,0.2,0");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(CliClipping, SceneKeysAreValidatedWithTheirLine) {
  const std::string scene = writeFile("clip.json", R"({"version": 1,
  "volumes": [{"phantom": "torso"}],
  "render": {"size": [16, 16],
    "clip_planes": [{"point": [0, 0, 0], "normal": [0, 0, 0]}]}})");
  const CliRun r = easel("render " + scene + " -o " + scratch("clip-scene.png").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("clip.json:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/render/clip_planes/0/normal"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace easel::test
