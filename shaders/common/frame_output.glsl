// The images and the sample counter every raycast dispatch writes
// (renderer/raycast/frame_output.h), and the one way a finished ray is written: over the
// background, premultiplied colour and accumulated opacity in, depth where opacity reached 0.5.
layout(rgba32f, binding = 0) uniform writeonly image2D outColor;
layout(r32f, binding = 1) uniform writeonly image2D outDepth;
// Reconstructed samples, summed over the frame: proves what skipping saves.
layout(std430, binding = 3) buffer Counters { uint sampleCount; };

void writePixel(ivec2 px, vec3 colour, float alpha, float depth, uint samples) {
  atomicAdd(sampleCount, samples);
  vec4 bg = P.background;
  imageStore(outColor, px, vec4(colour + (1.0 - alpha) * bg.rgb, alpha + (1.0 - alpha) * bg.a));
  imageStore(outDepth, px, vec4(depth));
}
