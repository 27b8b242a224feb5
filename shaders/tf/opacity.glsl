// Opacity correction for a step of s opacity unit distances: a' = 1 - (1 - a)^s.
// GLSL has no log1p/expm1: third-order series near 0, where the naive 1 - pow(1 - a, s) loses
// all precision in float (tf/opacity_correction.h mirrors this in C++ and says why the
// corrected forms for larger arguments are not used).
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
