#include "fusion/abuffer/fragment_pool.h"

#include <algorithm>
#include <cstdio>

#include "data/error.h"

namespace easel {

namespace {

std::string mib(std::size_t bytes) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f MiB", double(bytes) / (1024.0 * 1024.0));
  return b;
}

}  // namespace

FragmentPool::FragmentPool(std::size_t maxBytes) {
  GLint64 block = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block);
  std::size_t cap = std::size_t(std::max<GLint64>(block, 0));
  if (maxBytes > 0 && maxBytes < cap) {
    cap = maxBytes;
    capIsSetting_ = true;
  }
  // Fragment indices are 32-bit and 0xffffffff ends a list.
  maxFragments_ = std::min<std::size_t>(cap / kFragmentBytes, 0xfffffffeu);
  if (maxFragments_ == 0)
    throw LimitError("the A-buffer pool cap of " + std::to_string(cap) +
                     " bytes holds no fragment (" + std::to_string(kFragmentBytes) +
                     " bytes each)");
  state_ = gl::Buffer::create(8, nullptr, GL_DYNAMIC_STORAGE_BIT, "A-buffer pool counter");
}

std::size_t FragmentPool::grownCapacity(std::size_t needed) const {
  if (needed > maxFragments_)
    throw LimitError(
        "the A-buffer needs " + std::to_string(needed) + " fragments (" +
        mib(needed * kFragmentBytes) + ") for this frame, more than its cap of " +
        std::to_string(maxFragments_) + " (" + mib(maxFragments_ * kFragmentBytes) + ", " +
        (capIsSetting_ ? std::string("the A-buffer pool limit setting")
                       : std::string("GL_MAX_SHADER_STORAGE_BLOCK_SIZE of this GPU")) +
        "); render a smaller image, fewer or coarser meshes (tube sides), or raise the limit");
  std::size_t c = std::max<std::size_t>(capacity_, 1);
  while (c < needed) c = std::min(c * 2, maxFragments_);
  return c;
}

void FragmentPool::reserve(std::size_t fragments) {
  if (fragments <= capacity_) return;
  const std::size_t c = grownCapacity(fragments);
  fragments_ = gl::Buffer();  // free the old pool first (GPU budget)
  capacity_ = 0;
  fragments_ = gl::Buffer::create(c * kFragmentBytes, nullptr, 0,
                                  "A-buffer fragment pool (" + std::to_string(c) + " fragments)");
  capacity_ = c;
}

void FragmentPool::begin(int width, int height) {
  if (!heads_ || width != width_ || height != height_) {
    heads_ = gl::Texture();
    counts_ = gl::Texture();
    const std::size_t px = std::size_t(width) * std::size_t(height);
    heads_ = gl::Texture::create2D(GL_R32UI, width, height, px * 4, "A-buffer heads (R32UI)");
    counts_ =
        gl::Texture::create2D(GL_R32UI, width, height, px * 4, "A-buffer depth complexity (R32UI)");
    width_ = width;
    height_ = height;
  }
  const std::uint32_t end = 0xffffffffu, zero = 0;
  glClearTexImage(heads_.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &end);
  glClearTexImage(counts_.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  const std::uint32_t state[2] = {0, std::uint32_t(capacity_)};
  glNamedBufferSubData(state_.id(), 0, sizeof state, state);
  gl::checkError("clearing the A-buffer");
}

void FragmentPool::bind() const {
  glBindImageTexture(2, heads_.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glBindImageTexture(3, counts_.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 9, fragments_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 10, state_.id());
}

std::size_t FragmentPool::allocated() const {
  std::uint32_t n = 0;
  glGetNamedBufferSubData(state_.id(), 0, sizeof n, &n);
  return n;
}

std::vector<std::uint32_t> FragmentPool::readCounts() const {
  std::vector<std::uint32_t> c(std::size_t(width_) * std::size_t(height_));
  glGetTextureImage(counts_.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, GLsizei(c.size() * 4),
                    c.data());
  gl::checkError("reading the A-buffer depth complexity");
  return c;
}

}  // namespace easel
