// The viewer's clipping driven by scripts (issue 9 part 2, docs/clipping.md): a crop box and a
// clip plane cut the picture, dragging a face's handle in the view moves that face, a box the
// renderers would refuse is reported and not applied, and the saved session rendered headless
// is what the window drew.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "data/image.h"
#include "data/io/load_volume.h"
#include "tests/app/cli_view.h"

namespace easel::test {
namespace {

TEST(CliViewerClipping, CropBoxPlaneAndHandleDragCutThePictureAsTheHeadlessPathDoes) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  // The torso phantom spans +-64 mm: the box keeps its right half (x < 0 is
  // the patient's right), the drag then pulls the box's max-x face in.
  const std::string script = writeFile("vc-events.json", R"([
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-vc-full.png"},
    {"type": "crop_box", "min": [-400, -400, -400], "max": [0, 400, 400]},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-vc-box.png"},
    {"type": "crop_drag", "face": "max_x", "by": [-15, 0], "steps": 3},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-vc-dragged.png"},
    {"type": "clip_plane", "point": [0, 0, 0], "normal": [0, 0, -1]},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-vc-plane.png"},
    {"type": "crop_box", "min": [5, 0, 0], "max": [1, 0, 0]}])");
  const std::string log = viewAndSaveSession("phantom:torso", script, "vc", "96x96");
  EXPECT_GT(maxError("vc-box.png", "vc-full.png"), 0.05);
  EXPECT_GT(maxError("vc-dragged.png", "vc-box.png"), 0.05);
  EXPECT_GT(maxError("vc-plane.png", "vc-dragged.png"), 0.05);
  EXPECT_NE(log.find("the cut was not applied: crop_box: min[0]"), std::string::npos) << log;

  std::ifstream in(scratch("vc-session.json"));
  const nlohmann::json session = nlohmann::json::parse(in);
  const auto& box = session.at("render").at("crop_box");
  const double maxX = box.at("max")[0].get<double>();
  EXPECT_LT(maxX, -5.0) << box.dump();  // the face moved from 0 towards -x
  EXPECT_EQ(session.at("render").at("clip_planes").size(), 1u);

  expectSessionRendersAsShown("vc", "vc-plane.png", "96x96");
}

}  // namespace
}  // namespace easel::test
