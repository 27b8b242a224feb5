// Reconstruction of the physical value at index-space position p (voxel centres at integers),
// for the single volume of the raycast parameters.
#include "common/reconstruct_kernels.glsl"

layout(binding = 0) uniform sampler3D volumeTex;  // LINEAR, CLAMP_TO_EDGE

float texelValue(float texel) { return texel * P.valueMap.x + P.valueMap.y; }

float reconstruct(vec3 p) { return texelValue(reconstructTexel(volumeTex, P.dims.xyz, p)); }

#ifdef TF_TWO_CHANNELS
// Both channels' physical values (channel 0 in x): from the one RG texture, or from volumeTex
// and its second-channel texture (CHANNELS_SEPARATE). reconstruct() reads channel 0 either way,
// so gradients and shading follow channel 0.
// voxelChannels: both at one voxel (boundary-aware reconstruction reads voxels).
#ifdef CHANNELS_SEPARATE
layout(binding = 12) uniform sampler3D secondChannelTex;  // LINEAR, CLAMP_TO_EDGE
vec2 reconstructChannels(vec3 p) {
  return vec2(reconstructTexel(volumeTex, P.dims.xyz, p),
              reconstructTexel(secondChannelTex, P.dims.xyz, p)) * P.valueMap.xz +
         P.valueMap.yw;
}
vec2 voxelChannels(ivec3 voxel) {
  return vec2(texelFetch(volumeTex, voxel, 0).r, texelFetch(secondChannelTex, voxel, 0).r) *
             P.valueMap.xz + P.valueMap.yw;
}
#else
vec2 reconstructChannels(vec3 p) {
  return reconstructTexel2(volumeTex, P.dims.xyz, p) * P.valueMap.xz + P.valueMap.yw;
}
vec2 voxelChannels(ivec3 voxel) {
  return texelFetch(volumeTex, voxel, 0).rg * P.valueMap.xz + P.valueMap.yw;
}
#endif
#endif
