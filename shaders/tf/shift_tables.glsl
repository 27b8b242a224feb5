// Table classification with a locally shifted vessel widget (tf/vessel_shift_tables.h): row
// pairs (W.rgb, S) and (T) for the other widgets (rows 0, 1), read at the value, and for the
// vessel widget (rows 2, 3), read at value + k s(x), combined by the function's rule.
// s(x) is the shift field, trilinear (hardware filtering) on its own lattice at the sample.
layout(binding = 5) uniform sampler2D groupTex;   // RGBA32F, n by 4
layout(binding = 11) uniform sampler3D shiftTex;  // R32F, LINEAR, CLAMP_TO_EDGE

float sampleShift = 0.0;  // k s(x) at the current sample (prepareShift)

void prepareShift(vec3 p) {
  vec3 s = (P.shiftMap * vec4(p, 1.0)).xyz;  // normalised texture coordinates
  sampleShift = P.shiftParams.x * textureLod(shiftTex, s, 0.0).r;
}

#ifdef SHIFT_COLOUR
// tf/vessel_shift_tables.cpp's shiftColour: blue at -range, yellow at 0, red at +range.
vec3 shiftColour(float shift) {
  float u = clamp(shift * P.shiftParams.y, -1.0, 1.0);
  return u < 0.0 ? mix(vec3(1.0, 0.85, 0.2), vec3(0.2, 0.45, 1.0), -u)
                 : mix(vec3(1.0, 0.85, 0.2), vec3(0.9, 0.1, 0.1), u);
}
#endif

vec4 classify(float value, float y) {
  int i0, i1;
  float f0, f1;
  tableCoordinate(value, P.tfRange.x, P.tfRange.z, P.tfRange.w, i0, f0);
  tableCoordinate(value + sampleShift, P.tfRange.x, P.tfRange.z, P.tfRange.w, i1, f1);
  vec4 base = mix(texelFetch(groupTex, ivec2(i0, 0), 0), texelFetch(groupTex, ivec2(i0 + 1, 0), 0), f0);
  vec4 vessel = mix(texelFetch(groupTex, ivec2(i1, 2), 0), texelFetch(groupTex, ivec2(i1 + 1, 2), 0), f1);
  float top = max(mix(texelFetch(groupTex, ivec2(i0, 1), 0).r, texelFetch(groupTex, ivec2(i0 + 1, 1), 0).r, f0),
                  mix(texelFetch(groupTex, ivec2(i1, 3), 0).r, texelFetch(groupTex, ivec2(i1 + 1, 3), 0).r, f1));
#ifdef SHIFT_COLOUR
  vessel.rgb = shiftColour(sampleShift) * vessel.a;
#endif
  float s = base.a + vessel.a;
  if (!(s > 0.0)) return vec4(0.0);
#ifdef TF_COMBINE_ADDITIVE
  return vec4((base.rgb + vessel.rgb) / s, min(1.0, s));
#else
  return vec4((base.rgb + vessel.rgb) / s, top);
#endif
}
