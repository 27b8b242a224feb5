// The transfer-function editor's model (app/viewer/tf_editor.h), GL-free: every operation, undo
// and redo (a drag is one step, a new edit clears redo, the depth is bounded), hit testing of
// widgets and their handles, the dirty flag, and saving and loading TF files.
#include "app/viewer/tf_editor.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/viewer/event_script.h"
#include "tests/support/data_root.h"
#include "tests/support/error_message.h"
#include "tf/presets.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

const glm::dvec2 kRange{-1000.0, 1000.0};  // a tenth: 200 wide

TfEditor emptyEditor(std::size_t depth = TfEditor::kDefaultUndoDepth) {
  return TfEditor(TransferFunction({}, CombineRule::MaxOpacity, "edited"), kRange, depth);
}

TEST(TfEditor, AddsWidgetsOfEachShapeAtTheValueWithADefaultWidth) {
  TfEditor ed = emptyEditor();
  EXPECT_EQ(ed.addWidget(WidgetShape::Gaussian, 300.0), 0);
  EXPECT_EQ(ed.addWidget(WidgetShape::Trapezoid, 0.0, 0.8), 1);
  EXPECT_EQ(ed.addWidget(WidgetShape::Ramp, -200.0), 2);
  EXPECT_EQ(ed.addWidget(WidgetShape::Box, 500.0), 3);
  const auto& w = ed.tf().widgets();
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0].p[0], 300.0);
  EXPECT_EQ(w[0].p[1], 50.0);  // sigma: a quarter of the width
  EXPECT_EQ(ed.edges(0), glm::dvec2(200.0, 400.0));
  EXPECT_EQ(ed.edges(1), glm::dvec2(-100.0, 100.0));
  EXPECT_EQ(w[1].opacity, 0.8);
  EXPECT_EQ(ed.edges(2), glm::dvec2(-300.0, -100.0));
  EXPECT_EQ(ed.edges(3), glm::dvec2(400.0, 600.0));
  EXPECT_NE(w[0].colour, w[1].colour);
  EXPECT_GT(w[3].z, w[0].z);  // a new widget is on top
  EXPECT_EQ(ed.tf().name(), "edited");
  EXPECT_NE(test::errorMessageOf([&] { ed.addWidget(WidgetShape::Ellipse, 0.0); }).find("1D"),
            std::string::npos);
}

TEST(TfEditor, MovesResizesRecoloursRelabelsAndDeletes) {
  TfEditor ed = emptyEditor();
  ed.addWidget(WidgetShape::Trapezoid, 0.0, 0.5);
  ed.move(0, 50.0, 0.25);
  EXPECT_EQ(ed.edges(0), glm::dvec2(-50.0, 150.0));
  EXPECT_EQ(ed.centre(0), 50.0);
  EXPECT_EQ(ed.tf().widgets()[0].opacity, 0.75);
  ed.move(0, 0.0, 1.0);
  EXPECT_EQ(ed.tf().widgets()[0].opacity, 1.0);  // clamped
  ed.resize(0, TfHandle::RightEdge, 50.0);       // scaled about the left edge
  EXPECT_EQ(ed.edges(0), glm::dvec2(-50.0, 200.0));
  const auto& p = ed.tf().widgets()[0].p;
  EXPECT_DOUBLE_EQ(p[1], -50.0 + 62.5);
  EXPECT_DOUBLE_EQ(p[2], -50.0 + 187.5);
  ed.resize(0, TfHandle::LeftEdge, 1e6);  // cannot cross the other edge
  EXPECT_GT(ed.edges(0).y, ed.edges(0).x);
  EXPECT_NEAR(ed.edges(0).y - ed.edges(0).x, 2.0, 1e-9);  // a thousandth of the range

  ed.addWidget(WidgetShape::Gaussian, 300.0);
  ed.resize(1, TfHandle::RightEdge, 20.0);  // the centre stays, sigma grows by half
  EXPECT_EQ(ed.tf().widgets()[1].p[0], 300.0);
  EXPECT_EQ(ed.tf().widgets()[1].p[1], 60.0);
  EXPECT_THROW(ed.resize(1, TfHandle::Body, 1.0), Error);

  ed.setColour(1, {0.1, 0.2, 2.0});
  EXPECT_EQ(ed.tf().widgets()[1].colour, glm::dvec3(0.1, 0.2, 1.0));
  ed.setOpacity(1, 0.3);
  EXPECT_EQ(ed.tf().widgets()[1].opacity, 0.3);
  ed.setLabel(1, "Soft Tissue");
  EXPECT_EQ(ed.tf().widgets()[1].label, "soft-tissue");
  ed.setLabel(1, "My Organ");
  EXPECT_EQ(ed.tf().widgets()[1].label, "My Organ");
  ed.remove(0);
  ASSERT_EQ(ed.tf().widgets().size(), 1u);
  EXPECT_EQ(ed.tf().widgets()[0].shape, WidgetShape::Gaussian);
  EXPECT_NE(test::errorMessageOf([&] { ed.remove(5); }).find("no widget 5"), std::string::npos);
}

