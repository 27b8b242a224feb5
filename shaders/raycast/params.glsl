// Per-frame raycast parameters. Mirrors renderer/raycast/raycast_params.h (std140, binding 0);
// a static_assert there guards the layout.
layout(std140, binding = 0) uniform RaycastParams {
  mat4 worldToIndex;
  mat4 gradientToWorld;   // inverse transpose of the linear part (upper 3x3 used)
  vec4 eye;               // ray origin (perspective) or view-plane centre (orthographic)
  vec4 camRight;          // scaled by the view-plane width at unit distance (or ortho width)
  vec4 camUp;             // scaled by the view-plane height
  vec4 camForward;
  vec4 background;
  vec4 tfRange;           // lo, hi, (n - 1) / (hi - lo), n  (x axis of every table)
  vec4 tfRangeY;          // y lo, y hi, (ny - 1) / (yhi - ylo)
  vec4 preRange;          // pre-integration table: lo, (n - 1) / (hi - lo)
  vec4 valueMap;          // physical value = texel * valueMap.x + valueMap.y
  vec4 march;             // dt (mm), dt / opacity unit distance, early termination, orthographic
  vec4 shadingCoeffs;     // ambient, diffuse, specular, shininess
  ivec4 dims;             // volume dimensions, skip block edge (voxels)
  ivec4 imageSize;        // width, height
  ivec4 skipDims;         // occupancy grid dimensions
  ivec4 tfInfo;           // widget count, 2D table nx, ny, pre-integration table n
  vec4 nmdMap;            // NMD: 1 / stride, centre of block 0 (index), min opacity
  ivec4 nmdDims;          // NMD blocks per axis
  vec4 conditionSpan;     // values outside [x, y] give the conditioned widgets no opacity
  vec4 boundaryKernel;    // boundary-aware: 1 / (2 sigma^2) (voxels), solid support band lo, hi
  vec4 boundaryBands;     // boundary-aware: validity band lo, hi
  mat4 shiftMap;          // vessel shifts: volume index -> the field's texture coordinates
  vec4 shiftParams;       // vessel shifts: strength k, 1 / colour range (HU)
  mat4 roiMap;            // regions of interest: volume index -> the distance texture's coordinates
  vec4 roiParams;         // regions of interest: margin (mm), floor
  vec4 clipBoxMin;        // clipping (common/clip.glsl): crop box corners, world mm
  vec4 clipBoxMax;
  vec4 clipPlanes[4];     // normal, dot(normal, point); kMaxClipPlanes of data/scene/clipping.h
} P;
