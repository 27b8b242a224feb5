// EGL backends: the device platform (EGL_EXT_platform_device) and Mesa's surfaceless platform.
// Both render to no surface (EGL_KHR_surfaceless_context); all drawing goes to FBOs and images.
#define EGL_NO_X11  // keep Xlib out of this translation unit
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "data/error.h"
#include "renderer/gl/context_backends.h"

namespace easel::gl::detail {
namespace {

std::string eglErrorString(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "EGL error 0x" + std::to_string(e);
  }
}

std::string lastEglError(const char* call) { return std::string(call) + " failed: " +
                                                    eglErrorString(eglGetError()); }

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + n, name)) {
    const bool startOk = p == list || p[-1] == ' ';
    const bool endOk = p[n] == '\0' || p[n] == ' ';
    if (startOk && endOk) return true;
  }
  return false;
}

template <typename Fn>
Fn eglProc(const char* name) {
  return reinterpret_cast<Fn>(eglGetProcAddress(name));
}

// eglInitialize is not reference counted (EGL 1.5 without EGL_KHR_display_reference), and
// eglGetPlatformDisplay returns the same display for the same device: count our users so that
// destroying one context does not terminate a display another one still uses.
std::map<EGLDisplay, int>& displayUsers() {
  static std::map<EGLDisplay, int> users;
  return users;
}

class EglContext final : public Context {
 public:
  // Takes an initialised display (counted in displayUsers) and creates a 4.5 core context on it.
  // On failure releases the display and throws.
  static std::unique_ptr<Context> create(EGLDisplay display, Backend backend,
                                         const std::string& label, bool software) {
    std::unique_ptr<EglContext> ctx(new EglContext(display));
    ctx->createNative();
    ctx->initialise(backend, label, software);
    return ctx;
  }

  ~EglContext() override {
    releaseIfCurrent();
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    if (--displayUsers()[display_] == 0) {
      displayUsers().erase(display_);
      eglTerminate(display_);
    }
  }

 protected:
  void bind() override {
    if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
      throw Error(lastEglError("eglMakeCurrent"));
    }
  }
  void unbind() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  ProcAddress procAddress(const char* name) const override {
    return reinterpret_cast<ProcAddress>(eglGetProcAddress(name));
  }

 private:
  explicit EglContext(EGLDisplay display) : display_(display) {}

  void createNative() {
    const char* ext = eglQueryString(display_, EGL_EXTENSIONS);
    if (!hasExtension(ext, "EGL_KHR_surfaceless_context")) {
      throw Error("display lacks EGL_KHR_surfaceless_context");
    }
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw Error(lastEglError("eglBindAPI(OpenGL)"));
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!hasExtension(ext, "EGL_KHR_no_config_context")) {
      const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint count = 0;
      if (eglChooseConfig(display_, want, &config, 1, &count) != EGL_TRUE || count < 1) {
        throw Error("no EGL config renders OpenGL (" + eglErrorString(eglGetError()) + ")");
      }
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                              EGL_CONTEXT_MINOR_VERSION, 5,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_CONTEXT_OPENGL_DEBUG, kDebugContext ? EGL_TRUE : EGL_FALSE,
                              EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT) {
      throw Error(lastEglError("eglCreateContext(OpenGL 4.5 core)"));
    }
  }

  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

// Initialises `display` and counts it; throws with the reason.
void initialiseDisplay(EGLDisplay display, const std::string& what) {
  if (display == EGL_NO_DISPLAY) throw Error(what + ": " + lastEglError("eglGetPlatformDisplay"));
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    throw Error(what + ": " + lastEglError("eglInitialize"));
  }
  ++displayUsers()[display];
}

const char* clientExtensions() {
  // Needs EGL_EXT_client_extensions; NULL (with EGL_BAD_DISPLAY) means none.
  const char* ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (ext == nullptr) eglGetError();
  return ext;
}

}  // namespace

std::unique_ptr<Context> createEglDeviceContext() {
  const char* client = clientExtensions();
  for (const char* need : {"EGL_EXT_device_enumeration", "EGL_EXT_device_query",
                           "EGL_EXT_platform_device"}) {
    if (!hasExtension(client, need)) throw Error(std::string("EGL lacks ") + need);
  }
  auto queryDevices = eglProc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto queryDeviceString = eglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  auto platformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!queryDevices || !queryDeviceString || !platformDisplay) {
    throw Error("EGL device functions not found by eglGetProcAddress");
  }
  EGLint count = 0;
  if (queryDevices(0, nullptr, &count) != EGL_TRUE) throw Error(lastEglError("eglQueryDevicesEXT"));
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (count == 0 || queryDevices(count, devices.data(), &count) != EGL_TRUE) {
    throw Error("no EGL devices");
  }
  devices.resize(static_cast<std::size_t>(count));

  struct Candidate {
    EGLDeviceEXT device;
    bool software;
    std::string name;
  };
  std::vector<Candidate> hardware, software;
  for (std::size_t i = 0; i < devices.size(); ++i) {
    const char* ext = queryDeviceString(devices[i], EGL_EXTENSIONS);
    const bool isSoftware = hasExtension(ext, "EGL_MESA_device_software");
    const char* file = hasExtension(ext, "EGL_EXT_device_drm")
                           ? queryDeviceString(devices[i], EGL_DRM_DEVICE_FILE_EXT)
                           : nullptr;
    std::string name = "device " + std::to_string(i);
    if (file != nullptr) name += std::string(" (") + file + ")";
    (isSoftware ? software : hardware).push_back({devices[i], isSoftware, name});
  }
  // Hardware first; Mesa's software device only when nothing else works.
  hardware.insert(hardware.end(), software.begin(), software.end());
  std::string failures;
  for (const Candidate& c : hardware) {
    try {
      EGLDisplay display = platformDisplay(EGL_PLATFORM_DEVICE_EXT, c.device, nullptr);
      initialiseDisplay(display, c.name);
      return EglContext::create(display, Backend::EglDevice, "EGL " + c.name, c.software);
    } catch (const Error& e) {
      failures += (failures.empty() ? "" : "; ") + c.name + ": " + e.what();
    }
  }
  throw Error("no EGL device gave a context: " + failures);
}

std::unique_ptr<Context> createEglSurfacelessContext() {
  if (!hasExtension(clientExtensions(), "EGL_MESA_platform_surfaceless")) {
    throw Error("EGL lacks EGL_MESA_platform_surfaceless");
  }
  auto platformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!platformDisplay) throw Error("eglGetPlatformDisplayEXT not found");
  EGLDisplay display = platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  initialiseDisplay(display, "surfaceless display");
  return EglContext::create(display, Backend::EglSurfaceless, "EGL surfaceless", false);
}

}  // namespace easel::gl::detail
