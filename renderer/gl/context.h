#pragma once
// OpenGL 4.5 core contexts behind one interface. Headless order for Backend::Auto:
// EGL device platform (a hardware device preferred over Mesa's software device), then EGL
// surfaceless, then OSMesa. EASEL_GL_BACKEND=egl-device|egl-surfaceless|osmesa|glfw|auto overrides
// the order when the caller asks for Backend::Auto (an explicit backend argument wins).
// GL entry points are (re)loaded through the backend's own getProcAddress whenever another
// context is made current: pointers loaded under one backend are stale under another.
//
// Usage:
//   auto ctx = easel::gl::createHeadlessContext();   // current on return
//   ... GL calls ...
//   other->makeCurrent(); ctx->makeCurrent();        // switch; reloads entry points
// GL objects (objects.h) must be destroyed while their context is current, before the context.
#include <memory>
#include <string>

struct GLFWwindow;

namespace easel::gl {

enum class Backend { Auto, EglDevice, EglSurfaceless, OsMesa, Glfw };
const char* backendName(Backend b);  // "egl-device", ... as accepted by parseBackend
Backend parseBackend(const std::string& name);  // throws easel::Error listing valid names

class Context {
 public:
  virtual ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Makes this context current on the calling thread and loads the GL entry points through this
  // backend's getProcAddress, unless this very context loaded them last (a reload costs ~5 ms).
  // A current context of another backend is released first. Throws easel::Error on failure.
  void makeCurrent();
  bool isCurrent() const;
  Backend backend() const { return backend_; }
  // "llvmpipe (LLVM 15.0.6, 256 bits) / EGL device (software)" etc.
  const std::string& description() const { return description_; }
  bool isSoftware() const { return software_; }
  int glMajor() const { return major_; }
  int glMinor() const { return minor_; }
  // The GLFW window of a window context (createWindowContext or Backend::Glfw); null otherwise.
  virtual GLFWwindow* window() const { return nullptr; }

 protected:
  Context() = default;
  // Called by each backend's constructor once its context exists: makes it current, loads GL,
  // checks 4.5 core + compute, fills the description. Throws easel::Error.
  void initialise(Backend backend, const std::string& backendLabel, bool softwareHint);
  // Backend hooks. bind() makes the native context current; unbind() releases it.
  virtual void bind() = 0;
  virtual void unbind() = 0;
  using ProcAddress = void (*)();
  virtual ProcAddress procAddress(const char* name) const = 0;
  // Backends call this first in their destructor, while the native context still exists.
  void releaseIfCurrent();

  Backend backend_ = Backend::Auto;
  std::string description_;
  bool software_ = false;
  int major_ = 0;
  int minor_ = 0;
};

// The context made current last through makeCurrent() (or creation); null when none is.
Context* currentContext();

// A headless context (4.5 core, compute shaders required), current on return. Throws
// easel::Error naming every backend tried and why it failed.
std::unique_ptr<Context> createHeadlessContext(Backend backend = Backend::Auto);

// A GLFW window with a 4.5 core context (the viewer's), current on return. Drive it through
// window() (glfwSwapBuffers, glfwPollEvents, input callbacks). Throws easel::Error.
std::unique_ptr<Context> createWindowContext(int width, int height, const std::string& title,
                                             bool visible);

}  // namespace easel::gl
