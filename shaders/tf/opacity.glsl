// Post-classification through the baked TF table and opacity correction for the step.
layout(binding = 1) uniform sampler1D tfTex;  // RGBA32F, fetched and interpolated by hand

// Linear interpolation done here rather than by the sampler, so that the table is read exactly
// as the CPU reference reads it (samplers may use low-precision filter weights).
vec4 classify(float value) {
  float n = P.tfRange.w;
  float x = clamp((value - P.tfRange.x) * P.tfRange.z, 0.0, n - 1.0);
  int i = min(int(x), int(n) - 2);
  float f = x - float(i);
  return mix(texelFetch(tfTex, i, 0), texelFetch(tfTex, i + 1, 0), f);
}

// GLSL has no log1p/expm1: third-order series near 0, where the naive 1 - pow(1 - a, s) loses
// all precision in float (tf/opacity_correction.h mirrors this in C++).
float log1pSmall(float x) {
  return abs(x) < 1e-3 ? x * (1.0 - x * (0.5 - x * (1.0 / 3.0))) : log(1.0 + x);
}
float expm1Small(float x) {
  return abs(x) < 1e-3 ? x * (1.0 + x * (0.5 + x * (1.0 / 6.0))) : exp(x) - 1.0;
}
float correctOpacity(float a, float s) {
  if (a <= 0.0) return 0.0;
  if (a >= 1.0) return 1.0;
  return -expm1Small(s * log1pSmall(-a));
}
