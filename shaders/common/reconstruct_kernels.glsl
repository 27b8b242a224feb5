// Reconstruction kernels over any 3D texture, returning the texel (before the value map) at
// index-space position p (voxel centres at integers) of a volume with `dims` voxels. One of
// KERNEL_NEAREST, KERNEL_TRILINEAR, KERNEL_TRICUBIC is defined by the ShaderKey. Shared by the
// single-volume raycaster (raycast/reconstruct.glsl) and the fused one (fusion/).
// reconstructTexel2 reads the first two channels of an RG texture (two-channel volumes, packed
// layout: TF_TWO_CHANNELS without CHANNELS_SEPARATE) with the same kernel, one fetch per tap.
#if defined(TF_TWO_CHANNELS) && !defined(CHANNELS_SEPARATE)
#define RECONSTRUCT_TWO_CHANNELS
#endif
#if defined(KERNEL_NEAREST)
float reconstructTexel(sampler3D tex, ivec3 dims, vec3 p) {
  ivec3 i = clamp(ivec3(floor(p + 0.5)), ivec3(0), dims - 1);
  return texelFetch(tex, i, 0).r;
}
#ifdef RECONSTRUCT_TWO_CHANNELS
vec2 reconstructTexel2(sampler3D tex, ivec3 dims, vec3 p) {
  ivec3 i = clamp(ivec3(floor(p + 0.5)), ivec3(0), dims - 1);
  return texelFetch(tex, i, 0).rg;
}
#endif
#elif defined(KERNEL_TRILINEAR)
float reconstructTexel(sampler3D tex, ivec3 dims, vec3 p) {
  return texture(tex, (p + 0.5) / vec3(dims)).r;
}
#ifdef RECONSTRUCT_TWO_CHANNELS
vec2 reconstructTexel2(sampler3D tex, ivec3 dims, vec3 p) {
  return texture(tex, (p + 0.5) / vec3(dims)).rg;
}
#endif
#elif defined(KERNEL_TRICUBIC)
// Cubic B-spline in 8 trilinear fetches (Sigg & Hadwiger, GPU Gems 2, ch. 20): per axis the four
// positive weights collapse into two linear fetches. renderer/reference/reconstruct.cpp
// sampleBSpline8 is the same algorithm in double precision.
struct BSplineFetches {
  vec3 t0, t1;  // texture coordinates of the two linear fetches per axis
  vec3 g0;      // weight of the first
};

BSplineFetches bsplineFetches(ivec3 dims, vec3 p) {
  vec3 b = floor(p);
  vec3 f = p - b;
  vec3 g = 1.0 - f;
  vec3 f2 = f * f;
  vec3 w0 = g * g * g / 6.0;
  vec3 w1 = (3.0 * f2 * f - 6.0 * f2 + 4.0) / 6.0;
  vec3 w3 = f2 * f / 6.0;
  vec3 w2 = 1.0 - w0 - w1 - w3;
  vec3 g0 = w0 + w1;
  vec3 h0 = b - 1.0 + w1 / g0;
  vec3 h1 = b + 1.0 + w3 / (w2 + w3);
  vec3 inv = 1.0 / vec3(dims);
  return BSplineFetches((h0 + 0.5) * inv, (h1 + 0.5) * inv, g0);
}

float reconstructTexel(sampler3D tex, ivec3 dims, vec3 p) {
  BSplineFetches c = bsplineFetches(dims, p);
  vec3 t0 = c.t0, t1 = c.t1, g0 = c.g0;
  float v000 = texture(tex, vec3(t0.x, t0.y, t0.z)).r;
  float v100 = texture(tex, vec3(t1.x, t0.y, t0.z)).r;
  float v010 = texture(tex, vec3(t0.x, t1.y, t0.z)).r;
  float v110 = texture(tex, vec3(t1.x, t1.y, t0.z)).r;
  float v001 = texture(tex, vec3(t0.x, t0.y, t1.z)).r;
  float v101 = texture(tex, vec3(t1.x, t0.y, t1.z)).r;
  float v011 = texture(tex, vec3(t0.x, t1.y, t1.z)).r;
  float v111 = texture(tex, vec3(t1.x, t1.y, t1.z)).r;
  float x0 = mix(v100, v000, g0.x), x1 = mix(v110, v010, g0.x);
  float x2 = mix(v101, v001, g0.x), x3 = mix(v111, v011, g0.x);
  float y0 = mix(x1, x0, g0.y), y1 = mix(x3, x2, g0.y);
  return mix(y1, y0, g0.z);
}
#ifdef RECONSTRUCT_TWO_CHANNELS
vec2 reconstructTexel2(sampler3D tex, ivec3 dims, vec3 p) {
  BSplineFetches c = bsplineFetches(dims, p);
  vec3 t0 = c.t0, t1 = c.t1, g0 = c.g0;
  vec2 v000 = texture(tex, vec3(t0.x, t0.y, t0.z)).rg;
  vec2 v100 = texture(tex, vec3(t1.x, t0.y, t0.z)).rg;
  vec2 v010 = texture(tex, vec3(t0.x, t1.y, t0.z)).rg;
  vec2 v110 = texture(tex, vec3(t1.x, t1.y, t0.z)).rg;
  vec2 v001 = texture(tex, vec3(t0.x, t0.y, t1.z)).rg;
  vec2 v101 = texture(tex, vec3(t1.x, t0.y, t1.z)).rg;
  vec2 v011 = texture(tex, vec3(t0.x, t1.y, t1.z)).rg;
  vec2 v111 = texture(tex, vec3(t1.x, t1.y, t1.z)).rg;
  vec2 x0 = mix(v100, v000, g0.x), x1 = mix(v110, v010, g0.x);
  vec2 x2 = mix(v101, v001, g0.x), x3 = mix(v111, v011, g0.x);
  vec2 y0 = mix(x1, x0, g0.y), y1 = mix(x3, x2, g0.y);
  return mix(y1, y0, g0.z);
}
#endif
#else
#error "no reconstruction kernel defined"
#endif
