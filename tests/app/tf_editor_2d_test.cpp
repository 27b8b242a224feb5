// The 2D transfer-function editor's model (app/viewer/tf_editor_2d.h), GL-free: adding each
// shape at a canvas point, moving, resizing by each edge (extents stay positive), hit testing
// of edges and bodies, undo/redo (a drag is one step), the dirty flag, saving and loading 2D
// files, refusing 1D functions and other axes, and the canvas a volume gives.
#include "app/viewer/tf_editor_2d.h"
#include "app/viewer/tf_convert.h"
#include "app/viewer/tf_density.h"

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>

#include "app/viewer/event_script.h"
#include "tests/support/data_root.h"
#include "tests/support/error_message.h"
#include "tf/presets.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

// x: -1000..1000 HU (a tenth: 200), y: 0..500 HU/mm (a tenth: 50).
const TfCanvas2D kCanvas{WidgetAxes::ValueGradient, {-1000.0, 1000.0}, {0.0, 500.0}};

TfEditor2D emptyEditor(std::size_t depth = TfEditor2D::kDefaultUndoDepth) {
  return TfEditor2D(TransferFunction({}, CombineRule::MaxOpacity, "edited"), kCanvas, depth);
}

TEST(TfEditor2D, AddsEachShapeAtThePointATenthOfEachAxisInSize) {
  TfEditor2D ed = emptyEditor();
  EXPECT_EQ(ed.addWidget(WidgetShape::Ellipse, 100.0, 200.0), 0);
  EXPECT_EQ(ed.addWidget(WidgetShape::Rectangle, -300.0, 100.0, 0.8), 1);
  EXPECT_EQ(ed.addWidget(WidgetShape::Triangle, 500.0, 300.0), 2);
  const auto& w = ed.tf().widgets();
  ASSERT_EQ(w.size(), 3u);
  EXPECT_TRUE(ed.tf().is2D());
  EXPECT_EQ(ed.tf().axes(), WidgetAxes::ValueGradient);
  EXPECT_EQ(w[0].p, (std::array<double, 4>{100.0, 200.0, 100.0, 25.0}));
  EXPECT_EQ(ed.bounds(0), glm::dvec4(0.0, 200.0, 175.0, 225.0));
  EXPECT_EQ(ed.bounds(1), glm::dvec4(-400.0, -200.0, 75.0, 125.0));
  EXPECT_EQ(w[1].opacity, 0.8);
  EXPECT_EQ(w[2].p, (std::array<double, 4>{500.0, 100.0, 275.0, 325.0}));
  EXPECT_EQ(ed.centre(2), glm::dvec2(500.0, 300.0));
  EXPECT_EQ(ed.edges(2), glm::dvec2(400.0, 600.0));
  EXPECT_GT(w[2].z, w[0].z);
  EXPECT_NE(w[0].colour, w[1].colour);
  EXPECT_NE(test::errorMessageOf([&] { ed.addWidget(WidgetShape::Gaussian, 0.0, 0.0); })
                .find("2D shapes"),
            std::string::npos);
  EXPECT_EQ(ed.valueRange(), kCanvas.x);  // the canvas' x, as a TfEditor
}

TEST(TfEditor2D, MovesEachShapeInXAndY) {
  TfEditor2D ed = emptyEditor();
  ed.addWidget(WidgetShape::Ellipse, 0.0, 200.0);
  ed.addWidget(WidgetShape::Rectangle, 0.0, 200.0);
  ed.addWidget(WidgetShape::Triangle, 0.0, 200.0);
  for (int i = 0; i < 3; ++i) ed.move(i, 50.0, -25.0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ed.centre(i), glm::dvec2(50.0, 175.0)) << i;
  EXPECT_EQ(ed.bounds(1), glm::dvec4(-50.0, 150.0, 150.0, 200.0));
  // A triangle's top stays above its apex at y = 0.
  ed.move(2, 0.0, -1e6);
  EXPECT_GT(ed.tf().widgets()[2].p[3], 0.0);
  EXPECT_NEAR(ed.tf().widgets()[2].p[3], 0.5, 1e-12);  // a thousandth of the y axis
}

