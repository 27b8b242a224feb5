// Pre-classification, the blurry baseline: the TF is applied at the eight voxels around p and
// the classified colours are interpolated trilinearly, opacity-weighted (premultiplied) so that
// transparent voxels do not bleed their colour (Wittenbrink et al. 1998). Nearest reads one
// voxel. Returns alpha -1 when a voxel is not finite.
vec4 classifyVoxel(ivec3 i) {
  float v = texelValue(texelFetch(volumeTex, clamp(i, ivec3(0), P.dims.xyz - 1), 0).r);
  if (isnan(v) || isinf(v)) return vec4(0.0, 0.0, 0.0, -1.0);
  vec4 c = classify(v, 0.0);  // opacity corrected later (per sample) or already (table)
  return vec4(c.rgb * c.a, c.a);
}

vec4 preClassify(vec3 p) {
#ifdef KERNEL_NEAREST
  vec4 c = classifyVoxel(ivec3(floor(p + 0.5)));
#else
  vec3 b = floor(p);
  vec3 f = p - b;
  ivec3 i = ivec3(b);
  vec4 c = vec4(0.0);
  for (int n = 0; n < 8; ++n) {
    ivec3 o = ivec3(n & 1, (n >> 1) & 1, (n >> 2) & 1);
    vec4 v = classifyVoxel(i + o);
    if (v.a < 0.0) return v;
    vec3 w = mix(1.0 - f, f, vec3(o));
    c += v * (w.x * w.y * w.z);
  }
#endif
  if (c.a < 0.0) return c;
  // Float weights may sum to 1 + 1 ulp: keep the opacity a probability.
  return vec4(c.a > 0.0 ? c.rgb / c.a : vec3(0.0), min(c.a, 1.0));
}
