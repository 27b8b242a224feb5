// Clipping (data/scene/clipping.h, docs/clipping.md): the kept interval of the world ray
// o + t * d, t >= 0, as the intersection of the crop box's slabs and each plane's kept half-line.
// Compiled only into frames that clip (EASEL_CLIP); EASEL_CLIP_BOX when there is a crop box,
// EASEL_CLIP_PLANES planes. The parameter block P (raycast/params.glsl, fusion/params.glsl)
// holds clipBoxMin, clipBoxMax and clipPlanes[i] = (normal, dot(normal, point)).
// Callers intersect their own sample intervals with it, so samples stay on the t = k * dt lattice.
#ifdef EASEL_CLIP
vec2 clipInterval(vec3 o, vec3 d) {
  vec2 c = vec2(0.0, 1.0 / 0.0);
#ifdef EASEL_CLIP_BOX
  c = intersectBox(o, d, P.clipBoxMin.xyz, P.clipBoxMax.xyz);
#endif
  for (int i = 0; i < EASEL_CLIP_PLANES; ++i) {
    vec4 pl = P.clipPlanes[i];
    float f0 = dot(pl.xyz, o) - pl.w;  // kept where f0 + t * rate >= 0
    float rate = dot(pl.xyz, d);
    if (rate > 0.0) c.x = max(c.x, -f0 / rate);
    else if (rate < 0.0) c.y = min(c.y, -f0 / rate);
    else if (f0 < 0.0) c = vec2(1.0, 0.0);  // parallel, on the removed side
  }
  return c;
}
#endif
