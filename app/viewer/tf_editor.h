#pragma once
// The 1D transfer-function editor's model (issue 9 part 3), GL- and ImGui-free: the operations
// the panel's canvas performs on the widgets of a 1D function (widgets over the value) and hit
// testing in canvas coordinates (value range x opacity [0, 1]); undo/redo, files, presets and
// the dirty flag are TfEditorBase's. TfEditor2D (tf_editor_2d.h), the 2D editor, derives from
// it so that whoever holds "the editor" holds either (its 1D canvas operations are hidden by
// the 2D ones).
//
// A widget's handles: its body (anywhere under its curve, or its centre at its peak opacity),
// dragged to move it in value and opacity, and its left and right edges, dragged to resize it.
// The edges are the trapezoid's x0/x3, the ramp's and box's lo/hi, the gaussian's centre
// -+ 2 sigma and the outer control points of a points widget.
//
// A points widget (imported and legacy piecewise-linear functions) is drawn at the opacity it
// contributes (its opacity times its points', not normalised to its peak as shapeAt is), so
// its opacity points sit on its curve, and each is a handle: moved, added and removed one by
// one. Its colour points are left where they are by those edits (colour interpolates on its
// own); setPointColour recolours the one nearest an opacity point.
#include <glm/vec2.hpp>

#include "app/viewer/tf_editor_base.h"

namespace easel {

// A canvas axis with a width: `r` itself, or for a constant volume (or no finite range) a unit
// range around its value.
glm::dvec2 usableRange(glm::dvec2 r);

class TfEditor : public TfEditorBase {
 public:
  // `valueRange`: the canvas' value axis (the volume's values). Throws easel::Error for a 2D
  // function or an empty range.
  TfEditor(TransferFunction tf, glm::dvec2 valueRange, std::size_t undoDepth = kDefaultUndoDepth);

  const glm::dvec2& valueRange() const { return range_; }

  // A widget of `shape` (a 1D shape) centred at `value`, a tenth of the value range wide, of
  // opacity `opacity`, coloured after its index; returns its index. Error for 2D shapes.
  int addWidget(WidgetShape shape, double value, double opacity = 0.5);
  // Moves widget i by dValue along the value axis and its peak opacity by dOpacity (clamped to
  // [0, 1]).
  void move(int i, double dValue, double dOpacity) override;
  // Moves edge `handle` (LeftEdge or RightEdge) of widget i by dValue; the widget keeps a width
  // of at least a thousandth of the value range.
  void resize(int i, TfHandle handle, double dValue) override;

  // Control points of a points widget i (Error for another shape or a point it does not
  // have). movePoint moves opacity point k by dValue, kept between its neighbours' values (so
  // values never decrease), and its own opacity (as stored, before the widget's opacity scales
  // it) by dOpacity, clamped to [0, 1]. addPoint inserts a point at `value` on the curve as it
  // is there (so the function does not change until it is moved), after any at the same value;
  // returns its index. removePoint refuses to leave fewer than 2 points. setPointColour sets the
  // colour of the colour point nearest opacity point k in value; a widget of one colour first
  // gets a colour point of that colour at each opacity point. One undo step each (a drag of
  // movePoint one step between beginDrag and endDrag).
  void movePoint(int i, int k, double dValue, double dOpacity);
  int addPoint(int i, double value);
  void removePoint(int i, int k);
  void setPointColour(int i, int k, const glm::dvec3& rgb);
  // The colour setPointColour(i, k, ...) replaces.
  glm::dvec3 pointColour(int i, int k) const;
  // Where widget i's curve is on the canvas at `value` (its opacity there, enabled or not),
  // and opacity point k of a points widget.
  double curveAt(int i, double value) const;
  glm::dvec2 pointAt(int i, int k) const;

  // The topmost widget handle at canvas point (value, opacity), within the tolerances (canvas
  // units, e.g. a few pixels' worth): a points widget's control points first, then edges, then
  // the body.
  TfHit hit(double value, double opacity, double valueTolerance, double opacityTolerance) const;
  // The widget's left and right edge values and centre.
  glm::dvec2 edges(int i) const;
  double centre(int i) const;

 protected:
  // TfEditor2D's: `valueRange` is its canvas' x axis, and the function is not checked for 1D.
  struct Canvas2D {};
  TfEditor(TransferFunction tf, glm::dvec2 valueRange, std::size_t undoDepth, Canvas2D);

 private:
  std::string whyNot(const TransferFunction& tf) const override;
  double minWidth() const { return 1e-3 * (range_.y - range_.x); }
  // Widget i, checked to be a points widget (with an opacity point k).
  const Widget& pointsWidget(int i) const;
  const Widget& pointsWidget(int i, int k) const;
  // The colour point of points widget i nearest its opacity point k; -1: it has none.
  int nearestColourPoint(int i, int k) const;

  glm::dvec2 range_;
};

}  // namespace easel
