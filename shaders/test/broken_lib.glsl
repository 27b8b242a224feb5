// Deliberately broken helper for tests/renderer/gl_compile_test.cpp.
// Do not fix: the test expects the undeclared identifier on line 5.
void brokenHelper() {
  uint x = 1u;
  x = undeclaredThing + x;
}
