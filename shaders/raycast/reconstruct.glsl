// Reconstruction of the physical value at index-space position p (voxel centres at integers).
// One of KERNEL_NEAREST, KERNEL_TRILINEAR, KERNEL_TRICUBIC is defined by the ShaderKey.
layout(binding = 0) uniform sampler3D volumeTex;  // LINEAR, CLAMP_TO_EDGE

float texelValue(float texel) { return texel * P.valueMap.x + P.valueMap.y; }

#if defined(KERNEL_NEAREST)
float reconstruct(vec3 p) {
  ivec3 i = clamp(ivec3(floor(p + 0.5)), ivec3(0), P.dims.xyz - 1);
  return texelValue(texelFetch(volumeTex, i, 0).r);
}
#elif defined(KERNEL_TRILINEAR)
float reconstruct(vec3 p) {
  return texelValue(texture(volumeTex, (p + 0.5) / vec3(P.dims.xyz)).r);
}
#elif defined(KERNEL_TRICUBIC)
// Cubic B-spline in 8 trilinear fetches (Sigg & Hadwiger, GPU Gems 2, ch. 20): per axis the four
// positive weights collapse into two linear fetches. renderer/reference/reconstruct.cpp
// sampleBSpline8 is the same algorithm in double precision.
float reconstruct(vec3 p) {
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
  vec3 inv = 1.0 / vec3(P.dims.xyz);
  vec3 t0 = (h0 + 0.5) * inv;
  vec3 t1 = (h1 + 0.5) * inv;
  float v000 = texture(volumeTex, vec3(t0.x, t0.y, t0.z)).r;
  float v100 = texture(volumeTex, vec3(t1.x, t0.y, t0.z)).r;
  float v010 = texture(volumeTex, vec3(t0.x, t1.y, t0.z)).r;
  float v110 = texture(volumeTex, vec3(t1.x, t1.y, t0.z)).r;
  float v001 = texture(volumeTex, vec3(t0.x, t0.y, t1.z)).r;
  float v101 = texture(volumeTex, vec3(t1.x, t0.y, t1.z)).r;
  float v011 = texture(volumeTex, vec3(t0.x, t1.y, t1.z)).r;
  float v111 = texture(volumeTex, vec3(t1.x, t1.y, t1.z)).r;
  float x0 = mix(v100, v000, g0.x), x1 = mix(v110, v010, g0.x);
  float x2 = mix(v101, v001, g0.x), x3 = mix(v111, v011, g0.x);
  float y0 = mix(x1, x0, g0.y), y1 = mix(x3, x2, g0.y);
  return texelValue(mix(y1, y0, g0.z));
}
#else
#error "no reconstruction kernel defined"
#endif
