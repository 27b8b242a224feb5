// Test helper included by pattern.comp.glsl; the C++ side computes the same values.
uint pattern(uint i) {
  return i * 2654435761u + uint(PATTERN_SALT);
}
