#pragma once
// The panel's A-buffer section for hybrid scenes (volumes + translucent meshes): the method and
// its arrays, what the last frame cost and dropped, the non-empty buckets with their programs,
// and the depth complexity histogram (log scale), which decides what ppAO and ppDP do.
#include "fusion/abuffer/abuffer_options.h"
#include "fusion/abuffer/abuffer_renderer.h"

namespace easel {

struct ABufferControls {
  ABufferOptions* options = nullptr;    // edited by the panel
  const ABufferStats* stats = nullptr;  // of the frame on screen
};

// Draws the section into the current ImGui window; true when an option changed (redraw).
bool drawABufferSection(ABufferControls& controls);

}  // namespace easel
