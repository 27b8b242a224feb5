#pragma once
// The one way Easel code sees OpenGL: glad2's 4.5 core loader, generated at build time
// (renderer/gl/gl.cmake). Never include <GL/gl.h> or link libGL: the entry points are loaded per
// backend when a gl::Context is made current.
#include <glad/gl.h>
