// Reconstruction of the physical value at index-space position p (voxel centres at integers),
// for the single volume of the raycast parameters.
#include "common/reconstruct_kernels.glsl"

layout(binding = 0) uniform sampler3D volumeTex;  // LINEAR, CLAMP_TO_EDGE

float texelValue(float texel) { return texel * P.valueMap.x + P.valueMap.y; }

float reconstruct(vec3 p) { return texelValue(reconstructTexel(volumeTex, P.dims.xyz, p)); }
