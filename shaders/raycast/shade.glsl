// Blinn-Phong with a headlight (L = H = towards the eye), two-sided, from central differences of
// the reconstructed value one voxel apart.
vec3 shade(vec3 rgb, vec3 p, vec3 rayDir) {
  vec3 g = 0.5 * vec3(reconstruct(p + vec3(1, 0, 0)) - reconstruct(p - vec3(1, 0, 0)),
                      reconstruct(p + vec3(0, 1, 0)) - reconstruct(p - vec3(0, 1, 0)),
                      reconstruct(p + vec3(0, 0, 1)) - reconstruct(p - vec3(0, 0, 1)));
  vec3 gw = mat3(P.gradientToWorld) * g;
  float len = length(gw);
  if (!(len > 1e-8) || isinf(len)) return rgb;  // flat or non-finite: unshaded
  float ndotl = abs(dot(gw / len, rayDir));
  vec4 k = P.shadingCoeffs;
  return rgb * (k.x + k.y * ndotl) + vec3(k.z * pow(ndotl, k.w));
}
