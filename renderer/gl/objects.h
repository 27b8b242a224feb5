#pragma once
// Move-only RAII owners of GL objects (GL 4.5 direct state access). Copy is deleted, the id is
// zeroed on move, the object is deleted in the destructor. Every buffer and texture registers its
// size and purpose in a live registry, so `--explain` reports what the GPU actually holds.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "renderer/gl/gl.h"

namespace easel::gl {

struct Allocation {
  std::string kind;   // "texture3d", "buffer", ...
  std::string label;  // why it exists, e.g. "volume 0 voxels (R16)"
  std::size_t bytes = 0;
};
// Live GPU allocations made through these wrappers, in creation order.
std::vector<Allocation> liveAllocations();
std::size_t liveAllocationBytes();

// GPU memory budget in bytes (0 = unlimited, the default). Software GL has no memory query, so
// this is a setting (--gpu-budget): an allocation that would take liveAllocationBytes() above it
// throws easel::LimitError naming the budget, the live bytes and the request, before any GL call.
void setGpuBudget(std::size_t bytes);
std::size_t gpuBudget();

class Texture {
 public:
  Texture() = default;
  // glCreateTextures(target) + glTextureStorage{1,2,3}D; label and bytes go to the registry.
  // One mip level. Throws easel::LimitError when a dimension exceeds the GL limit (naming it and
  // the request, checked before calling GL), when the budget would be exceeded, or on
  // GL_OUT_OF_MEMORY; easel::Error on other GL errors (e.g. a bad format).
  static Texture create3D(GLenum internalFormat, int w, int h, int d, std::size_t bytes,
                          std::string label);
  static Texture create2D(GLenum internalFormat, int w, int h, std::size_t bytes,
                          std::string label);
  static Texture create1D(GLenum internalFormat, int w, std::size_t bytes, std::string label);
  ~Texture();
  Texture(Texture&& o) noexcept;
  Texture& operator=(Texture&& o) noexcept;
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  GLuint id_ = 0;
  int registryId_ = -1;
};

class Buffer {
 public:
  Buffer() = default;
  // glCreateBuffers + glNamedBufferStorage(bytes, data, flags). Budget and GL_OUT_OF_MEMORY
  // throw easel::LimitError.
  static Buffer create(std::size_t bytes, const void* data, GLbitfield flags, std::string label);
  ~Buffer();
  Buffer(Buffer&& o) noexcept;
  Buffer& operator=(Buffer&& o) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  GLuint id() const { return id_; }
  std::size_t size() const { return bytes_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  GLuint id_ = 0;
  std::size_t bytes_ = 0;
  int registryId_ = -1;
};
// A dynamic-storage buffer that grows to fit `bytes` (at least 16: SSBOs must not be empty) and
// is rewritten from `data` when that is not null; for per-frame contents.
void writeBuffer(Buffer& buffer, const void* data, std::size_t bytes, const std::string& label);


// A linked program. Compilation and link errors throw easel::Error with the driver log mapped
// back to `file(line)` of the .glsl sources (see shader/assembler.h).
class Program {
 public:
  Program() = default;
  explicit Program(GLuint id) : id_(id) {}
  ~Program();
  Program(Program&& o) noexcept;
  Program& operator=(Program&& o) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  GLuint id_ = 0;
};

// Owner of a GL name that holds no memory of its own (framebuffers, vertex arrays): move-only,
// deleted by `Deleter` in the destructor.
template <class Deleter>
class UniqueName {
 public:
  UniqueName() = default;
  explicit UniqueName(GLuint id) : id_(id) {}
  ~UniqueName() {
    if (id_ != 0) Deleter{}(id_);
  }
  UniqueName(UniqueName&& o) noexcept : id_(o.id_) { o.id_ = 0; }
  UniqueName& operator=(UniqueName&& o) noexcept {
    if (this != &o) {
      UniqueName old(std::move(*this));
      id_ = o.id_;
      o.id_ = 0;
    }
    return *this;
  }
  UniqueName(const UniqueName&) = delete;
  UniqueName& operator=(const UniqueName&) = delete;
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  GLuint id_ = 0;
};

struct FramebufferDeleter {
  void operator()(GLuint id) const;
};
struct VertexArrayDeleter {
  void operator()(GLuint id) const;
};
using Framebuffer = UniqueName<FramebufferDeleter>;
using VertexArray = UniqueName<VertexArrayDeleter>;
// glCreateFramebuffers / glCreateVertexArrays, labelled for debuggers.
Framebuffer createFramebuffer(const std::string& label);
VertexArray createVertexArray(const std::string& label);

// Throws easel::Error if glGetError reports anything, naming `what`.
void checkError(const char* what);

}  // namespace easel::gl
