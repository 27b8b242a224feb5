// GLFW: a window (the viewer's, or a hidden one as a headless fallback that needs an X display).
#include "renderer/gl/gl.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "data/error.h"
#include "renderer/gl/context_backends.h"

namespace easel::gl::detail {
namespace {

// GLFW reports failures through a callback; keep the last message for the exception.
std::string& lastGlfwError() {
  static std::string message;
  return message;
}

void onGlfwError(int code, const char* description) {
  lastGlfwError() = std::string(description ? description : "?") + " (GLFW error " +
                    std::to_string(code) + ")";
}

// glfwInit/glfwTerminate are process-wide: terminate when the last window is gone.
int g_windows = 0;

class GlfwContext final : public Context {
 public:
  static std::unique_ptr<Context> create(int width, int height, const std::string& title,
                                         bool visible) {
    std::unique_ptr<GlfwContext> ctx(new GlfwContext(width, height, title, visible));
    ctx->initialise(Backend::Glfw, visible ? "GLFW window" : "GLFW hidden window", false);
    return ctx;
  }

  ~GlfwContext() override {
    releaseIfCurrent();
    glfwDestroyWindow(window_);
    if (--g_windows == 0) glfwTerminate();
  }

  GLFWwindow* window() const override { return window_; }

 protected:
  void bind() override { glfwMakeContextCurrent(window_); }
  void unbind() override { glfwMakeContextCurrent(nullptr); }
  ProcAddress procAddress(const char* name) const override {
    return reinterpret_cast<ProcAddress>(glfwGetProcAddress(name));
  }

 private:
  GlfwContext(int width, int height, const std::string& title, bool visible) {
    if (width <= 0 || height <= 0) {
      throw Error("window size " + std::to_string(width) + "x" + std::to_string(height) +
                  " is not positive");
    }
    glfwSetErrorCallback(onGlfwError);
    lastGlfwError().clear();
    if (glfwInit() != GLFW_TRUE) throw Error("glfwInit failed: " + lastGlfwError());
    ++g_windows;
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, kDebugContext ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
      const std::string why = lastGlfwError();
      if (--g_windows == 0) glfwTerminate();
      throw Error("glfwCreateWindow(OpenGL 4.5 core) failed: " + why);
    }
  }

  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<Context> createGlfwContext(int width, int height, const std::string& title,
                                           bool visible) {
  return GlfwContext::create(width, height, title, visible);
}

}  // namespace easel::gl::detail
