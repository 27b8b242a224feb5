// Per-frame parameters of the fused raycaster. Mirrors fusion/render/fused_params.h (std140,
// binding 0); a static_assert there guards the layout. The camera members have the names
// raycast/camera.glsl and raycast/shade.glsl read.
layout(std140, binding = 0) uniform FusedParams {
  vec4 eye;               // ray origin (perspective) or view-plane centre (orthographic)
  vec4 camRight;          // scaled by the view-plane width at unit distance (or ortho width)
  vec4 camUp;             // scaled by the view-plane height
  vec4 camForward;
  vec4 background;
  vec4 march;             // dt (mm), early termination, unused, orthographic
  vec4 shadingCoeffs;     // ambient, diffuse, specular, shininess
  ivec4 imageSize;        // width, height, region count, volume count
  ivec4 tiles;            // tile size (pixels), tiles across, tiles down
  vec4 clipBoxMin;        // clipping (common/clip.glsl): crop box corners, world mm
  vec4 clipBoxMax;
  vec4 clipPlanes[4];     // normal, dot(normal, point); kMaxClipPlanes of data/scene/clipping.h
} P;
