#pragma once
// The panel's transfer-function editor section (issue 9 part 3) over app/viewer/tf_editor.h: a
// canvas with the volume's histogram behind (linear or log), the widgets drawn in their colour
// and opacity, dragged by their body to move and by their edges to resize; a right-click menu
// on a widget (label, colour, delete) and on the empty canvas (add a widget of a shape); a
// presets menu; Undo / Redo (Ctrl+Z / Ctrl+Y while the section's window has focus); saving and
// loading a TF file by typed path. And the "unsaved transfer-function changes" prompt.
#include <optional>
#include <string>

#include "app/viewer/tf_editor.h"
#include "data/volume.h"

namespace easel {

struct TfEditorControls {
  TfEditor* editor = nullptr;      // null: the section says why (unavailable)
  const Volume* volume = nullptr;  // its histogram is drawn behind the canvas
  std::string unavailable;
};

// What the section keeps between frames.
struct TfEditorPanelState {
  bool logScale = true;
  TfHit drag;                                 // the handle being dragged
  double dragValue = 0.0, dragOpacity = 0.0;  // the pointer's last canvas position
  int menuWidget = -1;                        // the widget the context menu is for
  double menuValue = 0.0;                     // where the empty-canvas menu was opened
  std::string labelText, path = "easel-tf.json", promptPath;
};

struct TfEditorSectionResult {
  bool active = false;  // a widget is being dragged: the frame draws coarse
  std::string error;    // a TF file that could not be saved or loaded
};

// Draws the section into the current ImGui window. Edits go to controls.editor directly (the
// window rebakes when its revision moves).
TfEditorSectionResult drawTfEditorSection(TfEditorControls& controls, TfEditorPanelState& state);

// The modal "Unsaved transfer-function changes" while `what` ("opening X", "closing the
// window") is non-empty: the button chosen ("save", with `savePath`, "discard", "cancel"), or
// nothing yet.
std::optional<std::string> drawUnsavedPrompt(const std::string& what, TfEditorPanelState& state,
                                             std::string* savePath);

}  // namespace easel
