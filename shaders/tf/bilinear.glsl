// Bilinear interpolation in an RGBA32F table at fractional texel position f (clamped to the
// table of size n), by hand so that it reads the table as the CPU reference does.
vec4 bilinearFetch(sampler2D table, vec2 f, vec2 n) {
  f = clamp(f, vec2(0.0), n - 1.0);
  ivec2 i = min(ivec2(f), ivec2(n) - 2);
  vec2 t = f - vec2(i);
  vec4 a = mix(texelFetch(table, i, 0), texelFetch(table, i + ivec2(1, 0), 0), t.x);
  vec4 b = mix(texelFetch(table, i + ivec2(0, 1), 0), texelFetch(table, i + ivec2(1, 1), 0), t.x);
  return mix(a, b, t.y);
}
