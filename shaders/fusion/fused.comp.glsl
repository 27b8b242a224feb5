#version 450 core
// Fused multi-volume raycaster: one invocation per pixel walks the BSP regions front to back
// (fusion/bsp) and marches each region's ray segment with code that samples exactly the volumes
// occupying it. The image model is fusion/render/fused_job.h's; fusion/render/fused_reference
// implements it in double precision. Specialised by fusion/render/fused_shader_key.h:
//   FUSION_VOLUMES = N                      volumes sampled by this frame
//   FUSION_COMBOS = K, FUSION_COMBO_i = m   the occupancy masks present, one case each
//   FUSION_GENERIC                          masks beyond the specialised ones (runtime mask)
//   FUSION_BRUTE_FORCE                      the baseline: no regions, every volume's box
//                                           tested at every sample
//   KERNEL_*, SHADING, OPACITY_PER_SAMPLE, MESH_DEPTH (opaque meshes end the rays)
//   EASEL_CLIP, EASEL_CLIP_BOX, EASEL_CLIP_PLANES   crop box and clip planes (common/clip.glsl):
//                                           every region's segment is cut to the kept interval
layout(local_size_x = 8, local_size_y = 8) in;

#include "fusion/params.glsl"
#include "common/ray_box.glsl"
#include "common/clip.glsl"
#include "raycast/camera.glsl"
#include "common/reconstruct_kernels.glsl"
#include "tf/opacity.glsl"
#include "tf/table_coordinate.glsl"
#ifdef SHADING
#include "raycast/shade.glsl"
#endif
#include "fusion/volumes.glsl"
#include "fusion/regions.glsl"
#ifdef MESH_DEPTH
#include "fusion/mesh_depth.glsl"
#endif

#include "common/frame_output.glsl"

struct RayState {
  vec3 colour;
  float alpha;
  float depth;
  uint samples;
};

// Front-to-back compositing of one mixed sample at t; false once the ray is opaque enough.
bool composite(SampleMix m, float t, inout RayState s) {
  if (!(m.total > 0.0)) return true;
  vec3 rgb = m.weighted / m.total;
  s.colour += (1.0 - s.alpha) * m.alpha * rgb;
  s.alpha += (1.0 - s.alpha) * m.alpha;
  if (s.alpha >= 0.5 && isinf(s.depth)) s.depth = t;
  return s.alpha < P.march.y;
}

// Samples t = k * dt with k in [kFirst, kLast] of the volumes in `mask`.
bool march(uint mask, float kFirst, float kLast, vec3 o, vec3 d, inout RayState s) {
  float dt = P.march.x;
  for (float k = kFirst; k <= kLast; k += 1.0) {
    float t = k * dt;
    ++s.samples;
    if (!composite(sampleVolumes(mask, o + d * t, d), t, s)) return false;
  }
  return true;
}

#ifndef FUSION_BRUTE_FORCE
// A region's segment [t0, t1): half-open, so a sample on a shared face belongs to one region.
bool marchRegion(FusedRegion r, vec2 span, vec3 o, vec3 d, inout RayState s) {
  float dt = P.march.x;
  float kFirst = ceil(span.x / dt), kLast = ceil(span.y / dt) - 1.0;
  if (kLast < kFirst) return true;
  switch (r.combo) {
#if FUSION_COMBOS > 0
    case 0u: return march(FUSION_COMBO_0, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 1
    case 1u: return march(FUSION_COMBO_1, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 2
    case 2u: return march(FUSION_COMBO_2, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 3
    case 3u: return march(FUSION_COMBO_3, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 4
    case 4u: return march(FUSION_COMBO_4, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 5
    case 5u: return march(FUSION_COMBO_5, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 6
    case 6u: return march(FUSION_COMBO_6, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 7
    case 7u: return march(FUSION_COMBO_7, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 8
    case 8u: return march(FUSION_COMBO_8, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 9
    case 9u: return march(FUSION_COMBO_9, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 10
    case 10u: return march(FUSION_COMBO_10, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 11
    case 11u: return march(FUSION_COMBO_11, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 12
    case 12u: return march(FUSION_COMBO_12, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 13
    case 13u: return march(FUSION_COMBO_13, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 14
    case 14u: return march(FUSION_COMBO_14, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 15
    case 15u: return march(FUSION_COMBO_15, kFirst, kLast, o, d, s);
#endif
#if FUSION_COMBOS > 16
#error "fusion/render/fused_shader_key.h specialises at most 16 combinations"
#endif
#ifdef FUSION_GENERIC
    default: return march(r.mask, kFirst, kLast, o, d, s);
#else
    default: return true;
#endif
  }
}
#endif

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (px.x >= P.imageSize.x || px.y >= P.imageSize.y) return;

  vec3 o, d;
  cameraRay(px, o, d);
  float tEnd = 1.0 / 0.0;
#ifdef MESH_DEPTH
  tEnd = meshT(px);
#endif
  RayState s = RayState(vec3(0.0), 0.0, 1.0 / 0.0, 0u);
#ifdef EASEL_CLIP
  vec2 kept = clipInterval(o, d);
#endif
#ifdef FUSION_BRUTE_FORCE
  // One span over the union of all boxes; samples before the mesh surface only.
  vec2 span = vec2(1.0 / 0.0, -1.0 / 0.0);
  for (int i = 0; i < P.imageSize.w; ++i) {
    vec3 oi = (V[i].worldToIndex * vec4(o, 1.0)).xyz;
    vec3 di = (V[i].worldToIndex * vec4(d, 0.0)).xyz;
    vec2 si = intersectBox(oi, di, vec3(-0.5), vec3(V[i].dims.xyz) - 0.5);
    if (si.y >= si.x) span = vec2(min(span.x, si.x), max(span.y, si.y));
  }
#ifdef EASEL_CLIP
  span = vec2(max(span.x, kept.x), min(span.y, kept.y));
#endif
  if (span.y >= span.x) {
    float dt = P.march.x;
    float kLast = floor(span.y / dt);
    if (!isinf(tEnd)) kLast = min(kLast, ceil(tEnd / dt) - 1.0);
    march((1u << FUSION_VOLUMES) - 1u, ceil(span.x / dt), kLast, o, d, s);
  }
#else
  uint tile = tileOf(px);
  for (uint e = tileOffset[tile]; e < tileOffset[tile + 1u]; ++e) {
    FusedRegion region = R[tileEntry[e]];
    vec2 span = clipRegion(region, o, d, tEnd);
#ifdef EASEL_CLIP
    span = vec2(max(span.x, kept.x), min(span.y, kept.y));
#endif
    if (span.y <= span.x) continue;
    if (!marchRegion(region, span, o, d, s)) break;
  }
#endif
#ifdef MESH_DEPTH
  if (!isinf(tEnd)) {
    s.colour += (1.0 - s.alpha) * meshColour(px);
    s.alpha = 1.0;
    if (isinf(s.depth)) s.depth = tEnd;
  }
#endif
  writePixel(px, s.colour, s.alpha, s.depth, s.samples);
}
