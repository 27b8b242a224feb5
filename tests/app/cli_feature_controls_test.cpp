// The viewer's reconstruction and conditions section driven by scripts (issue 9 part 4): new
// spatial conditions are an undoable edit of the function that changes the picture, rules that
// do not parse are reported and change nothing, boundary-aware reconstruction switches on and
// is refused (and left off) where the function has conditions; each time the saved session
// rendered headless is what the window drew.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "data/image.h"
#include "data/io/load_volume.h"
#include "tests/app/cli_view.h"

namespace easel::test {
namespace {

// The air-pocket phantom (small) with the repository's "air near blood" function.
std::string airScene() {
  return writeFile("fc-scene.json", R"({"version": 1,
    "volumes": [{"phantom": "air-pockets", "dims": [48, 48, 48], "noise_hu": 10,
                 "transfer_function": "air"}],
    "transfer_functions": {"air": {"file": ")" +
                                        (sourceRoot() / "scenes/tf/air-near-blood.json").string() +
                                        R"("}}})");
}

TEST(CliFeatureControls, ConditionsAreAnUndoableEditAndBadRulesChangeNothing) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  // Without the rule the air around the body shows; "near soft-tissue" keeps the air at the skin.
  const std::string script = writeFile("fc-events.json", R"([
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-fc-near.png"},
    {"type": "conditions", "rules": []},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-fc-none.png"},
    {"type": "conditions", "rules": ["air near"]},
    {"type": "conditions", "rules": ["air near bone"]},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-fc-none-still.png"},
    {"type": "conditions", "rules": ["air near soft-tissue > 0.3"], "context_opacity": 0.02},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-fc-not-near.png"},
    {"type": "tf", "command": "undo"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-fc-undone.png"},
    {"type": "tf", "command": "redo"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-fc-redone.png"}])");
  const std::string log = viewAndSaveSession(airScene(), script, "fc", "64x64");
  EXPECT_GT(maxError("fc-none.png", "fc-near.png"), 0.05) << log;
  EXPECT_GT(maxError("fc-not-near.png", "fc-none.png"), 0.05);
  EXPECT_GT(maxError("fc-not-near.png", "fc-near.png"), 0.05);
  EXPECT_EQ(maxError("fc-none-still.png", "fc-none.png"), 0.0);
  EXPECT_EQ(maxError("fc-undone.png", "fc-none.png"), 0.0);
  EXPECT_EQ(maxError("fc-redone.png", "fc-not-near.png"), 0.0);
  // The parser's message names the line and what is wrong; an unknown label is named too.
  EXPECT_NE(log.find("spatial rule, line 1"), std::string::npos) << log;
  EXPECT_NE(log.find("bone"), std::string::npos) << log;
  std::stringstream session;
  session << std::ifstream(scratch("fc-session.json")).rdbuf();
  EXPECT_NE(session.str().find("air near soft-tissue > 0.3"), std::string::npos) << session.str();
  expectSessionRendersAsShown("fc", "fc-redone.png", "64x64");
}

TEST(CliFeatureControls, BoundaryAwareReconstructionSwitchesOnAndIsRefusedWithConditions) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const std::string script = writeFile("fc-ba-events.json", R"([
    {"type": "reconstruction", "mode": "boundary-aware"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-fc-ba-refused.png"},
    {"type": "conditions", "rules": []},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-fc-ba-standard.png"},
    {"type": "reconstruction", "mode": "boundary-aware", "sigma": 1.5},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-fc-ba-on.png"}])");
  const std::string log = viewAndSaveSession(airScene(), script, "fc-ba", "64x64");
  EXPECT_NE(log.find("boundary-aware reconstruction is off: "), std::string::npos) << log;
  EXPECT_NE(log.find("spatial conditions"), std::string::npos) << log;
  EXPECT_GT(maxError("fc-ba-on.png", "fc-ba-standard.png"), 1.5 / 255.0) << log;
  std::stringstream session;
  session << std::ifstream(scratch("fc-ba-session.json")).rdbuf();
  EXPECT_NE(session.str().find("boundary-aware"), std::string::npos) << session.str();
  expectSessionRendersAsShown("fc-ba", "fc-ba-on.png", "64x64");
}

}  // namespace
}  // namespace easel::test
