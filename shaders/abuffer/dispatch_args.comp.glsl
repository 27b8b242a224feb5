#version 450 core
// The indirect dispatch of each bucket's resolve from its population: one invocation per pixel
// in work groups of ABUFFER_GROUP (abuffer/resolve.comp.glsl's local size).
layout(local_size_x = 16) in;

#include "abuffer/buckets.glsl"

struct DispatchCommand {
  uint x, y, z;
};
layout(std430, binding = 14) writeonly buffer Dispatches { DispatchCommand dispatches[]; };

void main() {
  uint b = gl_LocalInvocationID.x;
  if (b >= uint(B.config.x)) return;
  uint group = uint(ABUFFER_GROUP);
  dispatches[b] = DispatchCommand((population[b] + group - 1u) / group, 1u, 1u);
}
