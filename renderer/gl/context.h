#pragma once
// OpenGL 4.5 core contexts behind one interface. Headless order for Backend::Auto:
// EGL device platform (a hardware device preferred over Mesa's software device), then EGL
// surfaceless, then OSMesa. EASEL_GL_BACKEND=egl-device|egl-surfaceless|osmesa|glfw overrides.
// GL entry points are (re)loaded through the backend's own getProcAddress whenever a context is
// made current: pointers loaded under one backend are stale under another.
#include <memory>
#include <string>

namespace easel::gl {

enum class Backend { Auto, EglDevice, EglSurfaceless, OsMesa, Glfw };
const char* backendName(Backend b);
Backend parseBackend(const std::string& name);  // throws easel::Error listing valid names

class Context {
 public:
  virtual ~Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  virtual void makeCurrent() = 0;
  Backend backend() const { return backend_; }
  // "llvmpipe (LLVM 15.0.6, 256 bits) / EGL device (software)" etc.
  const std::string& description() const { return description_; }
  bool isSoftware() const { return software_; }

 protected:
  Context() = default;
  Backend backend_ = Backend::Auto;
  std::string description_;
  bool software_ = false;
};

// A headless context (4.5 core, compute shaders required). Throws easel::Error naming every
// backend tried and why it failed.
std::unique_ptr<Context> createHeadlessContext(Backend backend = Backend::Auto);

}  // namespace easel::gl
