#version 450
// Test shader that must fail to compile: the error is on line 5 of test/broken_lib.glsl, and the
// compile test checks that the driver's log is mapped back there.
#include "test/broken_lib.glsl"

layout(local_size_x = 1) in;

void main() { brokenHelper(); }
