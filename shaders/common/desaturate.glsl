// Saturation de-emphasis (data/deemphasis.h's desaturate): the colour moved towards its grey
// (Rec. 709 luminance) by the factor c in [0, 1]; linear in the colour, so premultiplied sums
// take it too. Shared by spatial conditions and regions of interest.
vec3 desaturate(vec3 rgb, float c) {
  float grey = dot(rgb, vec3(0.2126, 0.7152, 0.0722));
  return vec3(grey) + (rgb - vec3(grey)) * c;
}
