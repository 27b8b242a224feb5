// World-space gradient of the reconstructed value by central differences one voxel apart (in
// HU per mm for CT), for shading and for 2D transfer functions over gradient magnitude.
vec3 gradientWorld(vec3 p) {
  vec3 g = 0.5 * vec3(reconstruct(p + vec3(1, 0, 0)) - reconstruct(p - vec3(1, 0, 0)),
                      reconstruct(p + vec3(0, 1, 0)) - reconstruct(p - vec3(0, 1, 0)),
                      reconstruct(p + vec3(0, 0, 1)) - reconstruct(p - vec3(0, 0, 1)));
  return mat3(P.gradientToWorld) * g;
}
