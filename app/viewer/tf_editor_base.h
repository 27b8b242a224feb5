#pragma once
// What the 1D and 2D transfer-function editors (tf_editor.h, tf_editor_2d.h) share, GL- and
// ImGui-free: the function being edited; the edits that do not depend on the canvas (colour,
// opacity, label, delete, presets, files); a bounded undo/redo of snapshots (a drag is one
// step, however many moves it has); the revision whoever draws rebakes on; and whether the
// function differs from what was last saved or loaded. Each editor adds its canvas: where new
// widgets go, how a widget moves and resizes, and hit testing.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "tf/transfer_function.h"

namespace easel {

// A widget's handles on the canvas. 1D widgets have a body and left/right edges, and a points
// widget its control points too; 2D widgets a top and a bottom edge as well.
enum class TfHandle { None, Body, LeftEdge, RightEdge, TopEdge, BottomEdge, Point };

struct TfHit {
  int widget = -1;  // -1: empty canvas
  TfHandle handle = TfHandle::None;
  int point = -1;  // Point: the index of the opacity point
  friend bool operator==(const TfHit&, const TfHit&) = default;
};

class TfEditorBase {
 public:
  static constexpr std::size_t kDefaultUndoDepth = 64;
  virtual ~TfEditorBase() = default;

  const TransferFunction& tf() const { return tf_; }
  // Increments on every change of tf(): whoever draws from it rebakes when it moved.
  std::uint64_t revision() const { return revision_; }
  // tf() differs from the function last saved or loaded (or given to the constructor).
  bool dirty() const { return !(tf_ == saved_); }
  const std::string& lastFile() const { return lastFile_; }

  // Moves widget i by (dx, dy) in canvas units: 1D (value, peak opacity), 2D (x, y).
  virtual void move(int i, double dx, double dy) = 0;
  // Moves edge `handle` of widget i by d along its axis (x for left/right, y for top/bottom);
  // Error for a handle the widget does not have. The widget keeps a positive extent.
  virtual void resize(int i, TfHandle handle, double d) = 0;

  void remove(int i);
  void setColour(int i, const glm::dvec3& rgb);
  void setOpacity(int i, double opacity);
  // A vocabulary label is stored in its canonical form (tf/labels.h), free text as typed.
  void setLabel(int i, const std::string& label);
  // The function's spatial conditions (validated; their labels are checked when the frame is
  // rebuilt from the function) and how overlapping widgets combine: one undo step each.
  void setConditions(SpatialConditions conditions);
  void setCombineRule(CombineRule rule);
  // Replaces the function with a preset (tf/presets.h); Error for unknown names or presets this
  // editor cannot edit (canEdit).
  void applyPreset(const std::string& name);
  // Replaces the function with the file's (an undoable edit; the file becomes the clean state).
  // Throws (InputError, JsonError, Error) and changes nothing when it cannot be read or edited.
  void load(const std::filesystem::path& path);
  // Writes the function atomically (tf/tf_file.h); on success it is the clean state. Throws
  // and leaves dirty() as it was when the file cannot be written.
  void save(const std::filesystem::path& path);
  // The function is what no file holds (it was converted for another canvas): dirty until saved.
  void markUnsaved() { saved_ = TransferFunction{}; }
  // Whether this editor's canvas can show `tf` (1D against 2D, and which 2D axes).
  bool canEdit(const TransferFunction& tf) const { return whyNot(tf).empty(); }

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

 protected:
  TfEditorBase(TransferFunction tf, std::size_t undoDepth);
  // Why `tf` cannot be edited here ("" when it can), completing "<what> <reason>".
  virtual std::string whyNot(const TransferFunction& tf) const = 0;
  void checkIndex(int i) const;
  // Validates and installs widgets (one undo step unless a drag has one); the previous
  // function stays on error.
  void commit(std::vector<Widget> widgets);
  void replace(TransferFunction tf);
  // A new widget's colour (after its index) and stacking order (on top).
  glm::dvec3 newColour() const;
  int newZ() const;
  // Adds `w` on top with the next colour and `opacity` (clamped to [0, 1]); returns its index.
  int appendWidget(Widget w, double opacity);
  // Widget indices, topmost first (higher z, then later in the list): the order hits test in.
  std::vector<int> topmostFirst() const;

 private:
  // Records the state before an edit (unless a drag already has) and clears redo.
  void snapshot();

  TransferFunction tf_, saved_;
  std::size_t depth_;
  std::deque<TransferFunction> undo_, redo_;
  bool dragging_ = false, dragRecorded_ = false;
  std::uint64_t revision_ = 0;
  std::string lastFile_;
};

}  // namespace easel
