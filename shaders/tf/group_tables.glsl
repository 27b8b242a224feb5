// Table classification of a conditioned function (tf/condition_tables.h): per group of widgets
// (0: unconditioned, r + 1: rule r's subject) W = sum a_i c_i, S = sum a_i and T = max a_i, read
// and interpolated by hand like the 1D table, de-emphasised by the rule factors that
// shaders/classify/conditions.glsl computed for this sample, then combined.
#include "common/desaturate.glsl"

layout(binding = 5) uniform sampler2D groupTex;  // RGBA32F, n by 2 * (CONDITION_RULES + 1)

// tableCoordinate: tf/table_coordinate.glsl, included by raycast.comp.glsl outside its #if
// blocks.
vec4 classify(float value, float y) {
  int i;
  float f;
  tableCoordinate(value, P.tfRange.x, P.tfRange.z, P.tfRange.w, i, f);
  vec3 w = vec3(0.0);
  float s = 0.0, top = 0.0;
  for (int g = 0; g <= CONDITION_RULES; ++g) {
    vec4 ws = mix(texelFetch(groupTex, ivec2(i, 2 * g), 0),
                  texelFetch(groupTex, ivec2(i + 1, 2 * g), 0), f);
    float t = mix(texelFetch(groupTex, ivec2(i, 2 * g + 1), 0).r,
                  texelFetch(groupTex, ivec2(i + 1, 2 * g + 1), 0).r, f);
    if (g > 0) {
      float c = ruleFactors[g - 1];
#ifdef DEEMPHASIS_OPACITY
      float m = P.nmdMap.z + (1.0 - P.nmdMap.z) * c;
      ws *= m;
      t *= m;
#endif
#ifdef DEEMPHASIS_SATURATION
      ws.rgb = desaturate(ws.rgb, c);
#endif
    }
    w += ws.rgb;
    s += ws.a;
    top = max(top, t);
  }
  if (!(s > 0.0)) return vec4(0.0);
#ifdef TF_COMBINE_ADDITIVE
  return vec4(w / s, min(1.0, s));
#else
  return vec4(w / s, top);
#endif
}
