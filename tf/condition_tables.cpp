#include "tf/condition_tables.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>

#include "data/error.h"

namespace easel {

ConditionTables bakeWidgetGroups(const TransferFunction& tf,
                                 const std::function<int(const Widget&)>& groupOf, int groups,
                                 double lo, double hi, int n) {
  if (n < 2) throw Error("a grouped transfer-function table needs at least 2 entries");
  ConditionTables t;
  t.lo = lo;
  t.hi = hi > lo ? hi : lo + 1.0;
  t.n = n;
  t.groups = groups;
  t.rgba.assign(std::size_t(2 * t.groups) * std::size_t(n), glm::vec4(0.0f));
  for (int e = 0; e < n; ++e) {
    const double v = t.lo + (t.hi - t.lo) * e / (n - 1);
    for (const Widget& w : tf.widgets()) {
      const double a = w.opacityAt(v);
      if (!(a > 0.0)) continue;
      const int g = groupOf(w);
      glm::vec4& ws = t.rgba[std::size_t(2 * g) * std::size_t(n) + std::size_t(e)];
      glm::vec4& top = t.rgba[std::size_t(2 * g + 1) * std::size_t(n) + std::size_t(e)];
      ws += glm::vec4(glm::vec3(w.colourAt(v) * a), float(a));
      top.x = std::max(top.x, float(a));
    }
  }
  return t;
}

ConditionTables bakeConditionTables(const TransferFunction& tf, const ConditionProgram& program,
                                    double lo, double hi, int n) {
  return bakeWidgetGroups(
      tf, [&](const Widget& w) { return program.ruleOf(w) + 1; }, 1 + int(program.rules.size()),
      lo, hi, n);
}

glm::dvec4 ConditionTables::sample(double value, const ConditionProgram& program,
                                   const double* ruleFactors, CombineRule rule) const {
  const auto [i, f] = tableCoordinate(value, lo, hi, n);
  glm::dvec3 w(0.0);
  double s = 0.0, top = 0.0;
  for (int g = 0; g < groups; ++g) {
    const std::size_t row = std::size_t(2 * g) * std::size_t(n) + std::size_t(i);
    const std::size_t topRow = row + std::size_t(n);
    glm::dvec4 ws = glm::mix(glm::dvec4(rgba[row]), glm::dvec4(rgba[row + 1]), f);
    double t = glm::mix(double(rgba[topRow].x), double(rgba[topRow + 1].x), f);
    if (g > 0) {
      const double c = ruleFactors[g - 1];
      const double m = opacityScale(program, c);
      ws *= m;
      t *= m;
      if (program.mode != DeEmphasis::Opacity)
        ws = glm::dvec4(desaturate(glm::dvec3(ws), c), ws.a);
    }
    w += glm::dvec3(ws);
    s += ws.a;
    top = std::max(top, t);
  }
  if (!(s > 0.0)) return glm::dvec4(0.0);
  return glm::dvec4(w / s, rule == CombineRule::Additive ? std::min(1.0, s) : top);
}

double ConditionTables::maxOpacity(double a, double b, const ConditionProgram& program,
                                   const double* factorBounds, CombineRule rule) const {
  const int i0 = tableCoordinate(a, lo, hi, n).i, i1 = tableCoordinate(b, lo, hi, n).i;
  double top = 0.0, sum = 0.0;
  for (int g = 0; g < groups; ++g) {
    const std::size_t row = std::size_t(2 * g) * std::size_t(n);
    double s = 0.0, t = 0.0;
    for (int e = i0; e <= i1 + 1; ++e) {
      s = std::max(s, double(rgba[row + std::size_t(e)].a));
      t = std::max(t, double(rgba[row + std::size_t(n) + std::size_t(e)].x));
    }
    const double m = g > 0 ? opacityScale(program, factorBounds[g - 1]) : 1.0;
    top = std::max(top, t * m);
    sum += s * m;
  }
  return rule == CombineRule::Additive ? std::min(1.0, sum) : top;
}

glm::dvec2 ConditionTables::conditionedSpan() const {
  int first = n, last = -1;
  for (int g = 1; g < groups; ++g)
    for (int e = 0; e < n; ++e) {
      const glm::vec4& ws = rgba[std::size_t(2 * g) * std::size_t(n) + std::size_t(e)];
      const float top = rgba[std::size_t(2 * g + 1) * std::size_t(n) + std::size_t(e)].x;
      if (ws.a > 0.0f || top > 0.0f) {
        first = std::min(first, e);
        last = std::max(last, e);
      }
    }
  if (last < 0) return {1.0, 0.0};
  const double inf = std::numeric_limits<double>::infinity();
  const double step = (hi - lo) / (n - 1);
  // A value between a zero entry and a non-zero one reads a mix of both.
  return {first == 0 ? -inf : lo + (first - 1) * step,
          last == n - 1 ? inf : lo + (last + 1) * step};
}

}  // namespace easel
