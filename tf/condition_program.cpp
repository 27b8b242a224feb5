#include "tf/condition_program.h"

#include <algorithm>
#include <glm/geometric.hpp>

#include "tf/labels.h"

namespace easel {

ConditionProgram ConditionProgram::compile(const SpatialConditions& c) {
  ConditionProgram p;
  p.materials = c.materials();
  p.conjunction = c.conjunction;
  p.mode = c.mode;
  p.minOpacity = c.minOpacity;
  for (const SpatialRule& rule : c.rules) {
    p.subjects.push_back(rule.subject);
    p.rules.push_back({int(p.clauses.size()), int(rule.clauses.size())});
    for (const ConditionClause& clause : rule.clauses) {
      p.clauses.push_back({int(p.terms.size()), int(clause.terms.size())});
      for (const ConditionTerm& t : clause.terms) {
        ConditionTermCode code;
        code.channel = int(std::lower_bound(p.materials.begin(), p.materials.end(), t.material) -
                           p.materials.begin());
        code.negated = t.negated;
        code.lo = std::clamp(t.threshold - 0.5 * c.rampWidth, 0.0, 1.0);
        code.hi = std::clamp(t.threshold + 0.5 * c.rampWidth, 0.0, 1.0);
        p.terms.push_back(code);
      }
    }
  }
  return p;
}

double conditionRamp(double v, double lo, double hi) {
  // Zero width: a step, strict like the '>' it is written with ("> 0" needs some presence).
  if (!(hi > lo)) return v > lo ? 1.0 : 0.0;
  if (!(v > lo)) return 0.0;  // also NaN: an unknown presence satisfies nothing
  const double x = std::min(1.0, (v - lo) / (hi - lo));
  return x * x * (3.0 - 2.0 * x);
}

void ConditionProgram::factors(const double* nmd, double* out) const {
  factorBounds(nmd, nmd, out);
}

void ConditionProgram::factorBounds(const double* nmdMin, const double* nmdMax, double* out) const {
  for (std::size_t r = 0; r < rules.size(); ++r) {
    double best = 0.0;
    for (int ci = rules[r].first; ci < rules[r].first + rules[r].count; ++ci) {
      const ConditionSpan& clause = clauses[std::size_t(ci)];
      double f = 1.0;
      for (int ti = clause.first; ti < clause.first + clause.count; ++ti) {
        const ConditionTermCode& t = terms[std::size_t(ti)];
        const double c = t.negated ? 1.0 - conditionRamp(nmdMin[t.channel], t.lo, t.hi)
                                   : conditionRamp(nmdMax[t.channel], t.lo, t.hi);
        f = conjunction == ConditionAnd::Min ? std::min(f, c) : f * c;
      }
      best = std::max(best, f);
    }
    out[r] = best;
  }
}

int ConditionProgram::ruleOf(const Widget& w) const {
  if (w.label.empty()) return -1;
  const std::string label = canonicalLabel(w.label);
  for (std::size_t r = 0; r < subjects.size(); ++r)
    if (subjects[r] == label) return int(r);
  return -1;
}

double opacityScale(const ConditionProgram& program, double c) {
  return program.mode == DeEmphasis::Saturation
             ? 1.0
             : program.minOpacity + (1.0 - program.minOpacity) * c;
}

void deEmphasise(const ConditionProgram& program, double c, glm::dvec3& rgb, double& alpha) {
  alpha *= opacityScale(program, c);
  if (program.mode != DeEmphasis::Opacity) rgb = desaturate(rgb, c);
}

double conditionedMaxOpacity(const TransferFunction& tf, const ConditionProgram& program,
                             const double* factorBounds, double x0, double x1) {
  double top = 0.0, sum = 0.0;
  for (const Widget& w : tf.widgets()) {
    double a = w.maxOpacity(x0, x1);
    if (!(a > 0.0)) continue;
    const int r = program.ruleOf(w);
    if (r >= 0) a *= opacityScale(program, factorBounds[r]);
    top = std::max(top, a);
    sum += a;
  }
  return tf.combineRule() == CombineRule::Additive ? std::min(1.0, sum) : top;
}

glm::dvec4 evaluateConditioned(const TransferFunction& tf, const ConditionProgram& program,
                               const double* ruleFactors, double x, double y) {
  ColourMixer mix(tf.combineRule());
  for (const Widget& w : tf.widgets()) {
    double a = w.opacityAt(x, y);
    if (!(a > 0.0)) continue;
    glm::dvec3 rgb = w.colourAt(x);
    const int r = program.ruleOf(w);
    if (r >= 0) deEmphasise(program, ruleFactors[r], rgb, a);
    mix.add(rgb, a);
  }
  return mix.result();
}

}  // namespace easel
