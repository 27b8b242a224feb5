// The viewer's transfer-function editor driven by scripts (issue 9 part 3): a widget drag
// redraws coarse and changes the picture, undo returns to it exactly, the saved function renders
// headless as the window drew it (a points widget's control points and the combine rule too),
// and unsaved changes are never discarded unanswered (issue 13).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "data/image.h"
#include "data/io/load_volume.h"
#include "tests/app/cli_view.h"

namespace easel::test {
namespace {

// Runs `easel view INPUT --size 64x64 --frame-log --script SCRIPT [--exit]` under xvfb.
std::string view(const std::string& input, const std::string& script, const std::string& log,
                 bool exitAtEnd = true, const std::string& options = "") {
  return viewWithScript(input, script, log,
                        " --size 64x64 --frame-log" + std::string(exitAtEnd ? " --exit" : "") +
                            options);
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

// The 2D editor on a value x gradient-magnitude function: a widget dragged in x and y and by
// its top edge, and one added, change the picture; undo returns to it exactly; the saved 2D
// function renders headless as the window drew it. The section is opened, so the 2D canvas
// (and its histogram) is drawn too.
TEST(CliTfEditor, TwoDimensionalDragChangesTheFrameUndoRestoresItAndTheSavedFunctionRenders) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const auto saved = scratch("tf2-saved.json");
  std::filesystem::remove(saved);
  // Kniss's arch over the bone boundary (as cli_test's), dragged down towards soft tissue.
  const std::string arch = writeFile("tf2-arch.json", R"({"format": "easel-transfer-function",
    "version": 1, "widgets": [{"shape": "triangle", "axes": "value-gradient", "apex": 700,
    "half_width": 300, "y": [20, 600], "color": [1, 1, 0.9], "opacity": 0.5}]})");
  const std::string script = writeFile("tf2-events.json", R"([
    {"type": "tf", "command": "show"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tf2-before.png"},
    {"type": "target_ms", "value": 5},
    {"type": "tf_drag", "widget": 0, "by": [-450, -15], "steps": 4},
    {"type": "tf_drag", "widget": 0, "by": [0, 150], "handle": "top", "steps": 2},
    {"type": "tf_add", "shape": "rectangle", "value": 40, "y": 5, "opacity": 0.2},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tf2-dragged.png"},
    {"type": "tf", "command": "save", "file": "cli-tf2-saved.json"},
    {"type": "tf", "command": "undo"},
    {"type": "tf", "command": "undo"},
    {"type": "tf", "command": "undo"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tf2-undone.png"}])");
  const std::string log = view("phantom:torso", script, "tf2", true, " --tf " + arch);
  EXPECT_NE(log.find(": step x"), std::string::npos) << log;  // coarse while dragged
  EXPECT_NE(log.find("transfer function saved to " + saved.string()), std::string::npos) << log;
  EXPECT_EQ(log.find("easel: error"), std::string::npos) << log;
  EXPECT_GT(maxError("tf2-before.png", "tf2-dragged.png"), 0.05);
  EXPECT_EQ(maxError("tf2-before.png", "tf2-undone.png"), 0.0);
  ASSERT_TRUE(std::filesystem::exists(saved));
  const auto headless = scratch("tf2-headless.png");
  const CliRun h = easel("render phantom:torso --size 64x64 --tf " + saved.string() + " -o " +
                         headless.string());
  ASSERT_EQ(h.exitCode, 0) << h.output;
  EXPECT_LE(maxError("tf2-dragged.png", "tf2-headless.png"), 1.0 / 255.0);
  // The function drawn before is the arch file's, as `easel render` draws it.
  const auto original = scratch("tf2-original.png");
  ASSERT_EQ(easel("render phantom:torso --size 64x64 --tf " + arch + " -o " + original.string())
                .exitCode,
            0);
  EXPECT_LE(maxError("tf2-before.png", "tf2-original.png"), 1.0 / 255.0);
}

// The editor's canvas switched from 1D to value x gradient magnitude and back: the 1D function
// becomes rectangles over every gradient (edited there like any 2D function), switching back
// returns to the 1D editor and its picture exactly, and the 2D function saved renders headless
// as the window drew it.
TEST(CliTfEditor, CanvasSwitchesBetween1DAndValueGradient) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const auto saved = scratch("tfs-saved.json");
  std::filesystem::remove(saved);
  const std::string script = writeFile("tfs-events.json", R"([
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfs-1d.png"},
    {"type": "tf", "command": "canvas", "axes": "value-gradient"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfs-2d.png"},
    {"type": "tf_drag", "widget": 0, "by": [0, 150], "handle": "bottom", "steps": 2},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfs-2d-edited.png"},
    {"type": "tf", "command": "save", "file": "cli-tfs-saved.json"},
    {"type": "tf", "command": "canvas", "axes": "value"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfs-back.png"},
    {"type": "tf", "command": "canvas", "axes": "value-gradient"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfs-2d-again.png"}])");
  const std::string log = view("phantom:torso", script, "tfs");
  EXPECT_EQ(log.find("easel: error"), std::string::npos) << log;
  EXPECT_GT(maxError("tfs-2d-edited.png", "tfs-2d.png"), 0.05) << log;
  EXPECT_EQ(maxError("tfs-back.png", "tfs-1d.png"), 0.0);
  EXPECT_EQ(maxError("tfs-2d-again.png", "tfs-2d-edited.png"), 0.0);
  ASSERT_TRUE(std::filesystem::exists(saved));
  std::stringstream text;
  text << std::ifstream(saved).rdbuf();
  EXPECT_NE(text.str().find("value-gradient"), std::string::npos) << text.str();
  const CliRun h = easel("render phantom:torso --size 64x64 --tf " + saved.string() + " -o " +
                         scratch("tfs-headless.png").string());
  ASSERT_EQ(h.exitCode, 0) << h.output;
  EXPECT_LE(maxError("tfs-2d-edited.png", "tfs-headless.png"), 1.0 / 255.0);
}

// The 2D editor over two channels (the dual-energy phantom's 80 and 140 kV): an iodine ellipse
// dragged and resized changes the picture, undo returns to it exactly, and the saved function
// renders headless as the window drew it.
TEST(CliTfEditor, TwoChannelDragChangesTheFrameAndTheSavedFunctionRenders) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const auto saved = scratch("tfc-saved.json");
  std::filesystem::remove(saved);
  const std::string scene = writeFile("tfc-scene.json", R"({"version": 1,
    "volumes": [{"phantom": "dual-energy", "dims": [48, 48, 24], "seed": 3, "noise_hu": 10,
                 "transfer_function": "two", "tf_channels": ["80 kV", "140 kV"]}],
    "transfer_functions": {"two": {"file": ")" +
                                    (sourceRoot() / "scenes/tf/dect-iodine-bone-2d.json").string() +
                                    R"("}}})");
  // Widget 5 is the 100 mg/ml bone ellipse, moved onto soft tissue and made taller.
  const std::string script = writeFile("tfc-events.json", R"([
    {"type": "tf", "command": "show"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfc-before.png"},
    {"type": "tf_drag", "widget": 5, "by": [-150, -100], "steps": 3},
    {"type": "tf_drag", "widget": 5, "by": [0, 40], "handle": "top", "steps": 2},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfc-dragged.png"},
    {"type": "tf", "command": "save", "file": "cli-tfc-saved.json"},
    {"type": "tf", "command": "undo"},
    {"type": "tf", "command": "undo"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfc-undone.png"}])");
  const std::string log = view(scene, script, "tfc");
  EXPECT_EQ(log.find("easel: error"), std::string::npos) << log;
  EXPECT_GT(maxError("tfc-before.png", "tfc-dragged.png"), 0.02) << log;
  EXPECT_EQ(maxError("tfc-before.png", "tfc-undone.png"), 0.0);
  ASSERT_TRUE(std::filesystem::exists(saved));
  const CliRun h = easel("render " + scene + " --size 64x64 --tf " + saved.string() + " -o " +
                         scratch("tfc-headless.png").string());
  ASSERT_EQ(h.exitCode, 0) << h.output;
  EXPECT_LE(maxError("tfc-dragged.png", "tfc-headless.png"), 1.0 / 255.0);
}

// A points widget (as imported functions have) edited point by point: one control point
// dragged changes the picture, undo returns to it exactly, and the saved function renders
// headless as the window drew it; a point added and one removed, and the combine rule set to
// additive (the gaussian overlaps the points widget over bone), change it, and the rule
// round-trips through the saved file. The section is open, so the canvas draws the points.
TEST(CliTfEditor, PointsWidgetControlPointsAndTheCombineRuleAreEditedAndSaved) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const auto saved = scratch("tfpt-saved.json"), combined = scratch("tfpt-combined.json");
  std::filesystem::remove(saved);
  std::filesystem::remove(combined);
  const std::string points = writeFile("tfpt-points.json", R"({"format":
    "easel-transfer-function", "version": 1, "widgets": [
    {"shape": "points", "opacity_points": [[-200, 0], [100, 0], [400, 0.3], [1300, 0.5]],
     "color_points": [[-200, 0.9, 0.6, 0.5], [400, 0.9, 0.3, 0.2], [1300, 1, 1, 0.9]]},
    {"shape": "gaussian", "centre": 1000, "width": 200, "color": [0.3, 0.5, 1],
     "opacity": 0.4}]})");
  // Point 1 (100 HU, opacity 0) to -50 HU at 0.25: soft tissue appears.
  const std::string script = writeFile("tfpt-events.json", R"([
    {"type": "tf", "command": "show"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfpt-before.png"},
    {"type": "target_ms", "value": 5},
    {"type": "tf_drag", "widget": 0, "point": 1, "by": [-150, 0.25], "steps": 4},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfpt-dragged.png"},
    {"type": "tf", "command": "save", "file": "cli-tfpt-saved.json"},
    {"type": "tf", "command": "undo"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfpt-undone.png"},
    {"type": "tf", "command": "add_point", "widget": 0, "value": 700},
    {"type": "tf", "command": "remove_point", "widget": 0, "point": 2},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfpt-removed.png"},
    {"type": "tf", "command": "combine", "rule": "additive"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfpt-additive.png"},
    {"type": "tf", "command": "save", "file": "cli-tfpt-combined.json"},
    {"type": "tf", "command": "undo"},
    {"type": "idle"},
    {"type": "screenshot", "file": "cli-tfpt-max.png"}])");
  const std::string log = view("phantom:torso", script, "tfpt", true, " --tf " + points);
  EXPECT_NE(log.find(": step x"), std::string::npos) << log;  // coarse while dragged
  EXPECT_NE(log.find("transfer function saved to " + saved.string()), std::string::npos) << log;
  EXPECT_EQ(log.find("easel: error"), std::string::npos) << log;
  EXPECT_GT(maxError("tfpt-before.png", "tfpt-dragged.png"), 0.05);
  EXPECT_EQ(maxError("tfpt-before.png", "tfpt-undone.png"), 0.0);
  EXPECT_GT(maxError("tfpt-before.png", "tfpt-removed.png"), 0.01);
  EXPECT_GT(maxError("tfpt-removed.png", "tfpt-additive.png"), 0.01);
  EXPECT_EQ(maxError("tfpt-removed.png", "tfpt-max.png"), 0.0);
  auto render = [&](const std::filesystem::path& tf, const std::string& png) {
    const CliRun h = easel("render phantom:torso --size 64x64 --tf " + tf.string() + " -o " +
                           scratch(png).string());
    EXPECT_EQ(h.exitCode, 0) << h.output;
  };
  ASSERT_TRUE(std::filesystem::exists(saved));
  render(points, "tfpt-original.png");
  EXPECT_LE(maxError("tfpt-before.png", "tfpt-original.png"), 1.0 / 255.0);
  render(saved, "tfpt-headless.png");
  EXPECT_LE(maxError("tfpt-dragged.png", "tfpt-headless.png"), 1.0 / 255.0);
  ASSERT_TRUE(std::filesystem::exists(combined));
  std::stringstream text;
  text << std::ifstream(combined).rdbuf();
  EXPECT_NE(text.str().find("\"additive\""), std::string::npos) << text.str();
  render(combined, "tfpt-combined.png");
  EXPECT_LE(maxError("tfpt-additive.png", "tfpt-combined.png"), 1.0 / 255.0);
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
// that does not exist, a TF file that cannot be read; on a scene of meshes alone, which has no
// function to edit, the editor's events say so.
TEST(CliTfEditor, BadEditorEventsAreReportedAndTheSessionGoesOn) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (package xvfb)";
  const std::string script = writeFile("tfn-events.json", R"([
    {"type": "answer", "button": "cancel"},
    {"type": "tf_drag", "widget": 7, "by": [10, 0]},
    {"type": "tf", "command": "load", "file": "cli-tfn-missing.json"},
    {"type": "tf", "command": "add_point", "widget": 0, "value": 10},
    {"type": "tf_drag", "widget": 0, "point": 1, "by": [10, 0]},
    {"type": "screenshot", "file": "cli-tfn-shot.png"}])");
  std::filesystem::remove(scratch("tfn-shot.png"));
  const std::string log = view("phantom:torso", script, "tfn");
  EXPECT_NE(log.find("'cancel' answers no question"), std::string::npos) << log;
  EXPECT_NE(log.find("tf_drag: no widget 7"), std::string::npos) << log;
  EXPECT_NE(log.find("cli-tfn-missing.json"), std::string::npos) << log;
  EXPECT_NE(log.find("widget 0 is a ramp, not a points widget"), std::string::npos) << log;
  EXPECT_NE(log.find("tf_drag: widget 0 is a ramp"), std::string::npos) << log;
  EXPECT_TRUE(std::filesystem::exists(scratch("tfn-shot.png")));

  const std::string fused = writeFile("tff-events.json", R"([
    {"type": "tf_add", "shape": "box", "value": 40},
    {"type": "tf_drag", "widget": 0, "by": [10, 0]},
    {"type": "screenshot", "file": "cli-tff-shot.png"}])");
  std::filesystem::remove(scratch("tff-shot.png"));
  const auto obj = scratch("tff-triangle.obj");
  std::ofstream(obj) << "v -50 0 -50\nv 50 0 -50\nv 0 0 50\nf 1 2 3\n";
  const std::string meshes = writeFile("tff-meshes.json", R"({"version": 1, "volumes": [],
    "meshes": [{"file": ")" + obj.string() + R"(", "color": [1, 0.5, 0.2, 0.5]}]})");
  const std::string fusedLog = view(meshes, fused, "tff");
  EXPECT_NE(fusedLog.find("the transfer-function editor edits the 1D and 2D functions of "
                          "single-volume scenes"),
            std::string::npos)
      << fusedLog;
  EXPECT_NE(fusedLog.find("tf_drag: the transfer-function editor"), std::string::npos) << fusedLog;
  EXPECT_TRUE(std::filesystem::exists(scratch("tff-shot.png")));
}

}  // namespace
}  // namespace easel::test
