#pragma once
// The panel's scene section (issue 9 part 4) for fused and hybrid scenes: one row per volume
// (visibility, weight, the function the editor edits, translation and rotation) and per mesh
// (visibility, colour, opacity, translation and rotation), over app/viewer/scene_edits.h.
#include "app/viewer/scene_edits.h"

namespace easel {

struct SceneControls {
  SceneEdits* edits = nullptr;
  int editedVolume = -1;  // the volume whose function the editor shows (index in volumes())
  bool open = false;      // open the collapsed section (scripts)
};

struct SceneSectionResult {
  bool changed = false;  // an edit: apply it and redraw
  bool active = false;   // a slider is being dragged: draw coarse
  int editVolume = -1;   // >= 0: the editor should show this volume's function
};

SceneSectionResult drawSceneSection(SceneControls& controls);

}  // namespace easel
