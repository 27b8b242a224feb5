// Every headless backend (and GLFW under an X display) gives a 4.5 core context that runs compute.
#include <cstdio>
#include <cstdlib>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "data/error.h"
#include "tests/renderer/gl_test_support.h"

namespace easel::gl {
namespace {

using test::runPatternAndCountMismatches;

// Restores an environment variable when the test ends, whatever happens.
class EnvGuard {
 public:
  explicit EnvGuard(const char* name) : name_(name) {
    const char* v = std::getenv(name);
    had_ = v != nullptr;
    if (had_) value_ = v;
  }
  ~EnvGuard() {
    if (had_) {
      ::setenv(name_, value_.c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }

 private:
  const char* name_;
  bool had_ = false;
  std::string value_;
};

// Creates a context of `backend`, checks 4.5 core and runs the pattern compute shader.
void checkBackend(Backend backend) {
  const auto ctx = createHeadlessContext(backend);
  ASSERT_NE(ctx, nullptr);
  EXPECT_EQ(ctx->backend(), backend);
  EXPECT_TRUE(ctx->isCurrent());
  EXPECT_GE(ctx->glMajor() * 10 + ctx->glMinor(), 45) << ctx->description();
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  EXPECT_GE(major * 10 + minor, 45);
  EXPECT_FALSE(ctx->description().empty());
  std::printf("[ context  ] %s: %s\n", backendName(backend), ctx->description().c_str());
  ::testing::Test::RecordProperty("gl_renderer", ctx->description());
  EXPECT_EQ(runPatternAndCountMismatches(), 0) << ctx->description();
}

TEST(GlBackend, EglDevice) { checkBackend(Backend::EglDevice); }
TEST(GlBackend, EglSurfaceless) { checkBackend(Backend::EglSurfaceless); }
TEST(GlBackend, OsMesa) { checkBackend(Backend::OsMesa); }
TEST(GlBackend, Glfw) {
  EASEL_REQUIRE_DISPLAY();
  checkBackend(Backend::Glfw);
}

TEST(GlContext, EglDevicePrefersHardwareAndFlagsSoftware) {
  const auto ctx = createHeadlessContext(Backend::EglDevice);
  // Mesa's software device is the only one on the CI machine; a GPU machine picks its GPU.
  const bool llvmpipe = ctx->description().find("llvmpipe") != std::string::npos;
  EXPECT_EQ(ctx->isSoftware(), llvmpipe) << ctx->description();
  EXPECT_EQ(ctx->description().find("(software)") != std::string::npos, ctx->isSoftware());
}

TEST(GlContext, TwoBackendsInOneProcessReloadEntryPoints) {
  // Pointers loaded through EGL are stale under OSMesa; alternate to prove each reload works.
  auto osmesa = createHeadlessContext(Backend::OsMesa);
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
  auto egl = createHeadlessContext(Backend::EglSurfaceless);
  EXPECT_TRUE(egl->isCurrent());
  EXPECT_FALSE(osmesa->isCurrent());
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
  osmesa->makeCurrent();
  EXPECT_NE(glGetString(GL_VERSION), nullptr);
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
  egl->makeCurrent();
  egl->makeCurrent();  // again: no reload needed, still working
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
  // One after another: the second is created after the first is gone.
  osmesa.reset();
  egl.reset();
  auto device = createHeadlessContext(Backend::EglDevice);
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
  device.reset();
  auto again = createHeadlessContext(Backend::OsMesa);
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
}

TEST(GlContext, TwoContextsOfOneEglDisplay) {
  // Both share the EGL display; destroying one must not terminate it under the other.
  auto a = createHeadlessContext(Backend::EglSurfaceless);
  auto b = createHeadlessContext(Backend::EglSurfaceless);
  a.reset();
  b->makeCurrent();
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
}

TEST(GlContext, AutoPicksTheFirstWorkingHeadlessBackend) {
  EnvGuard guard("EASEL_GL_BACKEND");
  ::unsetenv("EASEL_GL_BACKEND");
  const auto ctx = createHeadlessContext();
  EXPECT_EQ(ctx->backend(), Backend::EglDevice) << ctx->description();
}

TEST(GlContext, EnvironmentOverridesAuto) {
  EnvGuard guard("EASEL_GL_BACKEND");
  ::setenv("EASEL_GL_BACKEND", "osmesa", 1);
  EXPECT_EQ(createHeadlessContext()->backend(), Backend::OsMesa);
  // An explicit argument wins over the environment.
  EXPECT_EQ(createHeadlessContext(Backend::EglSurfaceless)->backend(), Backend::EglSurfaceless);
  ::setenv("EASEL_GL_BACKEND", "vulkan", 1);
  try {
    createHeadlessContext();
    FAIL() << "expected easel::Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("EASEL_GL_BACKEND"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'vulkan'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("egl-device|egl-surfaceless|osmesa|glfw"), std::string::npos) << msg;
  }
}

TEST(GlContext, FailureNamesTheBackendAndWhy) {
  EnvGuard guard("DISPLAY");
  ::unsetenv("DISPLAY");
  try {
    createHeadlessContext(Backend::Glfw);
    FAIL() << "expected easel::Error without DISPLAY";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("tried:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("glfw: glfwInit failed"), std::string::npos) << msg;
    EXPECT_NE(msg.find("DISPLAY"), std::string::npos) << msg;
  }
}

TEST(GlContext, BackendNamesRoundTrip) {
  for (Backend b : {Backend::Auto, Backend::EglDevice, Backend::EglSurfaceless, Backend::OsMesa,
                    Backend::Glfw}) {
    EXPECT_EQ(parseBackend(backendName(b)), b);
  }
  EXPECT_THROW(parseBackend("EGL"), Error);
  EXPECT_THROW(parseBackend(""), Error);
}

TEST(GlfwWindow, WindowContextHasAWindowAndSwaps) {
  EASEL_REQUIRE_DISPLAY();
  const auto ctx = createWindowContext(64, 48, "easel test", false);
  ASSERT_NE(ctx->window(), nullptr);
  EXPECT_EQ(ctx->backend(), Backend::Glfw);
  int w = 0, h = 0;
  glfwGetFramebufferSize(ctx->window(), &w, &h);
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 48);
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  unsigned char px[4] = {};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_NEAR(px[2], 191, 1);
  glfwSwapBuffers(ctx->window());
  checkError("clear, read and swap");
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
  // GLX (under GLFW) and EGL alternate in one process.
  const auto egl = createHeadlessContext(Backend::EglSurfaceless);
  EXPECT_EQ(egl->window(), nullptr);
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
  ctx->makeCurrent();
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
  glfwSwapBuffers(ctx->window());
  egl->makeCurrent();
  EXPECT_EQ(runPatternAndCountMismatches(), 0);
  EXPECT_THROW(createWindowContext(0, 10, "bad", false), Error);
}

}  // namespace
}  // namespace easel::gl
