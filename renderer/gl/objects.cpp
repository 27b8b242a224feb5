// RAII GL objects, the live allocation registry and the GPU memory budget.
#include "renderer/gl/objects.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <utility>

#include "data/error.h"
#include "renderer/gl/context.h"

namespace easel::gl {
namespace {

// Keyed by a creation counter, so iteration order is creation order.
struct Registry {
  std::map<int, Allocation> live;
  int next = 0;
  std::size_t bytes = 0;
  std::size_t budget = 0;
};
Registry& registry() {
  static Registry r;
  return r;
}

int registerAllocation(std::string kind, std::string label, std::size_t bytes) {
  Registry& r = registry();
  const int id = r.next++;
  r.live.emplace(id, Allocation{std::move(kind), std::move(label), bytes});
  r.bytes += bytes;
  return id;
}

void unregisterAllocation(int id) {
  if (id < 0) return;
  Registry& r = registry();
  auto it = r.live.find(id);
  if (it == r.live.end()) return;
  r.bytes -= it->second.bytes;
  r.live.erase(it);
}

std::string formatBytes(std::size_t bytes) {
  char mib[32];
  std::snprintf(mib, sizeof mib, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return std::to_string(bytes) + " bytes (" + mib + ")";
}

const char* errorName(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    default: return "unknown GL error";
  }
}

void requireContext(const std::string& what) {
  if (currentContext() == nullptr) {
    throw Error(what + ": no current GL context (create one with gl::createHeadlessContext)");
  }
}

// Errors left by earlier calls would be blamed on this allocation otherwise. Bounded: without a
// context some dispatch tables keep returning the same value.
void clearErrors() {
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
}

void checkBudget(const std::string& what, std::size_t bytes) {
  const Registry& r = registry();
  if (r.budget != 0 && r.bytes + bytes > r.budget) {
    throw LimitError(what + " needs " + formatBytes(bytes) + ", but " + formatBytes(r.bytes) +
                     " are live and the GPU budget is " + formatBytes(r.budget) +
                     " (--gpu-budget)");
  }
}

// After glCreate*/storage: out-of-memory is a LimitError, anything else a plain Error.
void checkAllocation(const std::string& what, std::size_t bytes, const std::function<void()>& undo) {
  const GLenum e = glGetError();
  if (e == GL_NO_ERROR) return;
  undo();
  if (e == GL_OUT_OF_MEMORY) {
    throw LimitError(what + ": GL_OUT_OF_MEMORY allocating " + formatBytes(bytes));
  }
  throw Error(what + ": " + errorName(e) + " during allocation");
}

}  // namespace

std::vector<Allocation> liveAllocations() {
  std::vector<Allocation> out;
  for (const auto& [id, a] : registry().live) out.push_back(a);
  return out;
}
std::size_t liveAllocationBytes() { return registry().bytes; }
void setGpuBudget(std::size_t bytes) { registry().budget = bytes; }
std::size_t gpuBudget() { return registry().budget; }

void checkError(const char* what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw Error(std::string(what) + ": " + errorName(e));
}

// ---- Texture ----

namespace {

struct TextureRequest {
  GLenum target;
  const char* kind;
  const char* limitName;
  GLenum limitEnum;
  int dims[3];
  int dimCount;
};

struct Allocated {
  GLuint id;
  int registryId;
};

Allocated allocateTexture(const TextureRequest& req, GLenum internalFormat, std::size_t bytes,
                          std::string label) {
  std::string what = std::string(req.kind) + " '" + label + "' (";
  for (int i = 0; i < req.dimCount; ++i) what += (i ? "x" : "") + std::to_string(req.dims[i]);
  what += ")";
  requireContext(what);
  GLint limit = 0;
  glGetIntegerv(req.limitEnum, &limit);
  for (int i = 0; i < req.dimCount; ++i) {
    if (req.dims[i] <= 0) throw Error(what + ": dimensions must be positive");
    // Checked here because GL would only say GL_INVALID_VALUE.
    if (req.dims[i] > limit) {
      throw LimitError(what + ": size " + std::to_string(req.dims[i]) + " exceeds " +
                       req.limitName + " = " + std::to_string(limit));
    }
  }
  checkBudget(what, bytes);
  clearErrors();
  GLuint id = 0;
  glCreateTextures(req.target, 1, &id);
  const auto& d = req.dims;
  switch (req.dimCount) {
    case 1: glTextureStorage1D(id, 1, internalFormat, d[0]); break;
    case 2: glTextureStorage2D(id, 1, internalFormat, d[0], d[1]); break;
    default: glTextureStorage3D(id, 1, internalFormat, d[0], d[1], d[2]); break;
  }
  checkAllocation(what, bytes, [&] { glDeleteTextures(1, &id); });
  glObjectLabel(GL_TEXTURE, id, -1, label.c_str());
  return {id, registerAllocation(req.kind, std::move(label), bytes)};
}

}  // namespace

Texture Texture::create3D(GLenum internalFormat, int w, int h, int d, std::size_t bytes,
                          std::string label) {
  const Allocated a = allocateTexture({GL_TEXTURE_3D, "texture3d", "GL_MAX_3D_TEXTURE_SIZE",
                                       GL_MAX_3D_TEXTURE_SIZE, {w, h, d}, 3},
                                      internalFormat, bytes, std::move(label));
  Texture t;
  t.id_ = a.id;
  t.registryId_ = a.registryId;
  return t;
}

Texture Texture::create2D(GLenum internalFormat, int w, int h, std::size_t bytes,
                          std::string label) {
  const Allocated a = allocateTexture({GL_TEXTURE_2D, "texture2d", "GL_MAX_TEXTURE_SIZE",
                                       GL_MAX_TEXTURE_SIZE, {w, h, 1}, 2},
                                      internalFormat, bytes, std::move(label));
  Texture t;
  t.id_ = a.id;
  t.registryId_ = a.registryId;
  return t;
}

Texture Texture::create1D(GLenum internalFormat, int w, std::size_t bytes, std::string label) {
  const Allocated a = allocateTexture({GL_TEXTURE_1D, "texture1d", "GL_MAX_TEXTURE_SIZE",
                                       GL_MAX_TEXTURE_SIZE, {w, 1, 1}, 1},
                                      internalFormat, bytes, std::move(label));
  Texture t;
  t.id_ = a.id;
  t.registryId_ = a.registryId;
  return t;
}

Texture::~Texture() {
  if (id_ != 0) glDeleteTextures(1, &id_);
  unregisterAllocation(registryId_);
}

Texture::Texture(Texture&& o) noexcept
    : id_(std::exchange(o.id_, 0)), registryId_(std::exchange(o.registryId_, -1)) {}

Texture& Texture::operator=(Texture&& o) noexcept {
  if (this != &o) {
    Texture old(std::move(*this));  // frees what this held
    id_ = std::exchange(o.id_, 0);
    registryId_ = std::exchange(o.registryId_, -1);
  }
  return *this;
}

// ---- Buffer ----

void writeBuffer(Buffer& buffer, const void* data, std::size_t bytes, const std::string& label) {
  const std::size_t storage = std::max<std::size_t>(bytes, 16);
  if (!buffer || buffer.size() < storage) {
    buffer = Buffer();  // free the old one first (GPU budget)
    buffer = Buffer::create(storage, nullptr, GL_DYNAMIC_STORAGE_BIT, label);
  }
  if (data && bytes > 0) glNamedBufferSubData(buffer.id(), 0, GLsizeiptr(bytes), data);
}

Buffer Buffer::create(std::size_t bytes, const void* data, GLbitfield flags, std::string label) {
  const std::string what = "buffer '" + label + "' (" + std::to_string(bytes) + " bytes)";
  requireContext(what);
  if (bytes == 0) throw Error(what + ": size must be positive");
  checkBudget(what, bytes);
  clearErrors();
  GLuint id = 0;
  glCreateBuffers(1, &id);
  glNamedBufferStorage(id, static_cast<GLsizeiptr>(bytes), data, flags);
  checkAllocation(what, bytes, [&] { glDeleteBuffers(1, &id); });
  glObjectLabel(GL_BUFFER, id, -1, label.c_str());
  Buffer b;
  b.id_ = id;
  b.bytes_ = bytes;
  b.registryId_ = registerAllocation("buffer", std::move(label), bytes);
  return b;
}

Buffer::~Buffer() {
  if (id_ != 0) glDeleteBuffers(1, &id_);
  unregisterAllocation(registryId_);
}

Buffer::Buffer(Buffer&& o) noexcept
    : id_(std::exchange(o.id_, 0)),
      bytes_(std::exchange(o.bytes_, 0)),
      registryId_(std::exchange(o.registryId_, -1)) {}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    Buffer old(std::move(*this));
    id_ = std::exchange(o.id_, 0);
    bytes_ = std::exchange(o.bytes_, 0);
    registryId_ = std::exchange(o.registryId_, -1);
  }
  return *this;
}

// ---- Program ----

Program::~Program() {
  if (id_ != 0) glDeleteProgram(id_);
}

Program::Program(Program&& o) noexcept : id_(std::exchange(o.id_, 0)) {}

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    Program old(std::move(*this));
    id_ = std::exchange(o.id_, 0);
  }
  return *this;
}

void FramebufferDeleter::operator()(GLuint id) const { glDeleteFramebuffers(1, &id); }
void VertexArrayDeleter::operator()(GLuint id) const { glDeleteVertexArrays(1, &id); }

Framebuffer createFramebuffer(const std::string& label) {
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  if (id == 0) throw Error("glCreateFramebuffers failed (" + label + ")");
  glObjectLabel(GL_FRAMEBUFFER, id, -1, label.c_str());
  return Framebuffer(id);
}

VertexArray createVertexArray(const std::string& label) {
  GLuint id = 0;
  glCreateVertexArrays(1, &id);
  if (id == 0) throw Error("glCreateVertexArrays failed (" + label + ")");
  glObjectLabel(GL_VERTEX_ARRAY, id, -1, label.c_str());
  return VertexArray(id);
}

}  // namespace easel::gl
