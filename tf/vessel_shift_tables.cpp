#include "tf/vessel_shift_tables.h"

#include <algorithm>
#include <glm/common.hpp>

#include "data/error.h"

namespace easel {

namespace {
const glm::dvec3 kNegative{0.2, 0.45, 1.0}, kZero{1.0, 0.85, 0.2}, kPositive{0.9, 0.1, 0.1};

glm::dvec4 row(const ConditionTables& t, int r, TableCoordinate c) {
  const std::size_t base = std::size_t(r) * std::size_t(t.n) + std::size_t(c.i);
  return glm::mix(glm::dvec4(t.rgba[base]), glm::dvec4(t.rgba[base + 1]), c.f);
}

// The largest entry of row r over the table entries [a, b] can read (interpolation included).
double rowMax(const ConditionTables& t, int r, double a, double b, int channel) {
  const int i0 = tableCoordinate(a, t.lo, t.hi, t.n).i, i1 = tableCoordinate(b, t.lo, t.hi, t.n).i;
  double m = 0.0;
  for (int e = i0; e <= i1 + 1; ++e)
    m = std::max(m, double(t.rgba[std::size_t(r) * std::size_t(t.n) + std::size_t(e)][channel]));
  return m;
}
}  // namespace

glm::dvec4 ShiftTables::sample(double value, double shifted, CombineRule rule,
                               const glm::dvec3* vesselColour) const {
  const ConditionTables& t = groups;
  const TableCoordinate c0 = tableCoordinate(value, t.lo, t.hi, t.n);
  const TableCoordinate c1 = tableCoordinate(shifted, t.lo, t.hi, t.n);
  const glm::dvec4 base = row(t, 0, c0), vessel = row(t, 2, c1);
  const double top = std::max(row(t, 1, c0).x, row(t, 3, c1).x);
  const glm::dvec3 vesselRgb = vesselColour ? *vesselColour * vessel.a : glm::dvec3(vessel);
  const glm::dvec3 w = glm::dvec3(base) + vesselRgb;
  const double s = base.a + vessel.a;
  if (!(s > 0.0)) return glm::dvec4(0.0);
  return glm::dvec4(w / s, rule == CombineRule::Additive ? std::min(1.0, s) : top);
}

double ShiftTables::maxOpacity(double a, double b, double shiftLo, double shiftHi,
                               CombineRule rule) const {
  const double s0 = rowMax(groups, 0, a, b, 3), t0 = rowMax(groups, 1, a, b, 0);
  const double s1 = rowMax(groups, 2, a + shiftLo, b + shiftHi, 3);
  const double t1 = rowMax(groups, 3, a + shiftLo, b + shiftHi, 0);
  return rule == CombineRule::Additive ? std::min(1.0, s0 + s1) : std::max(t0, t1);
}

int vesselWidgetIndex(const TransferFunction& tf, const std::string& label,
                      const std::string& where) {
  int found = -1;
  const auto& ws = tf.widgets();
  for (std::size_t i = 0; i < ws.size(); ++i) {
    const Widget& w = ws[i];
    if (w.label != label || !w.enabled || w.role != WidgetRole::Visual) continue;
    if (found >= 0)
      throw Error(where + ": several drawn widgets are labelled '" + label +
                  "'; vessel shifts move one vessel widget: label only that one");
    if (w.is2D())
      throw Error(where + ": the vessel widget '" + label +
                  "' is 2D; vessel shifts move a 1D widget along the value axis");
    found = int(i);
  }
  if (found < 0) {
    std::string known;
    for (const std::string& l : tf.labels()) known += (known.empty() ? "" : ", ") + l;
    throw Error(where + ": the transfer function has no drawn widget labelled '" + label +
                "' to shift (labels: " + (known.empty() ? "none" : known) + ")");
  }
  return found;
}

ShiftTables bakeShiftTables(const TransferFunction& tf, int vesselWidget, double lo, double hi,
                            int n) {
  const Widget* vessel = &tf.widgets().at(std::size_t(vesselWidget));
  return {bakeWidgetGroups(
      tf, [&](const Widget& w) { return &w == vessel ? 1 : 0; }, 2, lo, hi, n)};
}

glm::dvec3 shiftColour(double shift, double range) {
  const double u = std::clamp(shift / range, -1.0, 1.0);
  return u < 0.0 ? glm::mix(kZero, kNegative, -u) : glm::mix(kZero, kPositive, u);
}

}  // namespace easel
