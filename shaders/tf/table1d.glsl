// Classification through the baked 1D TF table.
layout(binding = 1) uniform sampler1D tfTex;  // RGBA32F, fetched and interpolated by hand

// tableCoordinate: tf/table_coordinate.glsl, included by raycast.comp.glsl outside its #if
// blocks (an include is expanded once, textually, even inside a disabled block).
vec4 classify(float value, float y) {
  int i;
  float f;
  tableCoordinate(value, P.tfRange.x, P.tfRange.z, P.tfRange.w, i, f);
  return mix(texelFetch(tfTex, i, 0), texelFetch(tfTex, i + 1, 0), f);
}
