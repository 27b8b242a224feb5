// Pre-integrated classification: the colour (premultiplied) and opacity of a ray segment whose
// value runs linearly from `front` to `back`, from the table tf/preintegration.cpp builds for
// this step, read as PreIntegrationTable::sample reads it.
// bilinearFetch: tf/bilinear.glsl, included by raycast.comp.glsl outside its #if blocks (an
// include is expanded once, textually, even inside a disabled block).
layout(binding = 6) uniform sampler2D preTex;  // RGBA32F, n by n, x = front, y = back

vec4 classifySegment(float front, float back) {
  vec2 f = vec2(front, back) * P.preRange.y - P.preRange.x * P.preRange.y;  // (table1d.glsl)
  return bilinearFetch(preTex, f, vec2(float(P.tfInfo.w)));
}
