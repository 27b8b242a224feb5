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
  Classification classification = Classification::Post;
  TfEvaluation evaluation = TfEvaluation::Table;
};

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

class PhantomGolden : public test::GpuTest, public ::testing::WithParamInterface<GoldenCase> {};

TEST_P(PhantomGolden, MatchesGoldenAndReference) {
  const GoldenCase& c = GetParam();
  Scene scene;
  VolumeEntry e;
  e.phantom = c.phantom;
  e.phantomOptions.dims = {80, 80, 80};
  // CT angiography: the vessel preset is meant for contrast-enhanced blood.
  e.phantomOptions.contrast = std::string(c.preset) == "ct-vessels";
  e.transferFunction = c.preset;
  scene.volumes.push_back(e);
  scene.render.width = scene.render.height = 128;
  scene.render.kernel = c.kernel;
  scene.render.shading = c.shading;
  scene.render.background = {0.1, 0.1, 0.15, 1.0};
  scene.render.classification = c.classification;
  scene.render.tfEvaluation = c.evaluation;
  if (c.classification == Classification::PreIntegrated) scene.render.step = 1.0;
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
                   false},
        // One per remaining preset (each preset above has one already).
        GoldenCase{"torso-lung", "torso", "ct-lung", Kernel::Trilinear, false},
        GoldenCase{"torso-skin-shaded", "torso", "ct-skin", Kernel::Trilinear, true},
        GoldenCase{"torso-vessels", "torso", "ct-vessels", Kernel::Trilinear, true},
        GoldenCase{"torso-mr-default", "torso", "mr-default", Kernel::Trilinear, false},
        GoldenCase{"torso-ramp", "torso", "ramp", Kernel::Trilinear, false},
        // The other classification paths.
        GoldenCase{"torso-vessels-preintegrated", "torso", "ct-vessels", Kernel::Trilinear,
                   false, Classification::PreIntegrated},
        GoldenCase{"torso-soft-tissue-preclassified", "torso", "ct-soft-tissue",
                   Kernel::Trilinear, false, Classification::Pre},
        GoldenCase{"vessels-analytic", "vessels", "ct-vessels", Kernel::Trilinear, true,
                   Classification::Post, TfEvaluation::Analytic}),
    [](const auto& p) {
      std::string n = p.param.name;
      for (char& ch : n)
        if (ch == '-') ch = '_';
      return n;
    });

}  // namespace
}  // namespace easel
