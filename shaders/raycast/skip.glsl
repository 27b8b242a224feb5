// Empty-space skipping: a coarse grid of bricks, each flagged occupied if the TF can give any
// opacity to a value in the brick's min/max range (margin covers the kernel footprint).
layout(binding = 2) uniform usampler3D occupancyTex;  // R8UI, NEAREST (integer textures must be)

ivec3 brickOf(vec3 p) {
  return clamp(ivec3(floor((p + 0.5) / float(P.dims.w))), ivec3(0), P.skipDims.xyz - 1);
}

bool brickOccupied(ivec3 b) { return texelFetch(occupancyTex, b, 0).r != 0u; }

// The ray parameter where the ray o + t d leaves brick b.
float brickExit(ivec3 b, vec3 o, vec3 d) {
  vec3 lo = vec3(b * P.dims.w) - 0.5;
  vec3 hi = lo + float(P.dims.w);
  vec3 inv = 1.0 / d;
  vec3 tfar = max((lo - o) * inv, (hi - o) * inv);
  return min(min(tfar.x, tfar.y), tfar.z);
}