TEST(TfEditor, AppliesPresets) {
  TfEditor ed = emptyEditor();
  ed.applyPreset("ct-bone");
  EXPECT_EQ(ed.tf(), presetTransferFunction("ct-bone"));
  EXPECT_TRUE(ed.dirty());
  EXPECT_THROW(ed.applyPreset("no-such-preset"), Error);
  EXPECT_EQ(ed.tf(), presetTransferFunction("ct-bone"));
  EXPECT_TRUE(ed.undo());
  EXPECT_TRUE(ed.tf().widgets().empty());
  EXPECT_FALSE(ed.dirty());
}

TEST(TfEditor, UndoAndRedoStepThroughEditsAndADragIsOneStep) {
  TfEditor ed = emptyEditor();
  const TransferFunction empty = ed.tf();
  ed.addWidget(WidgetShape::Gaussian, 0.0);
  const TransferFunction added = ed.tf();
  ed.beginDrag();
  for (int k = 0; k < 10; ++k) ed.move(0, 10.0, 0.01);
  ed.endDrag();
  const TransferFunction dragged = ed.tf();
  EXPECT_EQ(ed.undoDepth(), 2u);
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.tf(), added);  // the whole drag undone at once
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.tf(), empty);
  EXPECT_FALSE(ed.undo());
  EXPECT_TRUE(ed.redo());
  EXPECT_EQ(ed.tf(), added);
  EXPECT_TRUE(ed.redo());
  EXPECT_EQ(ed.tf(), dragged);
  EXPECT_FALSE(ed.redo());
  // A drag that changes nothing is no step.
  ed.beginDrag();
  ed.endDrag();
  EXPECT_EQ(ed.undoDepth(), 2u);
  // A new edit clears redo.
  ed.undo();
  EXPECT_TRUE(ed.canRedo());
  ed.setOpacity(0, 0.9);
  EXPECT_FALSE(ed.canRedo());
  EXPECT_FALSE(ed.redo());
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.tf(), added);
}

TEST(TfEditor, UndoDepthIsBounded) {
  TfEditor ed = emptyEditor(3);
  ed.addWidget(WidgetShape::Box, 0.0);
  for (int k = 1; k <= 5; ++k) ed.setOpacity(0, 0.1 * k);
  EXPECT_EQ(ed.undoDepth(), 3u);
  int undone = 0;
  while (ed.undo()) ++undone;
  EXPECT_EQ(undone, 3);
  EXPECT_DOUBLE_EQ(ed.tf().widgets()[0].opacity, 0.2);  // the oldest kept state
}

TEST(TfEditor, RevisionMovesOnEveryChange) {
  TfEditor ed = emptyEditor();
  const auto r0 = ed.revision();
  ed.addWidget(WidgetShape::Box, 0.0);
  const auto r1 = ed.revision();
  EXPECT_GT(r1, r0);
  ed.setOpacity(0, ed.tf().widgets()[0].opacity);  // no change: no revision
  EXPECT_EQ(ed.revision(), r1);
  ed.undo();
  EXPECT_GT(ed.revision(), r1);
}

