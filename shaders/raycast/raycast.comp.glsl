#version 450 core
// Single-volume raycaster: one invocation per pixel. The image model is documented in
// renderer/render_job.h and docs/architecture.md; renderer/reference implements it in double.
// Specialised by the ShaderKey's defines (renderer/raycast/shader_key.h):
//   KERNEL_*                         reconstruction
//   TF_TABLE_1D | TF_TABLE_2D | TF_ANALYTIC | TF_GROUP_TABLES | TF_SHIFT_TABLES,
//   WIDGET_*, TF_COMBINE_ADDITIVE    evaluation
//   TF_USES_GRADIENT                 2D functions over (value, gradient magnitude)
//   TF_TWO_CHANNELS, CHANNELS_SEPARATE   2D functions over two channels (one RG texture or two)
//   CLASSIFY_PRE | CLASSIFY_PREINTEGRATED   (default: post-classification)
//   SHADING, EMPTY_SPACE_SKIPPING, OPACITY_PER_SAMPLE
//   SPATIAL_CONDITIONS, CONDITION_RULES, NMD_CHANNELS, DEEMPHASIS_*   (group tables or analytic)
//   BOUNDARY_AWARE, BA_FEATURES, BA_WIDE_TENT   boundary-aware reconstruction (feature tables)
//   TF_SHIFT_TABLES, SHIFT_COLOUR    a vessel widget shifted locally (shift tables)
//   ROI_DISTANCE, ROI_OPACITY, ROI_SATURATION   de-emphasis by distance to atlas regions
//   EASEL_CLIP, EASEL_CLIP_BOX, EASEL_CLIP_PLANES   crop box and clip planes (common/clip.glsl)
layout(local_size_x = 8, local_size_y = 8) in;

#include "raycast/params.glsl"
#include "common/ray_box.glsl"
#include "common/clip.glsl"
#include "raycast/camera.glsl"
#include "raycast/reconstruct.glsl"
#include "tf/opacity.glsl"
#include "tf/bilinear.glsl"
#include "tf/table_coordinate.glsl"
#include "classify/nmd.glsl"
// Outside every #if: includes resolve once per program even inside an inactive branch, so the
// first one must be where every variant compiles it (conditions, group tables, regions).
#include "common/desaturate.glsl"
#ifdef SPATIAL_CONDITIONS
#include "classify/conditions.glsl"
#endif
#if defined(TF_GROUP_TABLES)
#include "tf/group_tables.glsl"
#elif defined(TF_TABLE_1D)
#include "tf/table1d.glsl"
#elif defined(TF_TABLE_2D)
#include "tf/table2d.glsl"
#elif defined(TF_ANALYTIC)
#include "tf/widgets.glsl"
#elif defined(TF_SHIFT_TABLES)
#include "tf/shift_tables.glsl"
#elif defined(BOUNDARY_AWARE)
// classify/boundary_aware.glsl, below: it shades each feature
#else
#error "no transfer-function evaluation defined"
#endif
#if defined(SHADING) || defined(TF_USES_GRADIENT)
#include "raycast/gradient.glsl"
#endif
#ifdef SHADING
#include "raycast/shade.glsl"
#endif
#ifdef BOUNDARY_AWARE
#include "classify/boundary_aware.glsl"
#endif
#ifdef CLASSIFY_PRE
#include "raycast/preclassify.glsl"
#endif
#ifdef CLASSIFY_PREINTEGRATED
#include "tf/preintegrated.glsl"
#endif
#ifdef EMPTY_SPACE_SKIPPING
#include "raycast/skip.glsl"
#endif
#ifdef ROI_DISTANCE
#include "classify/roi.glsl"
#endif

#include "common/frame_output.glsl"

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (px.x >= P.imageSize.x || px.y >= P.imageSize.y) return;

  vec3 rayOrigin, rayDir;
  cameraRay(px, rayOrigin, rayDir);
  vec3 o = (P.worldToIndex * vec4(rayOrigin, 1.0)).xyz;
  vec3 d = (P.worldToIndex * vec4(rayDir, 0.0)).xyz;
  vec2 span = intersectBox(o, d, vec3(-0.5), vec3(P.dims.xyz) - 0.5);
#ifdef EASEL_CLIP
  // World and index t agree (the map is affine): the world-space cut narrows the span.
  vec2 kept = clipInterval(rayOrigin, rayDir);
  span = vec2(max(span.x, kept.x), min(span.y, kept.y));
