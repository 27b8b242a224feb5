#version 450 core
// Sorts every covered pixel into its ppAO bucket (abuffer/buckets.glsl).
layout(local_size_x = 8, local_size_y = 8) in;

#include "fusion/params.glsl"
#include "abuffer/fragments.glsl"
#include "abuffer/buckets.glsl"

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (px.x >= P.imageSize.x || px.y >= P.imageSize.y) return;
  uint c = imageLoad(countImage, px).r;
  if (c == 0u) return;
  int count = B.config.x, peel = B.config.y;
  int b = peel >= 0 ? peel : count - 1;
  for (int i = 0; i < count; ++i)
    if (i != peel && c <= uint(bucketSize(i))) {
      b = i;
      break;
    }
  uint slot = atomicAdd(population[b], 1u);
  atomicMax(deepest[b], c);
  bucketPixels[uint(b) * uint(B.config.z) + slot] = (uint(px.y) << 16) | uint(px.x);
}
