// Blinn-Phong with a headlight (L = H = towards the eye), two-sided, from the world gradient.
vec3 shade(vec3 rgb, vec3 gw, vec3 rayDir) {
  float len = length(gw);
  if (!(len > 1e-8) || isinf(len)) return rgb;  // flat or non-finite: unshaded
  float ndotl = abs(dot(gw / len, rayDir));
  vec4 k = P.shadingCoeffs;
  // Highlights on bright colours exceed 1: the model's colours stay in [0, 1].
  return min(rgb * (k.x + k.y * ndotl) + vec3(k.z * pow(ndotl, k.w)), vec3(1.0));
}
