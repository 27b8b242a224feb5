// The transfer-function editor's model (app/viewer/tf_editor.h), GL-free: every operation, undo
// and redo (a drag is one step, a new edit clears redo, the depth is bounded), hit testing of
// widgets and their handles, a points widget's control points, the combine rule, the dirty
// flag, and saving and loading TF files.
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

// A legacy-style points widget: opacity points at -500, 0 and 500 (0, 0.8, 0.4), its colour
// points at -500 and 500, and a widget opacity of 0.5 scaling them on the canvas.
TfEditor pointsEditor() {
  Widget w;
  w.shape = WidgetShape::Points;
  w.opacityPoints = {{-500.0, 0.0}, {0.0, 0.8}, {500.0, 0.4}};
  w.colourPoints = {{-500.0, {1.0, 0.0, 0.0}}, {500.0, {0.0, 0.0, 1.0}}};
  w.opacity = 0.5;
  return TfEditor(TransferFunction({w}, CombineRule::MaxOpacity, "points"), kRange);
}

TEST(TfEditor, MovesAPointsWidgetsControlPointsClampedAtNeighboursAndTheUnitInterval) {
  TfEditor ed = pointsEditor();
  const TransferFunction before = ed.tf();
  const auto& pts = [&]() -> const std::vector<OpacityPoint>& {
    return ed.tf().widgets()[0].opacityPoints;
  };
  ed.movePoint(0, 1, 100.0, -0.3);
  EXPECT_EQ(pts()[1], (OpacityPoint{100.0, 0.5}));
  EXPECT_EQ(pts()[0], (OpacityPoint{-500.0, 0.0}));  // the others stay
  EXPECT_EQ(pts()[2], (OpacityPoint{500.0, 0.4}));
  EXPECT_EQ(ed.tf().widgets()[0].colourPoints, before.widgets()[0].colourPoints);
  EXPECT_EQ(ed.pointAt(0, 1), glm::dvec2(100.0, 0.25));  // on the canvas: times 0.5
  EXPECT_DOUBLE_EQ(ed.curveAt(0, 300.0), 0.5 * (0.5 + (0.4 - 0.5) * 0.5));
  ed.movePoint(0, 1, 1000.0, 2.0);  // past its right neighbour, above 1
  EXPECT_EQ(pts()[1], (OpacityPoint{500.0, 1.0}));
  ed.movePoint(0, 1, -5000.0, -2.0);  // past its left neighbour, below 0
  EXPECT_EQ(pts()[1], (OpacityPoint{-500.0, 0.0}));
  ed.movePoint(0, 0, -300.0, 0.25);  // an end point is free outwards
  EXPECT_EQ(pts()[0], (OpacityPoint{-800.0, 0.25}));
  ed.movePoint(0, 2, 100.0, 0.0);
  EXPECT_EQ(pts()[2], (OpacityPoint{600.0, 0.4}));
  EXPECT_EQ(ed.edges(0), glm::dvec2(-800.0, 600.0));
  EXPECT_EQ(ed.undoDepth(), 5u);  // one step each
  while (ed.undo()) {
  }
  EXPECT_EQ(ed.tf(), before);  // exactly

  // A drag of many moves is one step.
  ed.beginDrag();
  for (int k = 0; k < 10; ++k) ed.movePoint(0, 2, -10.0, 0.01);
  ed.endDrag();
  EXPECT_EQ(ed.undoDepth(), 1u);
  EXPECT_DOUBLE_EQ(pts()[2].value, 400.0);
  EXPECT_NEAR(pts()[2].opacity, 0.5, 1e-12);
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.tf(), before);

  EXPECT_NE(test::errorMessageOf([&] { ed.movePoint(0, 3, 1.0, 0.0); }).find("no point 3"),
            std::string::npos);
  EXPECT_THROW(ed.movePoint(0, -1, 1.0, 0.0), Error);
  EXPECT_THROW(ed.movePoint(1, 0, 1.0, 0.0), Error);
  ed.addWidget(WidgetShape::Box, 0.0);
  EXPECT_NE(
      test::errorMessageOf([&] { ed.movePoint(1, 0, 1.0, 0.0); }).find("not a points widget"),
      std::string::npos);
  EXPECT_THROW(ed.addPoint(1, 0.0), Error);
}

