#pragma once
#include <glm/vec4.hpp>

namespace easel {

// One node of a piecewise-linear transfer function over the physical value (HU for CT).
struct ControlPoint {
  double value;      // physical value
  glm::dvec4 rgba;   // colour in [0,1], opacity in [0,1]
};

}  // namespace easel
