#pragma once
// The panel's clipping section (issue 9 part 2, docs/clipping.md): the crop box on or off, its
// faces per axis (also dragged by their handles in the view, app/viewer/crop_gizmo.h), and up
// to kMaxClipPlanes clip planes (point, normal, flip, remove). What it edits is the scene's
// full-quality settings, so a saved session carries the cut.
#include "data/camera.h"
#include "data/scene/clipping.h"
#include "data/volume.h"

namespace easel {

struct ClipControls {
  Clipping* clipping = nullptr;
  Bounds bounds;                // the scene's world bounds: a new box or plane starts from them
  bool* showHandles = nullptr;  // draw and grab the crop box's handles in the view
  bool open = false;            // open the collapsed section (scripts)
};

struct ClipSectionResult {
  bool changed = false;
  bool active = false;  // a control is being dragged: draw coarse
};

ClipSectionResult drawClipSection(ClipControls& controls);

// The crop box's edges and face handles over the frame (foreground draw list), as the camera
// sees them in a width x height window; `grabbed` (a CropFace, or -1) is drawn highlighted.
void drawCropBoxOverlay(const Camera& camera, int width, int height, const CropBox& box,
                        int grabbed);

}  // namespace easel