TEST(TfEditor, HitTestsHandlesAndBodiesTopmostFirst) {
  TfEditor ed = emptyEditor();
  ed.addWidget(WidgetShape::Box, 0.0, 0.5);   // [-100, 100]
  ed.addWidget(WidgetShape::Box, 50.0, 0.3);  // [-50, 150], on top
  const double tv = 5.0, to = 0.02;
  EXPECT_EQ(ed.hit(-100.0, 0.2, tv, to), (TfHit{0, TfHandle::LeftEdge}));
  EXPECT_EQ(ed.hit(103.0, 0.4, tv, to), (TfHit{0, TfHandle::RightEdge}));
  EXPECT_EQ(ed.hit(150.0, 0.1, tv, to), (TfHit{1, TfHandle::RightEdge}));
  EXPECT_EQ(ed.hit(20.0, 0.1, tv, to), (TfHit{1, TfHandle::Body}));   // both: the top one
  EXPECT_EQ(ed.hit(20.0, 0.45, tv, to), (TfHit{0, TfHandle::Body}));  // above the top one
  EXPECT_EQ(ed.hit(-80.0, 0.1, tv, to), (TfHit{0, TfHandle::Body}));
  EXPECT_EQ(ed.hit(20.0, 0.8, tv, to), TfHit{});    // above both
  EXPECT_EQ(ed.hit(500.0, 0.1, tv, to), TfHit{});   // beside both
  EXPECT_EQ(ed.hit(-100.0, 0.9, tv, to), TfHit{});  // an edge reaches its widget's opacity
  // A gaussian: under its curve, not in its tails' empty corners.
  ed.addWidget(WidgetShape::Gaussian, 600.0, 1.0);  // sigma 50, edges 500 and 700
  EXPECT_EQ(ed.hit(600.0, 0.9, tv, to), (TfHit{2, TfHandle::Body}));
  EXPECT_EQ(ed.hit(680.0, 0.9, tv, to), TfHit{});
  EXPECT_EQ(ed.hit(700.0, 0.9, tv, to), (TfHit{2, TfHandle::RightEdge}));
}

TEST(TfEditor, DirtyTracksTheLastSavedOrLoadedState) {
  TfEditor ed = emptyEditor();
  EXPECT_FALSE(ed.dirty());
  ed.addWidget(WidgetShape::Gaussian, 10.0);
  EXPECT_TRUE(ed.dirty());
  ed.undo();
  EXPECT_FALSE(ed.dirty());  // back where it started
  ed.redo();
  const auto file = test::outputDir() / "tf-editor-dirty.json";
  ed.save(file);
  EXPECT_FALSE(ed.dirty());
  EXPECT_EQ(ed.lastFile(), file.string());
  ed.move(0, 5.0, 0.0);
  EXPECT_TRUE(ed.dirty());
  ed.undo();
  EXPECT_FALSE(ed.dirty());
  ed.undo();  // before the save
  EXPECT_TRUE(ed.dirty());
}

TEST(TfEditor, SaveThenLoadRoundTripsEqual) {
  TfEditor ed = emptyEditor();
  ed.addWidget(WidgetShape::Trapezoid, 100.0, 0.4);
  ed.addWidget(WidgetShape::Gaussian, 400.0, 0.7);
  ed.setLabel(1, "bone");
  ed.setColour(0, {0.3, 0.6, 0.9});
  ed.resize(0, TfHandle::LeftEdge, -33.3);
  const auto file = test::outputDir() / "tf-editor-roundtrip.json";
  std::filesystem::remove(file);
  ed.save(file);
  EXPECT_EQ(loadTransferFunction(file), ed.tf());
  TfEditor other = emptyEditor();
  other.load(file);
  EXPECT_EQ(other.tf(), ed.tf());
  EXPECT_FALSE(other.dirty());
  EXPECT_TRUE(other.undo());  // loading is an edit
  EXPECT_TRUE(other.tf().widgets().empty());
  EXPECT_TRUE(other.dirty());
}

