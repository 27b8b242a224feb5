// Backend selection and what every backend shares: loading the entry points per backend,
// checking for 4.5 core with compute shaders, the description string.
#include "renderer/gl/context.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include "data/error.h"
#include "renderer/gl/context_backends.h"
#include "renderer/gl/gl.h"
#include "renderer/gl/objects.h"

namespace easel::gl {
namespace {

// The context made current last through Context::makeCurrent(). A different backend's context
// is released before another is bound: EGL, GLX and OSMesa each keep their own notion of
// "current", and two of them current at once leaves the dispatch in an undefined state.
Context* g_current = nullptr;
// The context whose backend loaded the glad pointers last. A full gladLoadGL costs ~5 ms on
// llvmpipe (thousands of lookups), so making the same context current again skips it; any other
// context, even of the same backend, reloads.
const Context* g_loadedFor = nullptr;

constexpr Backend kAllBackends[] = {Backend::Auto, Backend::EglDevice, Backend::EglSurfaceless,
                                    Backend::OsMesa, Backend::Glfw};

bool looksLikeSoftwareRenderer(std::string_view renderer) {
  for (std::string_view s : {"llvmpipe", "softpipe", "swrast", "SwiftShader",
                             "Software Rasterizer", "lavapipe"}) {
    if (renderer.find(s) != std::string_view::npos) return true;
  }
  return false;
}

std::string glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

void GLAD_API_PTR debugCallback(GLenum source, GLenum type, GLuint /*id*/, GLenum severity,
                                GLsizei /*length*/, const GLchar* message,
                                const void* /*user*/) {
  // Only what a developer must see; Mesa's performance notes would drown it. Compiler messages
  // come back mapped to file(line) in compileCompute's exception instead.
  if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
  if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH) {
    std::fprintf(stderr, "GL debug: %s\n", message);
  }
}

}  // namespace

const char* backendName(Backend b) {
  switch (b) {
    case Backend::Auto: return "auto";
    case Backend::EglDevice: return "egl-device";
    case Backend::EglSurfaceless: return "egl-surfaceless";
    case Backend::OsMesa: return "osmesa";
    case Backend::Glfw: return "glfw";
  }
  return "?";
}

Backend parseBackend(const std::string& name) {
  std::string valid;
  for (Backend b : kAllBackends) {
    if (name == backendName(b)) return b;
    valid += valid.empty() ? "" : "|";
    valid += backendName(b);
  }
  throw Error("unknown GL backend '" + name + "' (valid: " + valid + ")");
}

Context::~Context() {
  if (g_current == this) g_current = nullptr;
  if (g_loadedFor == this) g_loadedFor = nullptr;  // a later context may reuse this address
}

void Context::releaseIfCurrent() {
  if (g_current == this) {
    unbind();
    g_current = nullptr;
  }
}

bool Context::isCurrent() const { return g_current == this; }

Context* currentContext() { return g_current; }

void Context::makeCurrent() {
  if (g_current != nullptr && g_current != this && g_current->backend_ != backend_) {
    g_current->unbind();
    g_current = nullptr;
  }
  bind();
  g_current = this;
  if (g_loadedFor == this) return;
  // Not once per process: the previous context may have loaded another backend's pointers.
  g_loadedFor = nullptr;
  const auto load = [](void* self, const char* name) -> GLADapiproc {
    return static_cast<const Context*>(self)->procAddress(name);
  };
  if (gladLoadGLUserPtr(load, this) == 0) {
    throw Error(std::string(backendName(backend_)) +
                ": loading the OpenGL entry points failed (glGetString(GL_VERSION) unavailable)");
  }
  g_loadedFor = this;
}

namespace {

bool hasExtension(const char* name) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
    if (e && std::strcmp(e, name) == 0) return true;
  }
  return false;
}

// Free video memory where the driver tells it (NVIDIA, AMD), in bytes; 0 where it does not
// (Mesa, llvmpipe). Read without generating GL errors on drivers that lack the extensions.
std::size_t freeDeviceMemory() {
  constexpr GLenum kNvxAvailableKiB = 0x9049;  // GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX
  constexpr GLenum kAtiTextureFreeKiB = 0x87FC;  // TEXTURE_FREE_MEMORY_ATI
  GLint kib[4] = {0, 0, 0, 0};
  if (hasExtension("GL_NVX_gpu_memory_info")) glGetIntegerv(kNvxAvailableKiB, kib);
  else if (hasExtension("GL_ATI_meminfo")) glGetIntegerv(kAtiTextureFreeKiB, kib);
  return kib[0] > 0 ? std::size_t(kib[0]) * 1024 : 0;
}

}  // namespace

void Context::initialise(Backend backend, const std::string& backendLabel, bool softwareHint) {
  backend_ = backend;
  makeCurrent();
  const std::string version = glString(GL_VERSION);
  const std::string renderer = glString(GL_RENDERER);
  GLint major = 0, minor = 0, profile = 0, flags = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
  major_ = major;
  minor_ = minor;
  if (major * 10 + minor < 45) {
    throw Error(std::string(backendName(backend)) + ": OpenGL 4.5 required, got '" + version +
                "' (" + renderer + ")");
  }
  if ((profile & GL_CONTEXT_CORE_PROFILE_BIT) == 0) {
    throw Error(std::string(backendName(backend)) + ": not a core profile context ('" + version +
                "')");
  }
  GLint invocations = 0;
  glGetIntegerv(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS, &invocations);
  if (glDispatchCompute == nullptr || invocations <= 0) {
    throw Error(std::string(backendName(backend)) + ": compute shaders unavailable (" +
                renderer + ")");
  }
  software_ = softwareHint || looksLikeSoftwareRenderer(renderer);
  description_ = renderer + " / " + backendLabel + (software_ ? " (software)" : "");
  // Without --gpu-budget, a driver that reports its free memory bounds what Easel allocates, so
  // an oversized volume is refused by name (LimitError) before the driver fails or swaps.
  if (gpuBudget() == 0) setGpuBudget(freeDeviceMemory());
  if ((flags & GL_CONTEXT_FLAG_DEBUG_BIT) != 0) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(debugCallback, nullptr);
  }
}

std::unique_ptr<Context> createHeadlessContext(Backend backend) {
  if (backend == Backend::Auto) {
    if (const char* env = std::getenv("EASEL_GL_BACKEND"); env != nullptr && *env != '\0') {
      try {
        backend = parseBackend(env);
      } catch (const Error& e) {
        throw Error(std::string("EASEL_GL_BACKEND: ") + e.what());
      }
    }
  }
  std::vector<Backend> order;
  if (backend == Backend::Auto) {
    order = {Backend::EglDevice, Backend::EglSurfaceless, Backend::OsMesa};
  } else {
    order = {backend};
  }
  std::string failures;
  for (Backend b : order) {
    try {
      switch (b) {
        case Backend::EglDevice: return detail::createEglDeviceContext();
        case Backend::EglSurfaceless: return detail::createEglSurfacelessContext();
        case Backend::OsMesa: return detail::createOsMesaContext();
        case Backend::Glfw: return detail::createGlfwContext(64, 64, "easel (hidden)", false);
        case Backend::Auto: break;
      }
    } catch (const Error& e) {
      failures += std::string("\n  ") + backendName(b) + ": " + e.what();
    }
  }
  throw Error("no OpenGL 4.5 core context with compute shaders could be created; tried:" +
              failures);
}

std::unique_ptr<Context> createWindowContext(int width, int height, const std::string& title,
                                             bool visible) {
  return detail::createGlfwContext(width, height, title, visible);
}

}  // namespace easel::gl