TEST(TfEditor2D, ResizesByEachEdgeKeepingExtentsPositive) {
  TfEditor2D ed = emptyEditor();
  ed.addWidget(WidgetShape::Rectangle, 0.0, 200.0);  // [-100, 100] x [175, 225]
  ed.resize(0, TfHandle::LeftEdge, -20.0);
  ed.resize(0, TfHandle::RightEdge, 30.0);
  ed.resize(0, TfHandle::TopEdge, 10.0);
  ed.resize(0, TfHandle::BottomEdge, -5.0);
  EXPECT_EQ(ed.bounds(0), glm::dvec4(-120.0, 130.0, 170.0, 235.0));
  ed.resize(0, TfHandle::LeftEdge, 1e6);  // cannot cross the right edge
  EXPECT_NEAR(ed.bounds(0).y - ed.bounds(0).x, 2.0, 1e-9);
  ed.resize(0, TfHandle::TopEdge, -1e6);
  EXPECT_NEAR(ed.bounds(0).w - ed.bounds(0).z, 0.5, 1e-9);
  EXPECT_THROW(ed.resize(0, TfHandle::Body, 1.0), Error);

  ed.addWidget(WidgetShape::Ellipse, 0.0, 200.0);  // rx 100, ry 25, about its centre
  ed.resize(1, TfHandle::RightEdge, 20.0);
  ed.resize(1, TfHandle::LeftEdge, 10.0);  // inwards
  ed.resize(1, TfHandle::TopEdge, 5.0);
  ed.resize(1, TfHandle::BottomEdge, 5.0);  // inwards
  EXPECT_EQ(ed.tf().widgets()[1].p, (std::array<double, 4>{0.0, 200.0, 110.0, 25.0}));
  ed.resize(1, TfHandle::BottomEdge, 1e6);
  EXPECT_GT(ed.tf().widgets()[1].p[3], 0.0);

  ed.addWidget(WidgetShape::Triangle, 0.0, 200.0);  // half-width 100, y 175..225
  ed.resize(2, TfHandle::RightEdge, 40.0);
  ed.resize(2, TfHandle::TopEdge, 75.0);
  ed.resize(2, TfHandle::BottomEdge, -100.0);
  EXPECT_EQ(ed.tf().widgets()[2].p, (std::array<double, 4>{0.0, 140.0, 75.0, 300.0}));
  ed.resize(2, TfHandle::BottomEdge, 1e6);  // the cut stays below the top
  EXPECT_LT(ed.tf().widgets()[2].p[2], ed.tf().widgets()[2].p[3]);
  ed.resize(2, TfHandle::LeftEdge, 1e6);
  EXPECT_GT(ed.tf().widgets()[2].p[1], 0.0);
  for (const Widget& w : ed.tf().widgets()) EXPECT_NO_THROW(w.validate("test"));
}

TEST(TfEditor2D, HitTestsEdgesAndBodiesTopmostFirst) {
  TfEditor2D ed = emptyEditor();
  ed.addWidget(WidgetShape::Rectangle, 0.0, 200.0);  // [-100, 100] x [175, 225]
  ed.addWidget(WidgetShape::Ellipse, 300.0, 200.0);  // centre (300, 200), rx 100, ry 25
  ed.addWidget(WidgetShape::Triangle, -500.0, 300.0);  // apex -500, hw 100, y 275..325
  const double tx = 5.0, ty = 2.0;
  EXPECT_EQ(ed.hit(-102.0, 200.0, tx, ty), (TfHit{0, TfHandle::LeftEdge}));
  EXPECT_EQ(ed.hit(99.0, 180.0, tx, ty), (TfHit{0, TfHandle::RightEdge}));
  EXPECT_EQ(ed.hit(0.0, 226.0, tx, ty), (TfHit{0, TfHandle::TopEdge}));
  EXPECT_EQ(ed.hit(0.0, 175.5, tx, ty), (TfHit{0, TfHandle::BottomEdge}));
  EXPECT_EQ(ed.hit(0.0, 200.0, tx, ty), (TfHit{0, TfHandle::Body}));
  EXPECT_EQ(ed.hit(0.0, 240.0, tx, ty), TfHit{});
  EXPECT_EQ(ed.hit(-102.0, 240.0, tx, ty), TfHit{});  // beyond the edge's span
  // The ellipse: its outline by quadrant, not its bounding box's corners.
  EXPECT_EQ(ed.hit(201.0, 200.0, tx, ty), (TfHit{1, TfHandle::LeftEdge}));
  EXPECT_EQ(ed.hit(403.0, 200.0, tx, ty), (TfHit{1, TfHandle::RightEdge}));
  EXPECT_EQ(ed.hit(300.0, 225.5, tx, ty), (TfHit{1, TfHandle::TopEdge}));
  EXPECT_EQ(ed.hit(300.0, 174.0, tx, ty), (TfHit{1, TfHandle::BottomEdge}));
  EXPECT_EQ(ed.hit(390.0, 222.0, tx, ty), TfHit{});  // the box's corner: outside
  EXPECT_EQ(ed.hit(330.0, 205.0, tx, ty), (TfHit{1, TfHandle::Body}));
  // The triangle: its slanted sides at the pointer's height, its top.
  EXPECT_EQ(ed.hit(-500.0 - 100.0 * 300.0 / 325.0, 300.0, tx, ty),
            (TfHit{2, TfHandle::LeftEdge}));
  EXPECT_EQ(ed.hit(-500.0, 325.0, tx, ty), (TfHit{2, TfHandle::TopEdge}));
  EXPECT_EQ(ed.hit(-500.0, 300.0, tx, ty), (TfHit{2, TfHandle::Body}));
  EXPECT_EQ(ed.hit(-500.0, 200.0, tx, ty), TfHit{});  // below its cut
  // Overlapping bodies: the top one.
  ed.addWidget(WidgetShape::Rectangle, 0.0, 200.0);
  ed.resize(3, TfHandle::LeftEdge, 50.0);
  EXPECT_EQ(ed.hit(20.0, 200.0, tx, ty), (TfHit{3, TfHandle::Body}));
  EXPECT_EQ(ed.hit(-60.0, 200.0, tx, ty), (TfHit{0, TfHandle::Body}));
}

