#include <gtest/gtest.h>

#include "renderer/raycast/shader_key.h"

namespace easel {
namespace {

TEST(ShaderKey, DefinesOnlyWhatTheSettingsUse) {
  RenderSettings s;
  s.kernel = Kernel::Trilinear;
  s.shading = false;
  s.emptySpaceSkipping = false;
  const auto d = shaderKeyFor(s).defines();
  EXPECT_EQ(d.size(), 1u);
  EXPECT_TRUE(d.count("KERNEL_TRILINEAR"));
  s.shading = true;
  s.emptySpaceSkipping = true;
  s.kernel = Kernel::TricubicBSpline;
  const ShaderKey k = shaderKeyFor(s);
  EXPECT_EQ(k.defines().size(), 3u);
  EXPECT_EQ(k.name(), "raycast-tricubic-shaded-skip");
  EXPECT_FALSE(k == shaderKeyFor(RenderSettings{}));
}

}  // namespace
}  // namespace easel
