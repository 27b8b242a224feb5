#version 450 core
// Single-volume raycaster: one invocation per pixel. The image model is documented in
// renderer/render_job.h and docs/architecture.md; renderer/reference implements it in double.
// Specialised by the ShaderKey's defines: KERNEL_*, SHADING, EMPTY_SPACE_SKIPPING,
// OPACITY_PER_SAMPLE.
layout(local_size_x = 8, local_size_y = 8) in;

#include "raycast/params.glsl"
#include "common/ray_box.glsl"
#include "raycast/camera.glsl"
#include "raycast/reconstruct.glsl"
#include "raycast/classify.glsl"
#ifdef SHADING
#include "raycast/shade.glsl"
#endif
#ifdef EMPTY_SPACE_SKIPPING
#include "raycast/skip.glsl"
#endif

layout(rgba32f, binding = 0) uniform writeonly image2D outColor;
layout(r32f, binding = 1) uniform writeonly image2D outDepth;
// Reconstructed samples, summed over the frame: proves what empty-space skipping saves.
layout(std430, binding = 3) buffer Counters { uint sampleCount; };

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (px.x >= P.imageSize.x || px.y >= P.imageSize.y) return;

  vec3 rayOrigin, rayDir;
  cameraRay(px, rayOrigin, rayDir);
  vec3 o = (P.worldToIndex * vec4(rayOrigin, 1.0)).xyz;
  vec3 d = (P.worldToIndex * vec4(rayDir, 0.0)).xyz;
  vec2 span = intersectBox(o, d, vec3(-0.5), vec3(P.dims.xyz) - 0.5);

  float dt = P.march.x;
  vec3 colour = vec3(0.0);
  float alpha = 0.0;
  float depth = 1.0 / 0.0;
  uint samples = 0u;
  if (span.y >= span.x) {
    int k = int(ceil(span.x / dt));
    int kEnd = int(floor(span.y / dt));
#ifdef EMPTY_SPACE_SKIPPING
    // The brick is looked up only when the ray passes the current brick's exit, so samples
    // inside an occupied brick pay one comparison. Float error near a face at worst looks a
    // brick up twice or keeps a sample of the neighbour: the 2-voxel margin of the min/max
    // ranges covers both.
    float brickEnd = -1.0;
#endif
    while (k <= kEnd) {
      float t = float(k) * dt;
      vec3 p = o + d * t;
#ifdef EMPTY_SPACE_SKIPPING
      if (t >= brickEnd) {
        ivec3 b = brickOf(p);
        brickEnd = brickExit(b, o, d);
        if (!brickOccupied(b)) {
          k = max(k + 1, int(ceil(brickEnd / dt)));
          continue;
        }
      }
#endif
      ++samples;
      ++k;
      float value = reconstruct(p);
      if (isnan(value) || isinf(value)) continue;  // kernel touched a NaN/Inf voxel
      vec4 c = classify(value);
#ifdef OPACITY_PER_SAMPLE
      float a = correctOpacity(c.a, P.march.y);
#else
      float a = c.a;  // the table holds opacities already corrected for this step
#endif
      if (a <= 0.0) continue;
      vec3 rgb = c.rgb;
#ifdef SHADING
      rgb = shade(rgb, p, rayDir);
#endif
      colour += (1.0 - alpha) * a * rgb;
      alpha += (1.0 - alpha) * a;
      if (alpha >= 0.5 && isinf(depth)) depth = t;
      if (alpha >= P.march.z) break;
    }
  }
  atomicAdd(sampleCount, samples);
  vec4 bg = P.background;
  imageStore(outColor, px, vec4(colour + (1.0 - alpha) * bg.rgb, alpha + (1.0 - alpha) * bg.a));
  imageStore(outDepth, px, vec4(depth));
}