#endif

  float dt = P.march.x;
  vec3 colour = vec3(0.0);
  float alpha = 0.0;
  float depth = 1.0 / 0.0;
  uint samples = 0u;
  if (span.y >= span.x) {
    // Samples at t = (k0 + i) * dt. The lattice index k0 is a float: an int would overflow past
    // 2^31 steps (a camera 1e5 mm away at a 1e-5 mm step). Below 2^24 it is exact and t is
    // formed as before; beyond, positions are taken relative to the ray's first sample, so the
    // steps along the ray stay exact although t0 itself carries float rounding.
    float k0 = ceil(span.x / dt);
    bool exactLattice = floor(span.y / dt) < 16777216.0;
    float t0 = k0 * dt;
    vec3 p0 = o + d * t0;
    int count = exactLattice ? int(floor(span.y / dt) - k0) : int(floor((span.y - t0) / dt));
    int k = 0;
    int kEnd = count;
#ifdef EMPTY_SPACE_SKIPPING
    // The brick is looked up only when the ray passes the current brick's exit, so samples
    // inside an occupied brick pay one comparison. Float error near a face at worst looks a
    // brick up twice or keeps a sample of the neighbour: the 2-voxel margin of the min/max
    // ranges covers both.
    float brickEnd = -1.0;
#endif
#ifdef CLASSIFY_PREINTEGRATED
    // A segment ends at each sample; the ray's first sample only starts one.
    float front = 0.0;
    bool haveFront = false;
#endif
    while (k <= kEnd) {
      float t = exactLattice ? (k0 + float(k)) * dt : t0 + float(k) * dt;
      vec3 p = exactLattice ? o + d * t : p0 + d * (float(k) * dt);
#ifdef EMPTY_SPACE_SKIPPING
      if (t >= brickEnd) {
        ivec3 b = brickOf(p);
        brickEnd = brickExit(b, o, d);
        if (!brickOccupied(b)) {
          k = max(k + 1, int(ceil(brickEnd / dt) - k0));
          continue;
        }
      }
#endif
      ++samples;
      ++k;
#if defined(BOUNDARY_AWARE)
      vec4 c;
      if (!boundaryAwareSample(p, rayDir, c)) continue;  // the footprint touched a NaN/Inf voxel
#elif defined(CLASSIFY_PRE)
      vec4 c = preClassify(p);
      if (c.a < 0.0) continue;  // the kernel touched a NaN/Inf voxel
#else
#ifdef TF_TWO_CHANNELS
      vec2 channels = reconstructChannels(p);
      float value = channels.x;
      if (isnan(channels.y) || isinf(channels.y)) continue;  // as below, for channel 1
#else
      float value = reconstruct(p);
#endif
      if (isnan(value) || isinf(value)) {  // kernel touched a NaN/Inf voxel: transparent
#ifdef CLASSIFY_PREINTEGRATED
        haveFront = false;
#endif
        continue;
      }
#if defined(SHADING) || defined(TF_USES_GRADIENT)
      vec3 gw = gradientWorld(p);
#endif
#if defined(TF_USES_GRADIENT)
      float y = length(gw);
#elif defined(TF_TWO_CHANNELS)
      float y = channels.y;
#else
      float y = 0.0;
#endif
#ifdef CLASSIFY_PREINTEGRATED
      if (!haveFront) {
        front = value;
        haveFront = true;
        continue;
      }
      vec4 seg = classifySegment(front, value);
      front = value;
      // The table holds premultiplied colour; shading below wants the colour itself.
      vec4 c = vec4(seg.a > 0.0 ? seg.rgb / seg.a : vec3(0.0), seg.a);
#else
#ifdef SPATIAL_CONDITIONS
      prepareConditions(p, value);
#endif
#ifdef TF_SHIFT_TABLES
      prepareShift(p);
#endif
      vec4 c = classify(value, y);
#endif
#endif
#ifdef ROI_DISTANCE
      c = roiDeEmphasise(p, c);  // after conditions, before the opacity correction
#endif
#if defined(OPACITY_PER_SAMPLE) && !defined(CLASSIFY_PREINTEGRATED)
      float a = correctOpacity(c.a, P.march.y);
#else
      float a = c.a;  // already for this step: a corrected table or a pre-integrated segment
#endif
      if (a <= 0.0) continue;
      vec3 rgb = c.rgb;
#if defined(SHADING) && !defined(BOUNDARY_AWARE)
#ifdef CLASSIFY_PRE
      rgb = shade(rgb, gradientWorld(p), rayDir);
#else
      rgb = shade(rgb, gw, rayDir);
#endif
#endif
      colour += (1.0 - alpha) * a * rgb;
      alpha += (1.0 - alpha) * a;
      if (alpha >= 0.5 && isinf(depth)) depth = t;
      if (alpha >= P.march.z) break;
    }
  }
  writePixel(px, colour, alpha, depth, samples);
}
