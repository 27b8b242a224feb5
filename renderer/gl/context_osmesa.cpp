// OSMesa: Mesa's off-screen software context, the last headless resort.
#include "renderer/gl/gl.h"  // before osmesa.h: glad's types replace <GL/gl.h>'s

#include <GL/osmesa.h>

#include <vector>

#include "data/error.h"
#include "renderer/gl/context_backends.h"

namespace easel::gl::detail {
namespace {

class OsMesaContext final : public Context {
 public:
  static std::unique_ptr<Context> create() {
    std::unique_ptr<OsMesaContext> ctx(new OsMesaContext());
    ctx->initialise(Backend::OsMesa, "OSMesa", true);
    return ctx;
  }

  ~OsMesaContext() override {
    releaseIfCurrent();
    OSMesaDestroyContext(context_);
  }

 protected:
  void bind() override {
    // OSMesa needs a colour buffer to be current; Easel draws into FBOs, so 1x1 is enough.
    if (OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1) != GL_TRUE) {
      throw Error("OSMesaMakeCurrent failed");
    }
  }
  void unbind() override { OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }
  ProcAddress procAddress(const char* name) const override {
    return reinterpret_cast<ProcAddress>(OSMesaGetProcAddress(name));
  }

 private:
  OsMesaContext() {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 24,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4,
                           OSMESA_CONTEXT_MINOR_VERSION, 5,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) throw Error("OSMesaCreateContextAttribs(4.5 core) failed");
  }

  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> pixel_ = std::vector<unsigned char>(4);
};

}  // namespace

std::unique_ptr<Context> createOsMesaContext() { return OsMesaContext::create(); }

}  // namespace easel::gl::detail
