// Regions of interest from a registered atlas (data/deemphasis.h, docs/atlas-roi.md):
// a sample at signed distance d (mm) from the chosen regions keeps
//   w = d <= 0 ? 1 : floor + (1 - floor) * max(0, 1 - d / margin)
// of its opacity (ROI_OPACITY) and/or saturation (ROI_SATURATION). d is trilinear (hardware
// filtering) in the distance grid's own lattice.
#include "common/desaturate.glsl"

layout(binding = 13) uniform sampler3D roiDistanceTex;  // R32F, LINEAR, CLAMP_TO_EDGE

vec4 roiDeEmphasise(vec3 p, vec4 c) {
  if (!(c.a > 0.0)) return c;
  float d = textureLod(roiDistanceTex, (P.roiMap * vec4(p, 1.0)).xyz, 0.0).r;
  float margin = P.roiParams.x, floorFactor = P.roiParams.y;
  float w = 1.0;
  if (d > 0.0)
    w = margin > 0.0 ? floorFactor + (1.0 - floorFactor) * max(0.0, 1.0 - d / margin) : floorFactor;
#ifdef ROI_OPACITY
  c.a *= w;
#endif
#ifdef ROI_SATURATION
  c.rgb = desaturate(c.rgb, w);
#endif
  return c;
}
