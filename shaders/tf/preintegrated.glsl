// Pre-integrated classification: the colour (premultiplied) and opacity of a ray segment whose
// value runs linearly from `front` to `back`, from the table tf/preintegration.cpp builds for
// this step. Bilinear by hand, as PreIntegrationTable::sample reads it.
layout(binding = 6) uniform sampler2D preTex;  // RGBA32F, n by n, x = front, y = back

vec4 classifySegment(float front, float back) {
  float n = float(P.tfInfo.w);
  vec2 f = clamp(vec2(front - P.tfRange.x, back - P.tfRange.x) * P.tfRangeY.w, vec2(0.0),
                 vec2(n - 1.0));
  ivec2 i = min(ivec2(f), ivec2(n) - 2);
  vec2 t = f - vec2(i);
  vec4 a = mix(texelFetch(preTex, i, 0), texelFetch(preTex, i + ivec2(1, 0), 0), t.x);
  vec4 b = mix(texelFetch(preTex, i + ivec2(0, 1), 0), texelFetch(preTex, i + ivec2(1, 1), 0),
               t.x);
  return mix(a, b, t.y);
}
