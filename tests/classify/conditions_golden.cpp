#include "tests/classify/conditions_golden.h"

#include <gtest/gtest.h>

#include "renderer/frame_setup.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/support/golden.h"

namespace easel::test {

void expectConditionGoldens(const Scene& input, const std::string& name) {
  Scene scene = input;
  scene.render.width = scene.render.height = 128;
  scene.render.background = {0.1, 0.1, 0.15, 1.0};
  Frame frame = prepareFrame(scene);
  const SpatialConditions rules = frame.transferFunction.conditions;
  ASSERT_FALSE(rules.empty()) << name << ": the scene's function has no spatial conditions";
  struct Variant {
    const char* suffix;
    bool conditioned;
    DeEmphasis mode;
  };
  GpuRaycaster gpu;
  for (const Variant v :
       {Variant{"plain", false, DeEmphasis::Opacity}, Variant{"opacity", true, DeEmphasis::Opacity},
        Variant{"saturation", true, DeEmphasis::Saturation}}) {
    SpatialConditions c = v.conditioned ? rules : SpatialConditions{};
    c.mode = v.mode;
    setSpatialConditions(frame, c);
    const std::string what = name + "-" + v.suffix;
    const Image image = gpu.render(frame.job);
    const ImageError err = compareImages(image, renderReference(frame.job));
    ::testing::Test::RecordProperty(what + "_rmse", std::to_string(err.rmse));
    std::printf("[%s] rmse %.2e max %.2e over-1/255 %.4f\n", what.c_str(), err.rmse, err.maxError,
                err.fractionOver1of255);
    EXPECT_LT(err.rmse, 1e-3) << what;
    EXPECT_LT(err.maxError, 4.0 / 255.0) << what;
    EXPECT_LT(err.fractionOver1of255, 0.002) << what;
    EXPECT_TRUE(matchesGolden(image, what));
  }
}

}  // namespace easel::test
