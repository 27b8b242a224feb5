#pragma once
// Table evaluation of a conditioned function: its widgets baked per group (group 0: the
// unconditioned widgets; group r + 1: the widgets of rule r's subject) as sums that stay
// linear in each widget's contribution, so that a rule's factor can be applied after the lookup:
//   W = sum_i a_i c_i (premultiplied colour), S = sum_i a_i, T = max_i a_i.
// Per sample: each group's W, S, T interpolated linearly, the conditioned groups de-emphasised
// (opacity: all three scaled by mix(minOpacity, 1, c); saturation: W towards its luminance,
// which is linear in W), then summed (T: max) and combined by the function's rule, colour W/S.
// That is the analytic per-widget evaluation up to the table's interpolation, at the cost of a
// few table reads instead of a loop over the widgets. The GPU (shaders/tf/group_tables.glsl)
// reads the same float entries.
#include <functional>
#include <vector>

#include <glm/vec4.hpp>

#include "tf/condition_program.h"
#include "tf/transfer_function.h"

namespace easel {

struct ConditionTables {
  double lo = 0.0, hi = 1.0;
  int n = 0;       // entries per row
  int groups = 0;  // 1 + number of rules
  // 2 * groups rows of n entries, row-major: row 2g = (W.rgb, S), row 2g + 1 = (T, 0, 0, 0).
  std::vector<glm::vec4> rgba;

  // Colour (not premultiplied) and opacity at `value` with these rule factors.
  glm::dvec4 sample(double value, const ConditionProgram& program, const double* ruleFactors,
                    CombineRule rule) const;
  // An upper bound of the opacity sample() can give for values in [a, b] (interpolation
  // included) when the factors are at most `factorBounds`: for empty-space skipping.
  double maxOpacity(double a, double b, const ConditionProgram& program, const double* factorBounds,
                    CombineRule rule) const;
  // The values outside which every conditioned group reads 0 (interpolation included; an end
  // entry that is not 0 holds beyond the table, giving -/+infinity): there the rules' factors
  // multiply nothing and need not be evaluated. Empty (x > y) when no conditioned widget shows.
  glm::dvec2 conditionedSpan() const;
};

// The same sums for any grouping of the widgets: widget w goes to group groupOf(w) in
// [0, groups). Over [lo, hi], n >= 2 entries per row.
ConditionTables bakeWidgetGroups(const TransferFunction& tf,
                                 const std::function<int(const Widget&)>& groupOf, int groups,
                                 double lo, double hi, int n);
// Over [lo, hi] (the function's table domain), n >= 2 entries per row.
ConditionTables bakeConditionTables(const TransferFunction& tf, const ConditionProgram& program,
                                    double lo, double hi, int n);

}  // namespace easel
