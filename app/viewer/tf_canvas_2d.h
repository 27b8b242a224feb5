#pragma once
// The transfer-function section's 2D canvas (over app/viewer/tf_editor_2d.h): the joint
// histogram behind as a density image (value x gradient magnitude, or channel a x channel b;
// linear or log), the widgets as outlines filled with their colour at their opacity, dragged
// by their body to move and by their edges to resize; right-click a widget for its menu,
// the empty canvas to add an ellipse, rectangle or triangle there.
#include "app/viewer/tf_editor_2d.h"
#include "app/viewer/tf_editor_panel.h"

namespace easel {

// Draws the canvas into the current ImGui window; edits go to `ed`.
void drawTfCanvas2D(TfEditor2D& ed, const Volume* volume, const TfDensityImage* derived,
                    TfEditorPanelState& state,
                    TfEditorSectionResult& result);

}  // namespace easel
