// Where `value` falls in a 1D table of n entries from lo, `scale` = (n - 1) / (hi - lo): between
// entries i and i + 1, a fraction f of the way, clamped to the table's ends. The CPU reads its
// tables at the same place (tableCoordinate in tf/transfer_function.h); every table is then
// interpolated by hand with texelFetch + mix, because samplers may filter with low-precision
// weights.
void tableCoordinate(float value, float lo, float scale, float n, out int i, out float f) {
  // value * s - lo * s rather than (value - lo) * s: the difference overflows for data spanning
  // more than FLT_MAX (float data near its limits); the products cannot.
  float x = clamp(value * scale - lo * scale, 0.0, n - 1.0);
  i = min(int(x), int(n) - 2);
  f = x - float(i);
}
