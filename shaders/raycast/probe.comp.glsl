#version 450 core
// Evaluates the raycaster's own reconstruction and opacity-correction functions at given inputs,
// so they can be checked against the CPU reference directly (renderer/raycast/probe.h).
// PROBE_RECONSTRUCT: inputs are index-space positions; PROBE_OPACITY: inputs are (alpha, step).
layout(local_size_x = 64) in;

#include "raycast/params.glsl"
#include "raycast/reconstruct.glsl"
#include "tf/opacity.glsl"

layout(std430, binding = 4) readonly buffer ProbeIn { vec4 inputs[]; };
layout(std430, binding = 5) writeonly buffer ProbeOut { float outputs[]; };
layout(location = 0) uniform uint probeCount;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= probeCount) return;
#if defined(PROBE_RECONSTRUCT)
  outputs[i] = reconstruct(inputs[i].xyz);
#elif defined(PROBE_OPACITY)
  outputs[i] = correctOpacity(inputs[i].x, inputs[i].y);
#else
#error "no probe selected"
#endif
}
