#include "renderer/raycast/frame_output.h"

#include <chrono>
#include <limits>

#include "data/camera.h"

namespace easel {

CameraRays cameraRays(const Camera& camera, int width, int height) {
  const CameraBasis b = cameraBasis(camera);
  const double h = viewPlaneHeight(camera);
  const double aspect = double(width) / double(height);
  return {glm::vec4(glm::vec3(camera.eye), 1.0f), glm::vec4(glm::vec3(b.right * (h * aspect)), 0.0f),
          glm::vec4(glm::vec3(b.up * h), 0.0f), glm::vec4(glm::vec3(b.forward), 0.0f)};
}

FrameOutput::FrameOutput(std::string what) : what_(std::move(what)) {
  counter_ = gl::Buffer::create(sizeof(std::uint32_t), nullptr,
                                GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT,
                                what_ + " sample counter");
}

void FrameOutput::bind(int width, int height) {
  if (!colour_ || width != width_ || height != height_) {
    colour_ = gl::Texture();  // free the old images before allocating (GPU budget)
    depth_ = gl::Texture();
    const std::size_t px = std::size_t(width) * height;
    colour_ = gl::Texture::create2D(GL_RGBA32F, width, height, px * 16,
                                    what_ + " colour image (RGBA32F)");
    depth_ = gl::Texture::create2D(GL_R32F, width, height, px * 4, what_ + " depth image (R32F)");
    width_ = width;
    height_ = height;
  }
  const std::uint32_t zero = 0;
  glNamedBufferSubData(counter_.id(), 0, sizeof(zero), &zero);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, counter_.id());
  glBindImageTexture(0, colour_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  glBindImageTexture(1, depth_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
}

void FrameOutput::clear(const glm::vec4& background) {
  const float inf = std::numeric_limits<float>::infinity();
  glClearTexImage(colour_.id(), 0, GL_RGBA, GL_FLOAT, &background[0]);
  glClearTexImage(depth_.id(), 0, GL_RED, GL_FLOAT, &inf);
}

double FrameOutput::dispatch() {
  const auto t0 = std::chrono::steady_clock::now();
  glDispatchCompute(GLuint((width_ + 7) / 8), GLuint((height_ + 7) / 8), 1);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Image FrameOutput::readBack() const {
  Image img(width_, height_);
  img.depth.resize(std::size_t(width_) * height_);
  glGetTextureImage(colour_.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(img.rgba.size() * 16),
                    img.rgba.data());
  glGetTextureImage(depth_.id(), 0, GL_RED, GL_FLOAT, GLsizei(img.depth.size() * 4),
                    img.depth.data());
  gl::checkError(("reading back the " + what_ + " images").c_str());
  return img;
}

std::uint32_t FrameOutput::samples() const {
  std::uint32_t n = 0;
  glGetNamedBufferSubData(counter_.id(), 0, sizeof(n), &n);
  return n;
}

}  // namespace easel
