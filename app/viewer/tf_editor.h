#pragma once
// The transfer-function editor's model (issue 9 part 3), GL- and ImGui-free: the function being
// edited, the operations the panel's canvas and menus perform on its widgets, hit testing in
// canvas coordinates (value range x opacity [0, 1]), a bounded undo/redo of snapshots (a drag
// is one step, however many moves it has), and whether it differs from what was last saved or
// loaded. Edits 1D functions (widgets over the value).
//
// A widget's handles: its body (anywhere under its curve, or its centre at its peak opacity),
// dragged to move it in value and opacity, and its left and right edges, dragged to resize it.
// The edges are the trapezoid's x0/x3, the ramp's and box's lo/hi, the gaussian's centre
// -+ 2 sigma and the outer control points of a points widget.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>

#include "tf/transfer_function.h"

namespace easel {

enum class TfHandle { None, Body, LeftEdge, RightEdge };

struct TfHit {
  int widget = -1;  // -1: empty canvas
  TfHandle handle = TfHandle::None;
  friend bool operator==(const TfHit&, const TfHit&) = default;
};

class TfEditor {
 public:
  static constexpr std::size_t kDefaultUndoDepth = 64;
  // `valueRange`: the canvas' value axis (the volume's values). Throws easel::Error for a 2D
  // function or an empty range.
  TfEditor(TransferFunction tf, glm::dvec2 valueRange, std::size_t undoDepth = kDefaultUndoDepth);

  const TransferFunction& tf() const { return tf_; }
  const glm::dvec2& valueRange() const { return range_; }
  // Increments on every change of tf(): whoever draws from it rebakes when it moved.
  std::uint64_t revision() const { return revision_; }
  // tf() differs from the function last saved or loaded (or given to the constructor).
  bool dirty() const { return !(tf_ == saved_); }
  const std::string& lastFile() const { return lastFile_; }

  // A widget of `shape` (a 1D shape) centred at `value`, a tenth of the value range wide, of
  // opacity `opacity`, coloured after its index; returns its index. Error for 2D shapes.
  int addWidget(WidgetShape shape, double value, double opacity = 0.5);
  // Moves widget i by dValue along the value axis and its peak opacity by dOpacity (clamped to
  // [0, 1]).
  void move(int i, double dValue, double dOpacity);
  // Moves edge `handle` (LeftEdge or RightEdge) of widget i by dValue; the widget keeps a width
  // of at least a thousandth of the value range.
  void resize(int i, TfHandle handle, double dValue);
  void remove(int i);
  void setColour(int i, const glm::dvec3& rgb);
  void setOpacity(int i, double opacity);
  // A vocabulary label is stored in its canonical form (tf/labels.h), free text as typed.
  void setLabel(int i, const std::string& label);
  // Replaces the function with a preset (tf/presets.h); Error for unknown names or 2D presets.
  void applyPreset(const std::string& name);
  // Replaces the function with the file's (an undoable edit; the file becomes the clean state).
  // Throws (InputError, JsonError, Error) and changes nothing when it cannot be read or is 2D.
  void load(const std::filesystem::path& path);
  // Writes the function atomically (tf/tf_file.h); on success it is the clean state. Throws
  // and leaves dirty() as it was when the file cannot be written.
  void save(const std::filesystem::path& path);

  // A drag (move/resize between begin and end) is one undo step. Edits outside a drag are one
  // step each.
  void beginDrag();
  void endDrag();
  bool dragging() const { return dragging_; }

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  bool undo();
  bool redo();
  std::size_t undoDepth() const { return undo_.size(); }

  // The topmost widget handle at canvas point (value, opacity), within the tolerances (canvas
  // units, e.g. a few pixels' worth): edges first, then the body.
  TfHit hit(double value, double opacity, double valueTolerance, double opacityTolerance) const;
  // The widget's left and right edge values and centre.
  glm::dvec2 edges(int i) const;
  double centre(int i) const;

 private:
  void checkIndex(int i) const;
  // Records the state before an edit (unless a drag already has) and clears redo.
  void snapshot();
  // Validates and installs widgets; the previous function stays on error.
  void commit(std::vector<Widget> widgets);
  void replace(TransferFunction tf);
  double minWidth() const { return 1e-3 * (range_.y - range_.x); }

  TransferFunction tf_, saved_;
  glm::dvec2 range_;
  std::size_t depth_;
  std::deque<TransferFunction> undo_, redo_;
  bool dragging_ = false, dragRecorded_ = false;
  std::uint64_t revision_ = 0;
  std::string lastFile_;
};

}  // namespace easel
