#pragma once
// A rendered float image (linear RGBA, premultiplied by nothing: colour over background) with an
// optional per-pixel depth (ray distance in mm to the first sample where accumulated opacity
// reaches 0.5; +inf where it never does). 8-bit quantisation happens only when writing files.
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec4.hpp>

namespace easel {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<glm::vec4> rgba;  // row 0 is the top row
  std::vector<float> depth;     // empty or width*height

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(std::size_t(w) * h, glm::vec4(0.0f)) {}
  glm::vec4& at(int x, int y) { return rgba[std::size_t(y) * width + x]; }
  const glm::vec4& at(int x, int y) const { return rgba[std::size_t(y) * width + x]; }
};

// Round-to-nearest 8-bit quantisation of a clamped channel.
inline std::uint8_t toUnorm8(float v) {
  v = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
  return std::uint8_t(v * 255.0f + 0.5f);
}

// Error statistics between two images of equal size, over RGB in [0,1].
struct ImageError {
  double rmse = 0.0;
  double maxError = 0.0;
  double fractionOver1of255 = 0.0;  // pixels whose largest channel error exceeds 1/255
};
ImageError compareImages(const Image& a, const Image& b);

}  // namespace easel
