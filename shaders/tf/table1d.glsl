// Classification through the baked 1D TF table.
layout(binding = 1) uniform sampler1D tfTex;  // RGBA32F, fetched and interpolated by hand

// Linear interpolation done here rather than by the sampler, so that the table is read exactly
// as the CPU reference reads it (samplers may use low-precision filter weights).
vec4 classify(float value, float y) {
  float n = P.tfRange.w;
  // value * s - lo * s rather than (value - lo) * s: the difference overflows for data spanning
  // more than FLT_MAX (float data near its limits); the products cannot.
  float x = clamp(value * P.tfRange.z - P.tfRange.x * P.tfRange.z, 0.0, n - 1.0);
  int i = min(int(x), int(n) - 2);
  float f = x - float(i);
  return mix(texelFetch(tfTex, i, 0), texelFetch(tfTex, i + 1, 0), f);
}
