// Entry and exit of origin + t * dir through the box [lo, hi]; t0 clamped to 0 (camera inside).
// A component of dir that is exactly 0 makes 1/0 = +-inf, which the min/max handle, except
// for an origin exactly on the slab face (0 * inf = NaN), which we resolve as inside.
vec2 intersectBox(vec3 origin, vec3 dir, vec3 lo, vec3 hi) {
  vec3 inv = 1.0 / dir;
  vec3 ta = (lo - origin) * inv;
  vec3 tb = (hi - origin) * inv;
  vec3 tmin = min(ta, tb);
  vec3 tmax = max(ta, tb);
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0.0) {
      bool inside = origin[a] >= lo[a] && origin[a] <= hi[a];
      tmin[a] = inside ? -1e30 : 1e30;
      tmax[a] = inside ? 1e30 : -1e30;
    }
  }
  float t0 = max(max(max(tmin.x, tmin.y), tmin.z), 0.0);
  float t1 = min(min(tmax.x, tmax.y), tmax.z);
  return vec2(t0, t1);
}