TEST(TfEditor, AFailedSaveOrLoadKeepsEverything) {
  TfEditor ed = emptyEditor();
  ed.addWidget(WidgetShape::Ramp, 0.0);
  const TransferFunction before = ed.tf();
  const auto blocker = test::outputDir() / "tf-editor-not-a-dir";
  std::ofstream(blocker) << "a file, so nothing can be written below it";
  const std::string message = test::errorMessageOf([&] { ed.save(blocker / "tf.json"); });
  EXPECT_NE(message, "(no error)");
  EXPECT_NE(message.find("tf-editor-not-a-dir"), std::string::npos) << message;
  EXPECT_TRUE(ed.dirty());
  EXPECT_EQ(ed.lastFile(), "");
  EXPECT_THROW(ed.load(blocker), Error);  // not a TF document
  EXPECT_EQ(ed.tf(), before);
  EXPECT_TRUE(ed.dirty());
  EXPECT_THROW(ed.load(test::outputDir() / "no-such-tf.json"), InputError);
}

TEST(TfEditor, RefusesTwoDimensionalFunctions) {
  Widget arch;
  arch.shape = WidgetShape::Rectangle;
  arch.axes = WidgetAxes::ValueGradient;
  arch.p = {0.0, 100.0, 0.0, 50.0};
  const TransferFunction tf({arch}, CombineRule::MaxOpacity, "2d");
  EXPECT_NE(test::errorMessageOf([&] { TfEditor(tf, kRange); }).find("1D"), std::string::npos);
}

TEST(TfEditorScript, ParsesTheEditorEvents) {
  const auto events = parseEventScript(R"([
    {"type": "tf_add", "shape": "gaussian", "value": 300},
    {"type": "tf_drag", "widget": 0, "by": [50, -0.1], "steps": 2},
    {"type": "tf_drag", "widget": 1, "by": [20, 0], "handle": "left"},
    {"type": "tf", "command": "undo"},
    {"type": "tf", "command": "save", "file": "out/tf.json"},
    {"type": "answer", "button": "discard"},
    {"type": "answer", "button": "save", "file": "a.json"}])",
                                       "/scripts/s.json");
  ASSERT_EQ(events.size(), 7u);
  EXPECT_EQ(events[0].type, ScriptEvent::Type::TfAdd);
  EXPECT_EQ(events[0].text, "gaussian");
  EXPECT_EQ(events[0].value, 300.0);
  EXPECT_EQ(events[0].to.y, 0.5);  // default opacity
  EXPECT_EQ(events[1].type, ScriptEvent::Type::TfDrag);
  EXPECT_EQ(events[1].to, glm::dvec2(50, -0.1));
  EXPECT_EQ(events[1].steps, 2);
  EXPECT_EQ(events[1].handle, "body");
  EXPECT_EQ(events[2].handle, "left");
  EXPECT_EQ(events[2].widget, 1);
  EXPECT_EQ(events[3].type, ScriptEvent::Type::Tf);
  EXPECT_EQ(events[3].text, "undo");
  EXPECT_EQ(events[4].file, "/scripts/out/tf.json");
  EXPECT_EQ(events[5].type, ScriptEvent::Type::Answer);
  EXPECT_EQ(events[5].text, "discard");
  EXPECT_EQ(events[6].file, "/scripts/a.json");
}

TEST(TfEditorScript, ErrorsNameTheProblem) {
  auto error = [](const std::string& text) {
    return test::errorMessageOf([&] { parseEventScript(text, "s.json"); });
  };
  EXPECT_NE(error(R"([{"type": "tf_add", "shape": "ellipse", "value": 1}])")
                .find("unknown shape 'ellipse'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf_add", "shape": "box"}])").find("needs 'value'"),
            std::string::npos);
  EXPECT_NE(
      error(R"([{"type": "tf_add", "shape": "box", "value": 1, "opacity": 2}])").find("opacity"),
      std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf_drag", "widget": 0, "by": [1]}])").find("by"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf_drag", "widget": 0, "by": [1, 0.1], "handle": "left"}])")
                .find("opacity of 0"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf_drag", "widget": 0, "by": [1, 0], "handle": "top"}])")
                .find("unknown handle 'top'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "flip"}])").find("unknown tf command 'flip'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "save"}])").find("needs 'file'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "undo", "file": "x"}])").find("takes no 'file'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "answer", "button": "ok"}])").find("unknown button 'ok'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "answer", "button": "cancel", "file": "x"}])")
                .find("only 'save' takes a 'file'"),
            std::string::npos);
}

}  // namespace
}  // namespace easel