TEST(TfEditor2D, UndoRedoADragIsOneStepAndDirtyTracksTheSavedState) {
  TfEditor2D ed = emptyEditor();
  const TransferFunction empty = ed.tf();
  ed.addWidget(WidgetShape::Ellipse, 0.0, 100.0);
  const TransferFunction added = ed.tf();
  ed.beginDrag();
  for (int k = 0; k < 5; ++k) ed.move(0, 10.0, 5.0);
  ed.resize(0, TfHandle::TopEdge, 10.0);
  ed.endDrag();
  const TransferFunction dragged = ed.tf();
  EXPECT_EQ(ed.undoDepth(), 2u);
  EXPECT_TRUE(ed.dirty());
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.tf(), added);
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.tf(), empty);
  EXPECT_FALSE(ed.dirty());
  EXPECT_TRUE(ed.redo());
  EXPECT_TRUE(ed.redo());
  EXPECT_EQ(ed.tf(), dragged);
  const auto r = ed.revision();
  ed.setOpacity(0, 0.9);
  ed.setColour(0, {0.2, 0.4, 0.6});
  ed.setLabel(0, "Bone");
  EXPECT_GT(ed.revision(), r);
  EXPECT_EQ(ed.tf().widgets()[0].label, "bone");
  EXPECT_FALSE(ed.canRedo());
  ed.remove(0);
  EXPECT_TRUE(ed.tf().widgets().empty());
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.tf().widgets().size(), 1u);
}

