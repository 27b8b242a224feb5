// The viewer's transfer-function editor driven by scripts (issue 9 part 3): a widget drag
// redraws coarse and changes the picture, undo returns to it exactly, the saved function renders
// headless as the window drew it, and unsaved changes are never discarded unanswered (issue 13).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "data/image.h"
#include "data/io/load_volume.h"
#include "tests/app/cli_run.h"

namespace easel::test {
namespace {

bool haveXvfb() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

// Runs `easel view INPUT --size 64x64 --script SCRIPT [--exit]` under xvfb; its output.
std::string view(const std::string& input, const std::string& script, const std::string& log,
                 bool exitAtEnd = true, const std::string& options = "") {
  const auto config = scratch(log + "-config");
  std::filesystem::remove_all(config);
  const auto out = scratch(log + ".log");
  const std::string cmd = "EASEL_CONFIG_DIR=" + config.string() +
                          " timeout 120 xvfb-run -a -s '-screen 0 640x480x24' " + EASEL_EXE +
                          " view " + input + " --size 64x64 --frame-log --script " + script +
                          (exitAtEnd ? " --exit" : "") + options + " > " + out.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::stringstream text;
  text << std::ifstream(out).rdbuf();
  EXPECT_EQ(rc, 0) << text.str();
  return text.str();
}

double maxError(const std::string& a, const std::string& b) {
  return compareImages(readImage(scratch(a)), readImage(scratch(b))).maxError;
}

TEST(CliTfEditor, DragChangesTheFrameUndoRestoresItAndTheSavedFunctionRendersHeadless) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const auto saved = scratch("tfe-saved.json");
  std::filesystem::remove(saved);
  // ct-bone's ramp (150..1000 HU) dragged 300 HU down: soft tissue appears.
  const std::string script = writeFile("tfe-events.json", R"([
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfe-before.png"},
    {"type": "target_ms", "value": 5},
    {"type": "tf_drag", "widget": 0, "by": [-300, 0], "steps": 4},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfe-dragged.png"},
    {"type": "tf", "command": "save", "file": "cli-tfe-saved.json"},
    {"type": "tf", "command": "undo"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfe-undone.png"},
    {"type": "tf", "command": "redo"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfe-redone.png"}])");
  const auto session = scratch("tfe-session.json");
  std::filesystem::remove(session);
  const std::string log =
      view("phantom:torso", script, "tfe", true, " --save-scene " + session.string());
  EXPECT_NE(log.find(": step x"), std::string::npos) << log;  // coarse while dragged
  EXPECT_NE(log.find("transfer function saved to " + saved.string()), std::string::npos) << log;
  EXPECT_GT(maxError("tfe-before.png", "tfe-dragged.png"), 0.05);
  EXPECT_EQ(maxError("tfe-before.png", "tfe-undone.png"), 0.0);
  EXPECT_EQ(maxError("tfe-dragged.png", "tfe-redone.png"), 0.0);
  ASSERT_TRUE(std::filesystem::exists(saved));
  const auto headless = scratch("tfe-headless.png");
  const CliRun h = easel("render phantom:torso --size 64x64 --tf " + saved.string() + " -o " +
                         headless.string());
  ASSERT_EQ(h.exitCode, 0) << h.output;
  EXPECT_LE(maxError("tfe-dragged.png", "tfe-headless.png"), 1.0 / 255.0);
  // The saved session carries the edited function inline: easel render reproduces the window.
  const auto replayed = scratch("tfe-session.png");
  const CliRun r = easel("render " + session.string() + " -o " + replayed.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_LE(maxError("tfe-redone.png", "tfe-session.png"), 1.0 / 255.0);
}

// An edit, then File > Open: the prompt holds the open, the scene stays until it is answered;
// cancel keeps it, discard opens the new input, save writes the function first.
TEST(CliTfEditor, OpeningAnotherInputAsksBeforeDiscardingUnsavedChanges) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const auto saved = scratch("tfp-saved.json");
  std::filesystem::remove(saved);
  const std::string script = writeFile("tfp-events.json", R"([
    {"type": "tf_drag", "widget": 0, "by": [-300, 0]},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfp-edited.png"},
    {"type": "open", "file": "phantom:sinus"},
    {"type": "idle"},
    {"type": "wait", "seconds": 0.2},
    {"type": "screenshot", "file": "cli-tfp-held.png"},
    {"type": "answer", "button": "cancel"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfp-cancelled.png"},
    {"type": "open", "file": "phantom:sinus"},
    {"type": "answer", "button": "discard"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfp-discarded.png"},
    {"type": "tf_add", "shape": "gaussian", "value": 40, "opacity": 0.3},
    {"type": "open", "file": "phantom:torso"},
    {"type": "answer", "button": "save", "file": "cli-tfp-saved.json"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfp-reopened.png"}])");
  const std::string log = view("phantom:torso", script, "tfp");
  EXPECT_NE(log.find("easel: unsaved transfer-function changes: asking before opening "
                     "phantom:sinus"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("easel: unsaved transfer-function changes: kept (opening phantom:sinus "
                     "cancelled)"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("easel: unsaved transfer-function changes: discarded"), std::string::npos)
      << log;
  EXPECT_NE(log.find("easel: unsaved transfer-function changes: saved to " + saved.string()),
            std::string::npos)
      << log;
  EXPECT_EQ(maxError("tfp-edited.png", "tfp-held.png"), 0.0);  // nothing opened unanswered
  EXPECT_EQ(maxError("tfp-edited.png", "tfp-cancelled.png"), 0.0);
  const auto sinus = scratch("tfp-sinus.png"), torso = scratch("tfp-torso.png");
  ASSERT_EQ(easel("render phantom:sinus --size 64x64 -o " + sinus.string()).exitCode, 0);
  ASSERT_EQ(easel("render phantom:torso --size 64x64 -o " + torso.string()).exitCode, 0);
  EXPECT_LE(maxError("tfp-discarded.png", "tfp-sinus.png"), 1.0 / 255.0);
  EXPECT_LE(maxError("tfp-reopened.png", "tfp-torso.png"), 1.0 / 255.0);
  // The saved function is the sinus' with the added widget: it renders what was on screen.
  ASSERT_TRUE(std::filesystem::exists(saved));
  const auto sinusEdited = scratch("tfp-sinus-edited.png");
  const CliRun r = easel("render phantom:sinus --size 64x64 --tf " + saved.string() + " -o " +
                         sinusEdited.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_GT(maxError("tfp-sinus-edited.png", "tfp-sinus.png"), 0.01);
}

// Closing the window (q) with unsaved changes asks too; the window closes once answered.
TEST(CliTfEditor, ClosingTheWindowAsksBeforeDiscardingUnsavedChanges) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const std::string script = writeFile("tfq-events.json", R"([
    {"type": "tf_add", "shape": "box", "value": 40},
    {"type": "key", "key": "q"},
    {"type": "idle"},
    {"type": "answer", "button": "discard"}])");
  const std::string log = view("phantom:torso", script, "tfq", false);
  EXPECT_NE(log.find("easel: unsaved transfer-function changes: asking before closing"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("easel: unsaved transfer-function changes: discarded"), std::string::npos)
      << log;
}

// Without a panel nobody can answer once the script has ended: the window closes, saying so.
TEST(CliTfEditor, WithoutAPanelClosingAfterTheScriptDoesNotHang) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const std::string script = writeFile("tfu-events.json", R"([
    {"type": "tf_add", "shape": "box", "value": 40},
    {"type": "key", "key": "q"}])");
  const std::string log = view("phantom:torso", script, "tfu", false, " --no-panel");
  EXPECT_NE(log.find("easel: unsaved transfer-function changes: discarded (no panel to ask in)"),
            std::string::npos)
      << log;
}

// Bad editor events are reported and the session goes on: an answer with no question, a widget
// that does not exist, a TF file that cannot be read; on a fused scene, which has no 1D
// function of one volume to edit, the editor's events say so.
TEST(CliTfEditor, BadEditorEventsAreReportedAndTheSessionGoesOn) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const std::string script = writeFile("tfn-events.json", R"([
    {"type": "answer", "button": "cancel"},
    {"type": "tf_drag", "widget": 7, "by": [10, 0]},
    {"type": "tf", "command": "load", "file": "cli-tfn-missing.json"},
    {"type": "screenshot", "file": "cli-tfn-shot.png"}])");
  std::filesystem::remove(scratch("tfn-shot.png"));
  const std::string log = view("phantom:torso", script, "tfn");
  EXPECT_NE(log.find("'cancel' answers no question"), std::string::npos) << log;
  EXPECT_NE(log.find("tf_drag: no widget 7"), std::string::npos) << log;
  EXPECT_NE(log.find("cli-tfn-missing.json"), std::string::npos) << log;
  EXPECT_TRUE(std::filesystem::exists(scratch("tfn-shot.png")));

  const std::string fused = writeFile("tff-events.json", R"([
    {"type": "tf_add", "shape": "box", "value": 40},
    {"type": "tf_drag", "widget": 0, "by": [10, 0]},
    {"type": "screenshot", "file": "cli-tff-shot.png"}])");
  std::filesystem::remove(scratch("tff-shot.png"));
  const std::string fusedLog =
      view((sourceRoot() / "scenes/fused-phantoms.json").string(), fused, "tff");
  EXPECT_NE(fusedLog.find("the transfer-function editor edits 1D functions of single-volume "
                          "scenes"),
            std::string::npos)
      << fusedLog;
  EXPECT_NE(fusedLog.find("tf_drag: the transfer-function editor"), std::string::npos) << fusedLog;
  EXPECT_TRUE(std::filesystem::exists(scratch("tff-shot.png")));
}

}  // namespace
}  // namespace easel::test
