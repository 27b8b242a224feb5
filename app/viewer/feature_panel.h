#pragma once
// The panel's section for the single-volume features a scene's function can use (issue 9 part
// 4): boundary-aware reconstruction (docs/boundary-aware.md: on or off, the wide kernel, its
// sigma and footprint, the solid and validity bands) and spatial conditions
// (docs/spatial-conditions.md: the rules as text, the de-emphasis mode, the floor opacity, the
// ramp width and the AND form).
#include <optional>
#include <string>

#include "data/scene/scene.h"
#include "tf/transfer_function.h"

namespace easel {

struct FeatureControls {
  RenderSettings* settings = nullptr;          // the scene's full-quality settings
  const TransferFunction* function = nullptr;  // what the rules are parsed against
  bool open = false;                           // open the collapsed section (scripts)
};

struct FeaturePanelState {
  std::string rules;        // the rules being edited, as text
  SpatialConditions draft;  // and the other settings
  SpatialConditions from;   // the function's conditions the draft was last filled from
};

struct FeatureSectionResult {
  bool changed = false;                // a reconstruction setting changed: redraw
  bool reconstructionChanged = false;  // standard <-> boundary-aware: recompute the features
  bool active = false;                 // a slider is being dragged
  std::optional<SpatialConditions> conditions;  // Apply: the function's new conditions
  std::string error;                            // rules that do not parse
};

FeatureSectionResult drawFeatureSection(FeatureControls& controls, FeaturePanelState& state);

}  // namespace easel