TEST(TfEditor2D, SavesAndLoads2DFilesAndRefusesOthers) {
  TfEditor2D ed = emptyEditor();
  ed.addWidget(WidgetShape::Triangle, 300.0, 200.0, 0.6);
  ed.addWidget(WidgetShape::Ellipse, -200.0, 50.0);
  ed.resize(0, TfHandle::BottomEdge, -40.0);
  const auto file = test::outputDir() / "tf-editor-2d-roundtrip.json";
  std::filesystem::remove(file);
  ed.save(file);
  EXPECT_FALSE(ed.dirty());
  EXPECT_EQ(loadTransferFunction(file), ed.tf());
  TfEditor2D other = emptyEditor();
  other.load(file);
  EXPECT_EQ(other.tf(), ed.tf());
  EXPECT_FALSE(other.dirty());
  EXPECT_EQ(other.lastFile(), file.string());

  // A 1D function (file or preset) and one over other axes are refused, changing nothing.
  const auto oneD = test::outputDir() / "tf-editor-2d-bone.json";
  std::filesystem::remove(oneD);
  saveTransferFunction(presetTransferFunction("ct-bone"), oneD);
  EXPECT_NE(test::errorMessageOf([&] { other.load(oneD); }).find("1D"), std::string::npos);
  EXPECT_NE(test::errorMessageOf([&] { other.applyPreset("ct-bone"); }).find("1D"),
            std::string::npos);
  EXPECT_FALSE(other.canEdit(presetTransferFunction("ct-bone")));
  EXPECT_EQ(other.tf(), ed.tf());
  Widget pair;
  pair.shape = WidgetShape::Rectangle;
  pair.axes = WidgetAxes::TwoChannels;
  pair.p = {0.0, 100.0, 0.0, 100.0};
  const TransferFunction channels({pair}, CombineRule::MaxOpacity, "pair");
  EXPECT_FALSE(other.canEdit(channels));
  EXPECT_NE(test::errorMessageOf([&] { TfEditor2D(channels, kCanvas); }).find("two-channels"),
            std::string::npos);
  EXPECT_NO_THROW(TfEditor2D(channels, TfCanvas2D{WidgetAxes::TwoChannels, {0, 200}, {0, 200}}));
  EXPECT_THROW(TfEditor2D(presetTransferFunction("ct-bone"), kCanvas), Error);
  EXPECT_THROW(TfEditor2D(TransferFunction({}, CombineRule::MaxOpacity, "e"),
                          TfCanvas2D{WidgetAxes::Value, {0, 1}, {0, 1}}),
               Error);
}

TEST(TfEditor2D, ACanvasSpansTheVolumesValuesAndGradientsAndTheWidgets) {
  Volume v({8, 2, 2}, VoxelType::F32);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 8; ++i) v.setStored(i, j, k, 10.0 * i);  // 10 per mm
  Widget arch;
  arch.shape = WidgetShape::Triangle;
  arch.axes = WidgetAxes::ValueGradient;
  arch.p = {40.0, 5.0, -3.0, 30.0};
  const TfCanvas2D c = canvasFor(v, TransferFunction({arch}, CombineRule::MaxOpacity, "arch"));
  EXPECT_EQ(c.axes, WidgetAxes::ValueGradient);
  EXPECT_EQ(c.x, glm::dvec2(0.0, 70.0));
  EXPECT_EQ(c.y.x, 0.0);
  EXPECT_NEAR(c.y.y, 30.0, 0.1);  // the arch's top above the largest gradient, 10
  arch.p = {40.0, 5.0, 1.0, 4.0};
  EXPECT_EQ(canvasFor(v, TransferFunction({arch}, CombineRule::MaxOpacity, "arch")).y,
            glm::dvec2(0.0, 10.0));
}

// What the loader derives for a 2D editor: the canvas canvasFor gives, and a histogram of every
// voxel over it (a ramp's gradient is 10 per mm inside, 5 at its clamped ends).
TEST(TfEditor2D, EditorDataIsTheCanvasAndTheHistogramOfEveryVoxel) {
  Volume v({8, 2, 2}, VoxelType::F32);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 8; ++i) v.setStored(i, j, k, 10.0 * i);
  Widget arch;
  arch.shape = WidgetShape::Triangle;
  arch.axes = WidgetAxes::ValueGradient;
  arch.p = {40.0, 5.0, 1.0, 4.0};
  const TransferFunction tf({arch}, CombineRule::MaxOpacity, "arch");
  const EditorData e = editorData(v, tf);
  const TfCanvas2D c = canvasFor(v, tf);
  EXPECT_EQ(e.canvas.axes, c.axes);
  EXPECT_EQ(e.canvas.x, c.x);
  EXPECT_EQ(e.canvas.y, c.y);
  ASSERT_TRUE(e.density);
  EXPECT_TRUE(e.density->matches(&v, WidgetAxes::ValueGradient));
  EXPECT_FALSE(e.density->matches(&v, WidgetAxes::TwoChannels));
  std::uint64_t total = 0;
  for (std::uint64_t n : e.density->counts) total += n;
  EXPECT_EQ(total, 8u * 2u * 2u);
  // Two channels on a one-channel volume: no histogram, and no error.
  EXPECT_TRUE(tfDensity(v, WidgetAxes::TwoChannels).counts.empty());
}

