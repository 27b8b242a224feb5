// Classification through the baked 2D TF table over (value, y), y = gradient magnitude.
layout(binding = 1) uniform sampler2D tfTex2D;  // RGBA32F, nx by ny, interpolated by hand

vec4 classify(float value, float y) {
  vec2 n = vec2(P.tfInfo.yz);
  vec2 f = clamp(vec2((value - P.tfRange.x) * P.tfRange.z, (y - P.tfRangeY.x) * P.tfRangeY.z),
                 vec2(0.0), n - 1.0);
  ivec2 i = min(ivec2(f), ivec2(n) - 2);
  vec2 t = f - vec2(i);
  vec4 a = mix(texelFetch(tfTex2D, i, 0), texelFetch(tfTex2D, i + ivec2(1, 0), 0), t.x);
  vec4 b = mix(texelFetch(tfTex2D, i + ivec2(0, 1), 0), texelFetch(tfTex2D, i + ivec2(1, 1), 0),
               t.x);
  return mix(a, b, t.y);
}
