#pragma once
// The 2D transfer-function editor's model, GL- and ImGui-free: the operations the panel's 2D
// canvas performs on the widgets of a function over (value, gradient magnitude) or over two
// channels, and hit testing in canvas coordinates; undo/redo, files, presets and the dirty flag
// are TfEditorBase's. A 2D widget's opacity is its peak, set by setOpacity (no canvas axis).
//
// Handles: the body (inside the shape, or at its centre) moves the widget in x and y; the left
// and right edges change its x extent, the top and bottom its y extent: an ellipse's radii rx
// and ry about its centre, a rectangle's sides, a triangle's half-width (about its axis) and
// its top y1 and cut y0 (the triangle is Kniss's arch, apex at y = 0: below y = 0 it is empty,
// so its bottom edge is at max(y0, 0)).
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "app/viewer/tf_editor.h"
#include "data/volume.h"

namespace easel {

// The canvas of a 2D function: x over the value (or channel a), y over gradient magnitude
// from 0 to the volume's largest (or channel b).
struct TfCanvas2D {
  WidgetAxes axes = WidgetAxes::ValueGradient;
  glm::dvec2 x{0.0, 1.0}, y{0.0, 1.0};
};

// A TfEditor (so the window holds either kind as its editor) whose canvas operations are 2D:
// they hide TfEditor's 1D addWidget, hit, edges and centre, and valueRange() is the canvas' x.
// The canvas for `tf` (2D) over `v` (the volume the job draws: over two channels it holds
// just those two): x over channel 0's values; y from 0 to the largest gradient magnitude
// (data/value_gradient_histogram.h, a pass over the voxels) or over channel 1's values; each
// widened to the function's widgets, so that every one of them is on the canvas.
TfCanvas2D canvasFor(const Volume& v, const TransferFunction& tf);
// The same with the volume's largest gradient magnitude known (it is a pass over the volume).
TfCanvas2D canvasFor(const Volume& v, const TransferFunction& tf, double maxGradient);

class TfEditor2D : public TfEditor {
 public:
  // Throws easel::Error for a 1D function with widgets (an empty one is an empty 2D function),
  // a 2D one over other axes than the canvas', or canvas axes Value. An empty or non-finite
  // range becomes a unit one (a constant volume).
  TfEditor2D(TransferFunction tf, TfCanvas2D canvas, std::size_t undoDepth = kDefaultUndoDepth);

  const TfCanvas2D& canvas() const { return canvas_; }

  // A widget of `shape` (ellipse, rectangle, triangle) centred at (x, y), a tenth of each axis
  // wide and high (a triangle: its top edge that wide, from y - a twentieth to y + a
  // twentieth), coloured after its index; returns its index. Error for 1D shapes.
  int addWidget(WidgetShape shape, double x, double y, double opacity = 0.5);
  void move(int i, double dx, double dy) override;
  // Edges keep at least a thousandth of the canvas' axis between them.
  void resize(int i, TfHandle handle, double d) override;

  // The topmost handle at canvas point (x, y) within the tolerances (canvas units, a few
  // pixels' worth): the nearest edge of the topmost widget with one in reach, else the topmost
  // body.
  TfHit hit(double x, double y, double xTolerance, double yTolerance) const;
  // The widget's extent {x0, x1, y0, y1} (where its edges are) and its centre.
  glm::dvec4 bounds(int i) const;
  glm::dvec2 centre(int i) const;
  // The x extent {x0, x1} (bounds' first two).
  glm::dvec2 edges(int i) const;
  // Whether canvas point (x, y) lies inside widget i's shape (its outline included).
  bool inside(int i, double x, double y) const;

 private:
  std::string whyNot(const TransferFunction& tf) const override;
  // How far (x, y) is from edge `h` of widget i, in tolerances; > 1 is out of reach.
  double edgeDistance(int i, TfHandle h, double x, double y, double tx, double ty) const;
  double minWidth() const { return 1e-3 * (canvas_.x.y - canvas_.x.x); }
  double minHeight() const { return 1e-3 * (canvas_.y.y - canvas_.y.x); }

  TfCanvas2D canvas_;
};

}  // namespace easel
