#pragma once
// Opacity correction for a step of `s` reference units: a' = 1 - (1 - a)^s = -expm1(s*log1p(-a)).
// The naive float form loses everything at small a*s (1e-6 at s=1e-4 gives 0 instead of 1e-10),
// so the GPU uses third-order series for log1p and expm1 near zero (within 2e-7 relative of
// double there); beyond, log(1 + x) and exp(x) - 1 round 1 + x and lose up to 3e-5 relative,
// invisible in 8-bit output. Kahan's corrected forms (log(u) * x / (u - 1)) would cancel that,
// but they need a log accurate to an ulp, and GPU logs (llvmpipe's too) are accurate to about
// 1e-7 absolute, which made them worse there. correctedOpacityFloat mirrors that GLSL code
// exactly so the two can be compared on the CPU.
#include <cmath>

namespace easel {

inline double correctedOpacity(double a, double s) {
  if (a <= 0.0) return 0.0;
  if (a >= 1.0) return 1.0;
  return -std::expm1(s * std::log1p(-a));
}

// Bit-for-bit the algorithm of shaders/tf/opacity.glsl (in float).
inline float log1pSmallFloat(float x) {
  if (std::fabs(x) < 1e-3f) return x * (1.0f - x * (0.5f - x * (1.0f / 3.0f)));
  return std::log(1.0f + x);
}
inline float expm1SmallFloat(float x) {
  if (std::fabs(x) < 1e-3f) return x * (1.0f + x * (0.5f + x * (1.0f / 6.0f)));
  return std::exp(x) - 1.0f;
}
inline float correctedOpacityFloat(float a, float s) {
  if (a <= 0.0f) return 0.0f;
  if (a >= 1.0f) return 1.0f;
  return -expm1SmallFloat(s * log1pSmallFloat(-a));
}

}  // namespace easel
