#pragma once
// Internal to renderer/gl: one factory per backend. Each returns a current, checked context or
// throws easel::Error saying why this backend cannot provide one.
#include <memory>
#include <string>

#include "renderer/gl/context.h"

namespace easel::gl::detail {

std::unique_ptr<Context> createEglDeviceContext();
std::unique_ptr<Context> createEglSurfacelessContext();
std::unique_ptr<Context> createOsMesaContext();
std::unique_ptr<Context> createGlfwContext(int width, int height, const std::string& title,
                                           bool visible);

// Debug builds ask the backends for a debug context (KHR_debug messages reach stderr).
#ifdef NDEBUG
inline constexpr bool kDebugContext = false;
#else
inline constexpr bool kDebugContext = true;
#endif

}  // namespace easel::gl::detail
