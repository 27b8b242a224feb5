#version 450
// Test shader (tests/renderer/gl_context_test.cpp): writes pattern(i) into an SSBO and its
// complement into an r32ui image, so that a read-back proves compute, SSBO and image stores work.
// WIDTH and PATTERN_SALT come from the assembler's defines.
#include "test/pattern_lib.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 0) writeonly buffer Values { uint values[]; };
layout(binding = 0, r32ui) uniform writeonly uimage2D image;

void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  uint i = p.y * uint(WIDTH) + p.x;
  values[i] = pattern(i);
  imageStore(image, ivec2(p), uvec4(~pattern(i)));
}