TEST(TfEditor, AddsPointsOnTheCurveAndRemovesThemKeepingTwo) {
  TfEditor ed = pointsEditor();
  const TransferFunction before = ed.tf();
  const double curve = ed.curveAt(0, 250.0);
  EXPECT_EQ(ed.addPoint(0, 250.0), 2);
  auto pts = [&] { return ed.tf().widgets()[0].opacityPoints; };
  ASSERT_EQ(pts().size(), 4u);
  EXPECT_EQ(pts()[2].value, 250.0);
  EXPECT_DOUBLE_EQ(pts()[2].opacity, 0.6);  // halfway from 0.8 to 0.4
  EXPECT_DOUBLE_EQ(ed.curveAt(0, 250.0), curve);  // the function is as it was
  for (double v : {-400.0, 100.0, 400.0}) {
    EXPECT_DOUBLE_EQ(ed.curveAt(0, v), TfEditor(before, kRange).curveAt(0, v)) << v;
  }
  EXPECT_EQ(ed.tf().widgets()[0].colourPoints, before.widgets()[0].colourPoints);
  EXPECT_EQ(ed.addPoint(0, 900.0), 4);  // beyond the end: the end's opacity, held
  EXPECT_EQ(pts().back(), (OpacityPoint{900.0, 0.4}));
  EXPECT_EQ(ed.addPoint(0, 0.0), 2);  // after a point at the same value
  EXPECT_EQ(pts()[2], (OpacityPoint{0.0, 0.8}));
  EXPECT_EQ(ed.undoDepth(), 3u);

  ed.removePoint(0, 2);
  ed.removePoint(0, 4);
  ed.removePoint(0, 2);
  EXPECT_EQ(ed.tf(), before);
  ed.removePoint(0, 1);
  ASSERT_EQ(pts().size(), 2u);
  EXPECT_EQ(pts()[1], (OpacityPoint{500.0, 0.4}));
  const TransferFunction two = ed.tf();
  const std::string message = test::errorMessageOf([&] { ed.removePoint(0, 0); });
  EXPECT_NE(message.find("at least 2 points"), std::string::npos) << message;
  EXPECT_THROW(ed.removePoint(0, 0), Error);
  EXPECT_EQ(ed.tf(), two);
  EXPECT_THROW(ed.removePoint(0, 5), Error);
  EXPECT_THROW(ed.addPoint(0, std::nan("")), Error);
  while (ed.undo()) {
  }
  EXPECT_EQ(ed.tf(), before);
}

TEST(TfEditor, RecoloursTheColourPointNearestAControlPoint) {
  TfEditor ed = pointsEditor();
  EXPECT_EQ(ed.pointColour(0, 0), glm::dvec3(1.0, 0.0, 0.0));
  ed.setPointColour(0, 1, {0.0, 2.0, 0.0});  // 0 is as near -500 as 500: the first
  EXPECT_EQ(ed.tf().widgets()[0].colourPoints[0].rgb, glm::dvec3(0.0, 1.0, 0.0));
  ed.setPointColour(0, 2, {0.5, 0.5, 0.5});
  EXPECT_EQ(ed.tf().widgets()[0].colourPoints[1].rgb, glm::dvec3(0.5));
  EXPECT_EQ(ed.undoDepth(), 2u);
  // One colour: each opacity point gets a colour point of it first, then one is set.
  ed.setColour(0, {0.2, 0.4, 0.6});
  ed.setPointColour(0, 2, {1.0, 1.0, 1.0});
  const std::vector<ColourPoint> c = ed.tf().widgets()[0].colourPoints;
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], (ColourPoint{-500.0, {0.2, 0.4, 0.6}}));
  EXPECT_EQ(c[1], (ColourPoint{0.0, {0.2, 0.4, 0.6}}));
  EXPECT_EQ(c[2], (ColourPoint{500.0, {1.0, 1.0, 1.0}}));
}

TEST(TfEditor, HitTestsAPointsWidgetsControlPointsFirst) {
  TfEditor ed = pointsEditor();  // points on the canvas at (-500, 0), (0, 0.4), (500, 0.2)
  const double tv = 5.0, to = 0.02;
  EXPECT_EQ(ed.hit(2.0, 0.41, tv, to), (TfHit{0, TfHandle::Point, 1}));
  EXPECT_EQ(ed.hit(498.0, 0.2, tv, to), (TfHit{0, TfHandle::Point, 2}));
  EXPECT_EQ(ed.hit(-500.0, 0.0, tv, to), (TfHit{0, TfHandle::Point, 0}));
  // The outer points are the edges: away from the point, the edge.
  EXPECT_EQ(ed.hit(-500.0, 0.3, tv, to), (TfHit{0, TfHandle::LeftEdge}));
  // Under the curve as drawn (0.5 * the points), not as normalised to its peak.
  EXPECT_EQ(ed.hit(100.0, 0.3, tv, to), (TfHit{0, TfHandle::Body}));
  EXPECT_EQ(ed.hit(100.0, 0.45, tv, to), TfHit{});
  // The nearest point in reach wins.
  ed.addPoint(0, 3.0);
  EXPECT_EQ(ed.hit(2.5, 0.4, tv, to).point, 2);
  EXPECT_EQ(ed.hit(0.5, 0.4, tv, to).point, 1);
}

