// Classification through the baked 2D TF table over (value, y), y = gradient magnitude.
// bilinearFetch: tf/bilinear.glsl, included by raycast.comp.glsl outside its #if blocks (an
// include is expanded once, textually, even inside a disabled block).
layout(binding = 1) uniform sampler2D tfTex2D;  // RGBA32F, nx by ny

vec4 classify(float value, float y) {
  vec2 f = vec2(value * P.tfRange.z - P.tfRange.x * P.tfRange.z,  // no overflow (table1d.glsl)
                y * P.tfRangeY.z - P.tfRangeY.x * P.tfRangeY.z);
  return bilinearFetch(tfTex2D, f, vec2(P.tfInfo.yz));
}