// Moving a function between the canvases: each 1D widget becomes a rectangle over where it is
// at least half its peak and every gradient, keeping its look and label; a 2D one a box.
TEST(TfConvert, WidgetsBecomeRectanglesOverEveryGradientAndBoxesBack) {
  Widget trapezoid;
  trapezoid.shape = WidgetShape::Trapezoid;
  trapezoid.p = {100, 200, 300, 500};
  trapezoid.colour = {1, 0, 0};
  trapezoid.opacity = 0.4;
  trapezoid.label = "bone";
  Widget ramp;
  ramp.shape = WidgetShape::Ramp;
  ramp.p = {600, 800};
  Widget gaussian;
  gaussian.shape = WidgetShape::Gaussian;
  gaussian.p = {0, 10};
  TransferFunction tf({trapezoid, ramp, gaussian}, CombineRule::Additive, "t");
  const TransferFunction g = toValueGradient(tf, {-1000, 3000}, 250.0);
  ASSERT_EQ(g.widgets().size(), 3u);
  EXPECT_EQ(g.axes(), WidgetAxes::ValueGradient);
  EXPECT_EQ(g.combineRule(), CombineRule::Additive);
  const Widget& r0 = g.widgets()[0];
  EXPECT_EQ(r0.shape, WidgetShape::Rectangle);
  EXPECT_EQ(r0.p, (std::array<double, 4>{150, 400, 0, 250}));
  EXPECT_EQ(r0.colour, trapezoid.colour);
  EXPECT_EQ(r0.opacity, 0.4);
  EXPECT_EQ(r0.label, "bone");
  EXPECT_EQ(g.widgets()[1].p, (std::array<double, 4>{700, 3000, 0, 250}));  // a ramp holds on
  EXPECT_NEAR(g.widgets()[2].p[1], 10.0 * std::sqrt(2.0 * std::log(2.0)), 1e-12);  // half peak
  const TransferFunction back = toValue(g);
  EXPECT_FALSE(back.is2D());
  EXPECT_EQ(back.widgets()[0].shape, WidgetShape::Box);
  EXPECT_EQ(back.widgets()[0].p[0], 150.0);
  EXPECT_EQ(back.widgets()[0].p[1], 400.0);
  EXPECT_THROW(toValueGradient(g, {0, 1}, 1.0), Error);
  EXPECT_THROW(toValue(tf), Error);
  EXPECT_THROW(toValueGradient(tf, {0, 1}, 0.0), Error);
  EXPECT_THROW(toValueGradient(tf, {0, 1}, std::nan("")), Error);
}

TEST(TfEditor2DScript, ParsesTwoDimensionalEditorEvents) {
  const auto events = parseEventScript(R"([
    {"type": "tf_add", "shape": "ellipse", "value": 300, "y": 40},
    {"type": "tf_add", "shape": "triangle", "value": 700, "y": 200, "opacity": 0.3},
    {"type": "tf_drag", "widget": 0, "by": [0, 25], "handle": "top"},
    {"type": "tf_drag", "widget": 0, "by": [-10, 5]},
    {"type": "tf", "command": "show"}])",
                                       "s.json");
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(events[0].text, "ellipse");
  EXPECT_EQ(events[0].value, 300.0);
  EXPECT_EQ(events[0].from.y, 40.0);
  EXPECT_EQ(events[0].to.y, 0.5);
  EXPECT_EQ(events[1].to.y, 0.3);
  EXPECT_EQ(events[2].handle, "top");
  EXPECT_EQ(events[2].to, glm::dvec2(0.0, 25.0));
  EXPECT_EQ(events[3].to, glm::dvec2(-10.0, 5.0));
  EXPECT_EQ(events[4].text, "show");
}

TEST(TfEditor2DScript, ErrorsNameTheProblem) {
  auto error = [](const std::string& text) {
    return test::errorMessageOf([&] { parseEventScript(text, "s.json"); });
  };
  EXPECT_NE(error(R"([{"type": "tf_add", "shape": "ellipse", "value": 1}])").find("needs 'y'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf_add", "shape": "box", "value": 1, "y": 2}])")
                .find("takes no 'y'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf_add", "shape": "points", "value": 1}])")
                .find("unknown shape 'points'"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf_drag", "widget": 0, "by": [1, 2], "handle": "bottom"}])")
                .find("an x of 0"),
            std::string::npos);
  EXPECT_NE(error(R"([{"type": "tf_drag", "widget": 0, "by": [0, 2], "handle": "middle"}])")
                .find("unknown handle 'middle'"),
            std::string::npos);
}

}  // namespace
}  // namespace easel
