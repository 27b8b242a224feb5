#pragma once
// Spatial conditions flattened for evaluation per sample: the same arrays are uploaded to the
// GPU (shaders/classify/conditions.glsl) and evaluated here in double by the CPU reference, so
// both sides apply one set of formulas:
//   term    c_t = ramp(nmd[channel]) or 1 - ramp(...) when negated,
//           ramp(v) = smoothstep(lo, hi, v), lo/hi = threshold -/+ rampWidth / 2 clamped to [0, 1]
//           (a strict step, v > threshold, when they meet);
//   clause  min (or product) of its terms;
//   rule    max of its clauses;
//   widget  of the rule's subject label: de-emphasised by the rule's factor
//   (tf/spatial_conditions.h).
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "tf/spatial_conditions.h"
#include "tf/transfer_function.h"

namespace easel {

struct ConditionTermCode {
  int channel = 0;  // index into materials
  bool negated = false;
  double lo = 0.0, hi = 0.0;
};
struct ConditionSpan {
  int first = 0, count = 0;
};

struct ConditionProgram {
  std::vector<std::string> materials;  // NMD channel i holds materials[i]
  std::vector<std::string> subjects;   // rule r conditions the widgets labelled subjects[r]
  std::vector<ConditionTermCode> terms;
  std::vector<ConditionSpan> clauses;  // spans of terms
  std::vector<ConditionSpan> rules;    // spans of clauses
  ConditionAnd conjunction = ConditionAnd::Min;
  DeEmphasis mode = DeEmphasis::Opacity;
  double minOpacity = 0.0;

  static ConditionProgram compile(const SpatialConditions& conditions);
  bool empty() const { return rules.empty(); }
  // Each rule's factor from the NMD values of the materials (one per channel): out[r], r < rules.
  void factors(const double* nmd, double* out) const;
  // Upper bounds of each rule's factor where every NMD value lies in [nmdMin, nmdMax]: terms are
  // monotone in their material (negated ones the other way), min, product and max are monotone.
  void factorBounds(const double* nmdMin, const double* nmdMax, double* out) const;
  // The rule conditioning widget `w` (by canonical label), -1 for none.
  int ruleOf(const Widget& w) const;
};

double conditionRamp(double v, double lo, double hi);
// The two halves of the de-emphasis by the condition factor c in [0, 1]: the opacity scale,
// mix(minOpacity, 1, c) (1 in saturation mode), and desaturate (data/deemphasis.h; applied
// unless in opacity mode).
double opacityScale(const ConditionProgram& program, double c);
// The de-emphasis stage on one widget's contribution: both halves as the program's mode says.
void deEmphasise(const ConditionProgram& program, double c, glm::dvec3& rgb, double& alpha);

// An upper bound of the conditioned function's opacity over values [x0, x1] where the rules'
// factors are at most `factorBounds` (tf.maxOpacity's bound with the de-emphasis applied).
double conditionedMaxOpacity(const TransferFunction& tf, const ConditionProgram& program,
                             const double* factorBounds, double x0, double x1);

// tf.evaluate(x, y) with each conditioned widget de-emphasised by its rule's factor
// (ruleFactors[r] for rule r); the same combination rule (ColourMixer) as the plain function.
glm::dvec4 evaluateConditioned(const TransferFunction& tf, const ConditionProgram& program,
                               const double* ruleFactors, double x, double y = 0.0);

}  // namespace easel
