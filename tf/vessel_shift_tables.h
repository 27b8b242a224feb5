#pragma once
// Table evaluation of a function whose vessel widget reads a locally shifted value
// (classify/vessel_shift.h, docs/vessels.md): the sums of tf/condition_tables.h in two groups,
// the other widgets (group 0) read at the value v and the vessel widget (group 1) at
// v + k s(x), then combined by the function's rule. That is the analytic per-widget evaluation
// with the vessel widget moved by -k s(x), up to the tables' interpolation; at k s(x) = 0 it is
// the plain function. The GPU (shaders/tf/shift_tables.glsl) reads the same float entries.
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>

#include "tf/condition_tables.h"
#include "tf/transfer_function.h"

namespace easel {

struct ShiftTables {
  ConditionTables groups;  // 2 groups: the other widgets, the vessel widget

  // Colour (not premultiplied) and opacity; `vesselColour` (may be null) replaces the vessel
  // widget's colour (colour coding by shift).
  glm::dvec4 sample(double value, double shifted, CombineRule rule,
                    const glm::dvec3* vesselColour = nullptr) const;
  // An upper bound of sample() for values in [a, b] and shifts k s in [shiftLo, shiftHi].
  double maxOpacity(double a, double b, double shiftLo, double shiftHi, CombineRule rule) const;
};

// The index of the one enabled, visual, 1D widget labelled `label`. Throws easel::Error naming
// `where` when there is none (listing the labels there are), several, or it is 2D.
int vesselWidgetIndex(const TransferFunction& tf, const std::string& label,
                      const std::string& where);
// Over [lo, hi], n >= 2 entries per row.
ShiftTables bakeShiftTables(const TransferFunction& tf, int vesselWidget, double lo, double hi,
                            int n);
// Colour coding of the local shift: blue at -range, yellow at 0, red at +range (clamped).
glm::dvec3 shiftColour(double shift, double range);

}  // namespace easel
