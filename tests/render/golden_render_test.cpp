// Golden images of the built-in phantoms. Each golden is also checked against the CPU reference,
// so that a golden can never lock a bug in: the reference is the authority, the golden catches
// any change at all.
#include <gtest/gtest.h>

#include "renderer/frame_setup.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/golden.h"

namespace easel {
namespace {

struct GoldenCase {
  const char* name;
  const char* phantom;
  const char* preset;
  Kernel kernel;
  bool shading;
};

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

class PhantomGolden : public test::GpuTest, public ::testing::WithParamInterface<GoldenCase> {};

TEST_P(PhantomGolden, MatchesGoldenAndReference) {
  const GoldenCase& c = GetParam();
  Scene scene;
  VolumeEntry e;
  e.phantom = c.phantom;
  e.phantomOptions.dims = {80, 80, 80};
  e.transferFunction = c.preset;
  scene.volumes.push_back(e);
  scene.render.width = scene.render.height = 128;
  scene.render.kernel = c.kernel;
  scene.render.shading = c.shading;
  scene.render.background = {0.1, 0.1, 0.15, 1.0};
  Frame frame = prepareFrame(scene);

  GpuRaycaster gpu;
  const Image image = gpu.render(frame.job);
  const Image reference = renderReference(frame.job);
  const ImageError err = compareImages(image, reference);
  RecordProperty("rmse_vs_reference", std::to_string(err.rmse));
  EXPECT_LT(err.rmse, 1e-3) << c.name;
  EXPECT_LT(err.maxError, 3.0 / 255.0) << c.name;
  EXPECT_LT(err.fractionOver1of255, 0.002) << c.name;
  EXPECT_TRUE(test::matchesGolden(image, c.name));
}

INSTANTIATE_TEST_SUITE_P(
    Phantoms, PhantomGolden,
    ::testing::Values(
        GoldenCase{"torso-soft-tissue-shaded", "torso", "ct-soft-tissue", Kernel::Trilinear, true},
        GoldenCase{"torso-bone", "torso", "ct-bone", Kernel::Trilinear, false},
        GoldenCase{"vessels-tricubic", "vessels", "ct-vessels", Kernel::TricubicBSpline, false},
        GoldenCase{"partial-volume-nearest", "partial-volume", "ct-bone", Kernel::Nearest,
                   false}),
    [](const auto& p) {
      std::string n = p.param.name;
      for (char& ch : n)
        if (ch == '-') ch = '_';
      return n;
    });

}  // namespace
}  // namespace easel
