#pragma once
// What the transfer-function editor's 1D and 2D canvases (tf_editor_panel.cpp, tf_canvas_2d.cpp)
// both draw and do: a widget's colour at an opacity as ImGui's packed colour, and an edit that
// leaves the function as it was when it would not validate.
#include <imgui.h>

#include <algorithm>
#include <glm/vec3.hpp>

#include "app/viewer/tf_editor_panel.h"
#include "data/error.h"

namespace easel {

inline ImU32 colourOf(const glm::dvec3& c, double alpha) {
  return IM_COL32(int(std::clamp(c.r, 0.0, 1.0) * 255.0), int(std::clamp(c.g, 0.0, 1.0) * 255.0),
                  int(std::clamp(c.b, 0.0, 1.0) * 255.0), int(std::clamp(alpha, 0.0, 1.0) * 255.0));
}

// Runs an edit; an Error (a function that would not validate) is reported in `r` instead.
template <class F>
void attempt(F&& edit, TfEditorSectionResult& r) {
  try {
    edit();
  } catch (const Error& e) {
    r.error = e.what();
  }
}

}  // namespace easel
