#version 450 core
// A-buffer resolve (fusion/abuffer/abuffer_renderer.h) of one bucket's pixels, the image model
// of fusion/abuffer/hybrid_job.h; fusion/abuffer/abuffer_reference implements it in double.
// Specialised by fusion/abuffer/resolve_shader_key.h:
//   ARRAY_SIZE = S      fragments held per pixel
//   PEEL                ppDP: one dispatch per pass, each resolving the S nearest fragments
//                       beyond the last resolved key, the walk carried across passes in
//                       peelStates; without it the S nearest fragments, once
//   FUSION_VOLUMES = N  volumes (0: meshes only); KERNEL_*, SHADING, OPACITY_PER_SAMPLE
layout(local_size_x = ABUFFER_GROUP) in;

#include "fusion/params.glsl"
#include "common/ray_box.glsl"
#include "common/clip.glsl"
#include "raycast/camera.glsl"
#if FUSION_VOLUMES > 0
#include "common/reconstruct_kernels.glsl"
#include "tf/opacity.glsl"
#include "tf/table_coordinate.glsl"
#ifdef SHADING
#include "raycast/shade.glsl"
#endif
#include "fusion/volumes.glsl"
#endif
#include "abuffer/fragments.glsl"
#include "abuffer/buckets.glsl"
#include "abuffer/fragment_key.glsl"
#include "abuffer/fragment_heap.glsl"
#include "abuffer/resolve_walk.glsl"
#include "common/frame_output.glsl"

uniform int bucket;
// Per pixel: fragments applied, their order hash, passes, fragments held (bit 31: a loop was
// cut short, the pixel is not to be trusted).
layout(std430, binding = 13) writeonly buffer PixelStats { uvec4 pixelStats[]; };

const uint kCutFlag = 0x80000000u;

void applyAll(inout Walk w, uint n, vec3 o, vec3 d) {
  uint i = 0u;
  for (; i < n && !w.done; ++i) applyFragment(w, nodes[i], o, d);
  if (i < n && !w.done) loopCut = true;
}

void finishPixel(ivec2 px, inout Walk w, vec3 o, vec3 d, uint passes, uint held) {
  finishWalk(w, o, d);
  if (loopCut) {
    held |= kCutFlag;
    atomicAdd(cutPixels, 1u);
  }
  pixelStats[uint(px.y) * uint(P.imageSize.x) + uint(px.x)] = uvec4(w.applied, w.hash, passes, held);
  writePixel(px, w.colour, w.alpha, w.depth, w.samples);
}

#ifdef PEEL
uniform int pass;      // 0 starts the walks
uniform int lastPass;  // 1: every walk ends with this pass
struct PeelState {
  vec4 colourAlpha;  // premultiplied colour, alpha
  vec4 depths;       // depth, tPrev, last resolved key's t, 0
  uvec4 walk;        // mask, samples, applied, hash
  uvec4 peel;        // last key's object, primitive, fragments resolved, passes << 2 | flags
};
layout(std430, binding = 15) buffer PeelStates { PeelState peelStates[]; };  // per bucket slot
const uint kStarted = 1u, kFinished = 2u;
#endif

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= population[bucket]) return;
  uint entry = bucketPixels[uint(bucket) * uint(B.config.z) + index];
  ivec2 px = ivec2(int(entry & 0xffffu), int(entry >> 16));
  vec3 o, d;
  cameraRay(px, o, d);
  uint head = imageLoad(headImage, px).r;
#ifdef PEEL
  Walk w;
  Key after = Key(0.0, 0u, 0u);
  uint resolved = 0u, flags = 0u, passes = 0u;
  if (pass == 0) {
    w = startWalk(o, d);
  } else {
    PeelState s = peelStates[index];
    flags = s.peel.w & 3u;
    if ((flags & kFinished) != 0u) return;
    passes = s.peel.w >> 2;
    w = Walk(s.colourAlpha.rgb, s.colourAlpha.a, s.depths.x, s.depths.y, s.walk.x, s.walk.y,
             s.walk.z, s.walk.w, false);
    after = Key(s.depths.z, s.peel.x, s.peel.y);
    resolved = s.peel.z;
  }
  uint n = gather(head, (flags & kStarted) != 0u, after);
  ++passes;
  applyAll(w, n, o, d);
  resolved += n;
  if (n > 0u) after = keys[n - 1u];
  uint total = imageLoad(countImage, px).r;
  if (w.done || n == 0u || resolved >= total || lastPass != 0 || loopCut) {
    finishPixel(px, w, o, d, passes, uint(ARRAY_SIZE));
    peelStates[index].peel.w = passes << 2 | kStarted | kFinished;
    return;
  }
  peelStates[index] = PeelState(vec4(w.colour, w.alpha), vec4(w.depth, w.tPrev, after.t, 0.0),
                                uvec4(w.mask, w.samples, w.applied, w.hash),
                                uvec4(after.object, after.primitive, resolved,
                                      passes << 2 | kStarted));
#else
  Walk w = startWalk(o, d);
  uint n = gather(head, false, Key(0.0, 0u, 0u));
  applyAll(w, n, o, d);
  finishPixel(px, w, o, d, 1u, n);
#endif
}