TEST(TfEditor, CombineRuleIsOneUndoableStepAndSaved) {
  TfEditor ed = pointsEditor();
  ed.setCombineRule(CombineRule::Additive);
  EXPECT_EQ(ed.tf().combineRule(), CombineRule::Additive);
  EXPECT_TRUE(ed.dirty());
  const auto file = test::outputDir() / "tf-editor-points.json";
  ed.movePoint(0, 1, 50.0, 0.1);
  ed.save(file);
  EXPECT_EQ(loadTransferFunction(file), ed.tf());
  EXPECT_EQ(loadTransferFunction(file).combineRule(), CombineRule::Additive);
  ed.undo();
  ed.undo();
  EXPECT_EQ(ed.tf().combineRule(), CombineRule::MaxOpacity);
}

TEST(TfEditorScript, ParsesTheEditorEvents) {
  const auto events = parseEventScript(R"([
    {"type": "tf_add", "shape": "gaussian", "value": 300},
    {"type": "tf_drag", "widget": 0, "by": [50, -0.1], "steps": 2},
    {"type": "tf_drag", "widget": 1, "by": [20, 0], "handle": "left"},
    {"type": "tf", "command": "undo"},
    {"type": "tf", "command": "save", "file": "out/tf.json"},
    {"type": "answer", "button": "discard"},
    {"type": "answer", "button": "save", "file": "a.json"},
    {"type": "tf_drag", "widget": 2, "point": 3, "by": [-10, 0.2]},
    {"type": "tf", "command": "add_point", "widget": 1, "value": -120.5},
    {"type": "tf", "command": "remove_point", "widget": 1, "point": 4},
    {"type": "tf", "command": "combine", "rule": "additive"}])",
                                       "/scripts/s.json");
  ASSERT_EQ(events.size(), 11u);
  EXPECT_EQ(events[7].type, ScriptEvent::Type::TfDrag);
  EXPECT_EQ(events[7].widget, 2);
  EXPECT_EQ(events[7].point, 3);
  EXPECT_EQ(events[7].to, glm::dvec2(-10, 0.2));
  EXPECT_EQ(events[1].point, -1);  // a widget's body
  EXPECT_EQ(events[8].text, "add_point");
  EXPECT_EQ(events[8].widget, 1);
  EXPECT_EQ(events[8].value, -120.5);
  EXPECT_EQ(events[9].text, "remove_point");
  EXPECT_EQ(events[9].point, 4);
  EXPECT_EQ(events[10].text, "combine");
  EXPECT_EQ(events[10].mode, std::optional<std::string>("additive"));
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
  EXPECT_NE(error(R"([{"type": "tf_add", "shape": "star", "value": 1}])")
                .find("unknown shape 'star'"),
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
  EXPECT_NE(error(R"([{"type": "tf_drag", "widget": 0, "by": [1, 0], "handle": "middle"}])")
                .find("unknown handle 'middle'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "flip"}])").find("unknown tf command 'flip'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "save"}])").find("needs 'file'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "undo", "file": "x"}])").find("takes no 'file'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf_drag", "widget": 0, "point": 1, "by": [1, 0],
                       "handle": "left"}])")
                .find("no 'handle'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "add_point", "widget": 0}])")
                .find("needs 'value'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "remove_point", "widget": 0}])")
                .find("needs 'point'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "undo", "widget": 0}])")
                .find("'undo' takes no 'widget'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "add_point", "widget": 0, "value": 1,
                       "point": 2}])")
                .find("'add_point' takes no 'point'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "combine", "rule": "sum"}])")
                .find("unknown combine rule 'sum'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf", "command": "combine"}])").find("needs 'rule'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "answer", "button": "ok"}])").find("unknown button 'ok'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "answer", "button": "cancel", "file": "x"}])")
                .find("only 'save' takes a 'file'"),
            std::string::npos);
}

}  // namespace
}  // namespace easel
