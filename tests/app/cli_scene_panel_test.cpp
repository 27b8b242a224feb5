// The viewer's scene panel driven by scripts (issue 9 part 4): hiding a volume, weighting,
// moving and turning volumes and meshes, making a mesh translucent (the frame moves to the
// A-buffer) and opaque again, and editing one volume's function of a fused scene; each time
// the saved session rendered headless is what the window drew.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "data/image.h"
#include "data/io/load_volume.h"
#include "tests/app/cli_view.h"

namespace easel::test {
namespace {

// Two torso phantoms side by side and an opaque octahedron between them (OBJ written here).
std::string fusedScene() {
  const auto obj = scratch("sp-octahedron.obj");
  const double r = 40.0;
  std::ofstream(obj) << "v " << r << " 0 0\nv " << -r << " 0 0\nv 0 " << r << " 0\nv 0 " << -r
                     << " 0\nv 0 0 " << r << "\nv 0 0 " << -r << "\n"
                     << "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
  return writeFile("sp-scene.json", R"({"version": 1,
    "volumes": [{"phantom": "torso", "dims": [24, 24, 24], "spacing": [6, 6, 6],
                 "transfer_function": "ct-bone"},
                {"phantom": "torso", "dims": [24, 24, 24], "spacing": [6, 6, 6],
                 "transfer_function": "ct-soft-tissue",
                 "transform": [1,0,0,90, 0,1,0,0, 0,0,1,0, 0,0,0,1]}],
    "meshes": [{"file": ")" + obj.string() +
                                        R"(", "color": [0.9, 0.6, 0.3, 1.0]}]})");
}

// `easel view SCENE --script SCRIPT --exit --save-scene NAME-session.json` at 64x64.
TEST(CliScenePanel, EditsChangeTheFrameAndTheSessionRendersThemHeadless) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const std::string script = writeFile("sp-events.json", R"([
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-sp-before.png"},
    {"type": "volume", "index": 1, "visible": false},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-sp-hidden.png"},
    {"type": "volume", "index": 1, "visible": true, "weight": 0.4, "translate": [0, 0, 20],
     "rotate": [0, 0, 30]},
    {"type": "mesh", "index": 0, "translate": [0, 0, 30], "rotate": [20, 0, 0]},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-sp-moved.png"}])");
  const std::string log =
      viewAndSaveSession(fusedScene(), script, "sp-edits", "64x64", " --frame-log");
  EXPECT_GT(maxError("sp-hidden.png", "sp-before.png"), 0.05) << "hiding a volume changes nothing";
  EXPECT_GT(maxError("sp-moved.png", "sp-hidden.png"), 0.05);
  EXPECT_GT(maxError("sp-moved.png", "sp-before.png"), 0.05);
  expectSessionRendersAsShown("sp-edits", "sp-moved.png", "64x64");
}

// A translucent mesh moves the frame to the A-buffer (as `easel render` would for the saved
// session), an opaque one back to the fused renderer.
TEST(CliScenePanel, MeshOpacitySwitchesBetweenTheFusedAndTheABufferFrames) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const std::string translucent = writeFile("sp-alpha-events.json", R"([
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-sp-opaque.png"},
    {"type": "mesh", "index": 0, "color": [0.2, 0.5, 1.0, 0.4]},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-sp-translucent.png"}])");
  viewAndSaveSession(fusedScene(), translucent, "sp-alpha", "64x64", " --frame-log");
  EXPECT_GT(maxError("sp-translucent.png", "sp-opaque.png"), 0.05);
  std::stringstream session;
  session << std::ifstream(scratch("sp-alpha-session.json")).rdbuf();
  EXPECT_NE(session.str().find("0.4"), std::string::npos) << session.str();
  expectSessionRendersAsShown("sp-alpha", "sp-translucent.png", "64x64");

  const std::string back = writeFile("sp-back-events.json", R"([
    {"type": "mesh", "index": 0, "color": [0.2, 0.5, 1.0, 0.4]},
    {"type": "idle"},
    {"type": "mesh", "index": 0, "color": [0.9, 0.6, 0.3, 1.0]},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-sp-opaque-again.png"}])");
  viewAndSaveSession(fusedScene(), back, "sp-back", "64x64", " --frame-log");
  EXPECT_LE(maxError("sp-opaque-again.png", "sp-opaque.png"), 1.0 / 255.0);
  expectSessionRendersAsShown("sp-back", "sp-opaque-again.png", "64x64");
}

// The editor edits the chosen volume's function; the session carries it inline.
TEST(CliScenePanel, EditorEditsTheChosenVolumesFunction) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const std::string script = writeFile("sp-tf-events.json", R"([
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-sp-tf-before.png"},
    {"type": "volume", "index": 1, "edit": true},
    {"type": "tf_drag", "widget": 0, "by": [-150, 0.3], "steps": 2},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-sp-tf-after.png"}])");
  const std::string log =
      viewAndSaveSession(fusedScene(), script, "sp-tf", "64x64", " --frame-log");
  EXPECT_GT(maxError("sp-tf-after.png", "sp-tf-before.png"), 0.02) << log;
  std::stringstream session;
  session << std::ifstream(scratch("sp-tf-session.json")).rdbuf();
  EXPECT_NE(session.str().find("edited-volume-1"), std::string::npos) << session.str();
  expectSessionRendersAsShown("sp-tf", "sp-tf-after.png", "64x64");
}

// Edits that cannot be drawn are taken back and reported; objects that do not exist are named.
TEST(CliScenePanel, EditsThatCannotBeDrawnAreUndoneAndReported) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const std::string script = writeFile("sp-bad-events.json", R"([
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-sp-bad-before.png"},
    {"type": "volume", "index": 0, "visible": false},
    {"type": "volume", "index": 1, "visible": false},
    {"type": "volume", "index": 7, "weight": 0.5},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-sp-bad-after.png"}])");
  const std::string log =
      viewAndSaveSession(fusedScene(), script, "sp-bad", "64x64", " --frame-log");
  EXPECT_NE(log.find("the scene edit was undone: every volume is hidden"), std::string::npos)
      << log;
  EXPECT_NE(log.find("the scene has 2 volumes"), std::string::npos) << log;
  // Volume 0 stays hidden, volume 1 is back: the frame shows volume 1 and the mesh.
  EXPECT_GT(maxError("sp-bad-after.png", "sp-bad-before.png"), 0.05);
  expectSessionRendersAsShown("sp-bad", "sp-bad-after.png", "64x64");
}

}  // namespace
}  // namespace easel::test
