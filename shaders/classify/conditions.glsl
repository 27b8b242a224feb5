// Spatial conditions (tf/condition_program.h has the same formulas in double): rule factors
// from the NMD at the sample, then the de-emphasis of each conditioned widget. Compiled only for
// functions with rules: CONDITION_RULES rules over NMD_CHANNELS materials; DEEMPHASIS_OPACITY
// and/or DEEMPHASIS_SATURATION; CONDITION_AND_PRODUCT for `and` as a product.

#include "common/desaturate.glsl"

// Terms: (lo, hi, channel, negated). Spans: rules first (first clause, clause count), then
// clauses (first term, term count).
layout(std430, binding = 7) readonly buffer ConditionTerms { vec4 conditionTerms[]; };
layout(std430, binding = 8) readonly buffer ConditionSpans { ivec2 conditionSpans[]; };
// The rule of each widget in the TfWidgets buffer, -1 for unconditioned widgets.
layout(std430, binding = 9) readonly buffer WidgetRules { int widgetRules[]; };

float ruleFactors[CONDITION_RULES];

float conditionRamp(float v, float lo, float hi) {
  if (!(hi > lo)) return v > lo ? 1.0 : 0.0;  // strict, as in tf/condition_program.cpp
  float x = clamp((v - lo) / (hi - lo), 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// Evaluates every rule at index-space position p.
void evaluateConditions(vec3 p) {
  vec4 nmd = nmdAt(p);
  for (int r = 0; r < CONDITION_RULES; ++r) {
    ivec2 rule = conditionSpans[r];
    float best = 0.0;
    for (int ci = rule.x; ci < rule.x + rule.y; ++ci) {
      ivec2 clause = conditionSpans[CONDITION_RULES + ci];
      float f = 1.0;
      for (int ti = clause.x; ti < clause.x + clause.y; ++ti) {
        vec4 t = conditionTerms[ti];
        float c = conditionRamp(nmd[int(t.z)], t.x, t.y);
        if (t.w > 0.5) c = 1.0 - c;
#ifdef CONDITION_AND_PRODUCT
        f *= c;
#else
        f = min(f, c);
#endif
      }
      best = max(best, f);
    }
    ruleFactors[r] = best;
  }
}

#ifdef TF_GROUP_TABLES
// Only values the conditioned groups' tables read non-zero at need the rules: elsewhere (soft
// tissue and blood under "air near blood") the NMD is not read and the factors are 0, which
// multiply zero contributions. One test per sample, outside the classification loop, because
// llvmpipe would run a test inside it for every group under a mask.
void prepareConditions(vec3 p, float value) {
  if (value >= P.conditionSpan.x && value <= P.conditionSpan.y) {
    evaluateConditions(p);
  } else {
    for (int r = 0; r < CONDITION_RULES; ++r) ruleFactors[r] = 0.0;
  }
}
#else
// Per-widget evaluation has no table to say where its conditioned widgets are zero.
void prepareConditions(vec3 p, float value) { evaluateConditions(p); }
#endif

// The de-emphasis stage on widget i's contribution.
void conditionWidget(int i, inout vec3 rgb, inout float a) {
  int r = widgetRules[i];
  if (r < 0) return;
  float c = ruleFactors[r];
#ifdef DEEMPHASIS_OPACITY
  a *= P.nmdMap.z + (1.0 - P.nmdMap.z) * c;
#endif
#ifdef DEEMPHASIS_SATURATION
  rgb = desaturate(rgb, c);
#endif
}
