#pragma once
// Shared by the GL tests: which backends exist here, and one small compute job whose result is
// known exactly.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/gl/context.h"
#include "renderer/gl/objects.h"
#include "renderer/shader/compile.h"

namespace easel::gl::test {

inline bool haveDisplay() {
  const char* d = std::getenv("DISPLAY");
  return d != nullptr && *d != '\0';
}

#define EASEL_REQUIRE_DISPLAY()                                                           \
  if (!::easel::gl::test::haveDisplay()) {                                                \
    GTEST_SKIP() << "the glfw backend needs an X display: run under `xvfb-run -a` "       \
                    "(ctest runs it that way as easel_gl_tests.glfw_under_xvfb)";        \
  }

constexpr int kPatternSize = 16;
constexpr std::uint32_t kPatternSalt = 12345u;

inline std::uint32_t expectedPattern(std::uint32_t i) { return i * 2654435761u + kPatternSalt; }

// Runs shaders/test/pattern.comp.glsl on the current context and checks the SSBO and image it
// writes. Returns the number of mismatching values (0 = pass).
inline int runPatternAndCountMismatches() {
  const Program program = shader::buildCompute(
      "test/pattern.comp.glsl",
      {{"WIDTH", std::to_string(kPatternSize)}, {"PATTERN_SALT", std::to_string(kPatternSalt)}});
  const std::size_t n = kPatternSize * kPatternSize;
  const Buffer values = Buffer::create(n * 4, nullptr, GL_DYNAMIC_STORAGE_BIT, "test pattern ssbo");
  const Texture image =
      Texture::create2D(GL_R32UI, kPatternSize, kPatternSize, n * 4, "test pattern image");
  glUseProgram(program.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, values.id());
  glBindImageTexture(0, image.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
  glDispatchCompute(kPatternSize / 8, kPatternSize / 8, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  std::vector<std::uint32_t> fromBuffer(n), fromImage(n);
  glGetNamedBufferSubData(values.id(), 0, static_cast<GLsizeiptr>(n * 4), fromBuffer.data());
  glGetTextureImage(image.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
                    static_cast<GLsizei>(n * 4), fromImage.data());
  checkError("pattern dispatch and read-back");
  glUseProgram(0);
  int mismatches = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (fromBuffer[i] != expectedPattern(i)) ++mismatches;
    if (fromImage[i] != ~expectedPattern(i)) ++mismatches;
  }
  return mismatches;
}

}  // namespace easel::gl::test
