// The BSP regions in front-to-back order for this frame's eye (fusion/bsp/bsp_tree.h), each a
// convex cell given by its outward face planes, with the index of its volume combination.
struct FusedRegion {
  uint combo;       // index of the specialised case in fused.comp.glsl (or past them: generic)
  uint firstPlane;
  uint planeCount;
  uint mask;        // bit i: volume i occupies the region
};
layout(std430, binding = 5) readonly buffer FusedRegions { FusedRegion R[]; };
layout(std430, binding = 6) readonly buffer FusedPlanes { vec4 PL[]; };  // normal, offset
// Per screen tile, the regions it can see (fusion/render/region_tiles.h), front to back.
layout(std430, binding = 7) readonly buffer FusedTileOffsets { uint tileOffset[]; };
layout(std430, binding = 8) readonly buffer FusedTileEntries { uint tileEntry[]; };

uint tileOf(ivec2 px) {
  ivec2 t = px / P.tiles.x;
  return uint(t.y * P.tiles.y + t.x);  // P.tiles.y: tiles across
}

// [t0, t1] of the ray inside region r's cell (t0 > t1: missed). Neighbouring cells store their
// shared plane negated, and (-a) / (-b) == a / b exactly, so they meet at the same float t:
// no sample is taken twice or lost between them.
vec2 clipRegion(FusedRegion r, vec3 o, vec3 d, float tMax) {
  float t0 = 0.0, t1 = tMax;
  for (uint j = r.firstPlane; j < r.firstPlane + r.planeCount; ++j) {
    vec4 pl = PL[j];
    float denom = dot(pl.xyz, d);
    float dist = pl.w - dot(pl.xyz, o);
    if (denom > 0.0) t1 = min(t1, dist / denom);
    else if (denom < 0.0) t0 = max(t0, dist / denom);
    else if (dist < 0.0) return vec2(1.0, 0.0);  // parallel and outside
  }
  return vec2(t0, t1);
}
