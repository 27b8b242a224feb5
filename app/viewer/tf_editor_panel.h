#pragma once
// The panel's transfer-function editor section (issue 9 part 3) over app/viewer/tf_editor.h
// (1D) or tf_editor_2d.h (2D, its canvas in tf_canvas_2d.h): a canvas with the volume's
// histogram behind (linear or log; 2D: the joint histogram as a density image), the widgets
// drawn in their colour and opacity, dragged by their body to move and by their edges to
// resize, a points widget's control points drawn as squares and dragged one by one; a
// right-click menu on a widget (label, colour, opacity, delete; on a points widget's curve "add
// point here", on its point the point's colour and "delete point") and on the empty canvas (add
// a widget of a shape); the combine rule; a presets menu (the presets the editor can edit); Undo /
// Redo (Ctrl+Z / Ctrl+Y while the section's window has focus); saving and loading a TF file
// through the file dialogs (app/viewer/file_dialog.h). And the "unsaved
// transfer-function changes" prompt.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/file_dialog.h"
#include "app/viewer/tf_density.h"
#include "app/viewer/tf_editor_base.h"
#include "data/histogram.h"
#include "data/volume.h"

namespace easel {

struct TfEditorControls {
  TfEditorBase* editor = nullptr;  // TfEditor or TfEditor2D; null: the section says why
  const Volume* volume = nullptr;  // its histogram is drawn behind the canvas
  std::string unavailable;
  const TfDensityImage* density = nullptr;  // the 2D histogram derived with the scene, if any
  bool canSwitchCanvas = false;  // the window can move the function between 1D and 2D
};

// What the section keeps between frames.
struct TfEditorPanelState {
  bool logScale = true;
  bool openRequested = false;  // open the collapsed section on the next frame (scripts)
  TfHit drag;                  // the handle being dragged
  // The pointer's last canvas position (1D: value and opacity; 2D: x and y).
  double dragValue = 0.0, dragOpacity = 0.0;
  // A control point's offset from the pointer when grabbed, so it follows the pointer
  // (clamped where it cannot) rather than accumulating clamped steps.
  double grabValue = 0.0, grabOpacity = 0.0;
  int menuWidget = -1;                       // the widget the context menu is for
  int menuPoint = -1;                        // and the control point (points widgets)
  double menuValue = 0.0, menuY = 0.0;       // where the empty-canvas menu was opened
  // path: where Save TF / Load TF open (the last file saved or loaded), also typed.
  std::string labelText, path = "easel-tf.json", promptPath;
  FileDialog saveDialog{FileDialogMode::Save, "Save TF", ".json"};
  FileDialog loadDialog{FileDialogMode::Load, "Load TF", ".json"};
  FileDialog promptDialog{FileDialogMode::Save, "Save TF", ".json"};  // the unsaved prompt's
  TfDensityImage density;
};

struct TfEditorSectionResult {
  bool active = false;  // a widget is being dragged: the frame draws coarse
  std::string error;    // a TF file that could not be saved or loaded
  std::optional<WidgetAxes> canvas;  // the 1D / value x gradient canvas asked for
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
