// Boundary-aware reconstruction on the GPU against the CPU reference (same support and voxel
// probabilities, same kernels; float against double), over its variants: shading (the wide
// kernel's gradient), the tent kernel, additive combination, one and eight features, skipping,
// non-finite voxels; the shader keys they compile; goldens of the sinus phantom.
#include <gtest/gtest.h>

#include <limits>

#include "data/phantom/sinus_phantom.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/classify/boundary_test_util.h"
#include "tests/raycast/expect_close.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"
#include "tests/support/golden.h"

namespace easel {
namespace {

using BoundaryGpu = test::GpuTest;

Volume sinusVolume(int n = 48, double noise = 10.0) {
  PhantomOptions o;
  o.dims = {n, n, n};
  o.psfSigma = 1.0;
  o.noiseHU = noise;
  return SinusPhantom(o).sample();
}

RenderJob sinusJob(const Volume& v, const TransferFunction& tf) {
  RenderJob job = test::boundaryJob(v, tf, Reconstruction::BoundaryAware, 64);
  job.camera = Camera::framing(v.worldBounds(), {0.4, 1.0, -0.3}, {0.0, 0.0, 1.0}, 35.0);
  job.settings.background = {0.05, 0.05, 0.1, 1.0};
  return job;
}

// The soft-tissue feature shows the most: give it more opacity than the scene does.
TransferFunction visibleShellTf(CombineRule rule = CombineRule::MaxOpacity) {
  return TransferFunction({test::airWidget(), test::softWidget(0.15), test::boneWidget(0.05)}, rule,
                          "shell");
}

TEST_F(BoundaryGpu, MatchesTheReference) {
  const Volume v = sinusVolume();
  for (bool shading : {false, true})
    for (WideKernel kernel : {WideKernel::Gaussian, WideKernel::Tent})
      for (int footprint : {3, 4}) {
        RenderJob job = sinusJob(v, visibleShellTf());
        job.settings.shading = shading;
        job.settings.boundaryAware.wideKernel = kernel;
        job.settings.boundaryAware.footprint = footprint;
        test::expectClose(job, test::kFloatBound,
                          std::string(wideKernelName(kernel)) + std::to_string(footprint) +
                              (shading ? "-shaded" : ""));
      }
}

TEST_F(BoundaryGpu, AdditiveOneFeatureAndNoSkipping) {
  const Volume v = sinusVolume();
  RenderJob additive = sinusJob(v, visibleShellTf(CombineRule::Additive));
  additive.settings.emptySpaceSkipping = false;
  test::expectClose(additive, test::kFloatBound, "additive-noskip");
  Widget bone = test::boneWidget();
  bone.role = WidgetRole::Classifier;
  const TransferFunction one({test::airWidget(), test::softWidget(0.15), bone},
                             CombineRule::MaxOpacity);
  test::expectClose(sinusJob(v, one), test::kFloatBound, "one-feature");
}

TEST_F(BoundaryGpu, EightFeaturesReadBothTextureGroups) {
  const TransferFunction tf = test::eightFeatureTf(150.0, CombineRule::MaxOpacity);
  // Nested shells of 0, 150, ..., 1050 HU.
  const Volume v = test::filledVolume({40, 40, 40}, [](int i, int j, int k) {
    const double r = glm::length(glm::dvec3(i, j, k) - 19.5);
    return float(150 * std::min(7, int(r / 2.5)));
  });
  RenderJob job = sinusJob(v, tf);
  EXPECT_EQ(shaderKeyFor(job).defines().at("BA_FEATURES"), "8");
  test::expectClose(job, test::kFloatBound, "eight-features");
}

TEST_F(BoundaryGpu, NonFiniteVoxelsAreTransparentAsInTheReference) {
  const Volume v = sinusVolume(32, 0.0);
  const Volume f = test::filledVolume({32, 32, 32}, [&](int i, int j, int k) {
    return (i == 16 && j > 8) ? std::numeric_limits<float>::quiet_NaN() : float(v.value(i, j, k));
  });
  test::expectClose(sinusJob(f, visibleShellTf()), test::kFloatBound, "nan-voxels");
}

// A function over (value, gradient magnitude): each feature's visual reads its own gradient.
TEST_F(BoundaryGpu, OverGradientMagnitudeMatchesTheReference) {
  Widget flat = test::softWidget(0.15);
  flat.shape = WidgetShape::Rectangle;
  flat.axes = WidgetAxes::ValueGradient;
  flat.p = {-150.0, 200.0, 0.0, 40.0};
  const TransferFunction tf({test::airWidget(), flat, test::boneWidget(0.05)},
                            CombineRule::MaxOpacity);
  const Volume v = sinusVolume();
  for (bool shading : {false, true}) {
    RenderJob job = sinusJob(v, tf);
    job.settings.shading = shading;
    EXPECT_EQ(shaderKeyFor(job).defines().count("TF_USES_GRADIENT"), 1u);
    test::expectClose(job, test::kFloatBound, shading ? "gradient-shaded" : "gradient");
  }
}

TEST(BoundaryShaderKey, CompilesOnlyWhatTheFrameUses) {
  const Volume v = sinusVolume(16, 0.0);
  RenderJob job = sinusJob(v, visibleShellTf());
  ShaderKey k = shaderKeyFor(job);
  EXPECT_EQ(k.tfSource, TfSource::FeatureTables);
  EXPECT_EQ(k.name(), "raycast-trilinear-boundary2-skip-persample");
  auto d = k.defines();
  EXPECT_EQ(d.at("BOUNDARY_AWARE"), "1");
  EXPECT_EQ(d.at("BA_FEATURES"), "2");
  EXPECT_EQ(d.count("BA_WIDE_TENT"), 0u);
  EXPECT_EQ(d.count("SPATIAL_CONDITIONS"), 0u);
  job.settings.boundaryAware.wideKernel = WideKernel::Tent;
  EXPECT_EQ(shaderKeyFor(job).defines().count("BA_WIDE_TENT"), 1u);
  EXPECT_EQ(shaderKeyFor(job).defines().count("BA_FOOTPRINT_4"), 0u);
  job.settings.boundaryAware.footprint = 4;
  EXPECT_EQ(shaderKeyFor(job).name(), "raycast-trilinear-boundary2-tent-wide4-skip-persample");
  job.settings.reconstruction = Reconstruction::Standard;
  EXPECT_EQ(shaderKeyFor(job).defines().count("BOUNDARY_AWARE"), 0u);
}

// The sinus scene both ways: the standard one shows the false shell around the air core.
TEST_F(BoundaryGpu, SinusGoldens) {
  for (Reconstruction r : {Reconstruction::Standard, Reconstruction::BoundaryAware}) {
    Scene scene = sceneForInput((test::sourceRoot() / "scenes/sinus.json").string());
    scene.volumes[0].phantomOptions.dims = {64, 64, 64};
    scene.render.width = scene.render.height = 128;
    scene.render.reconstruction = r;
    scene.render.shading = true;
    Frame frame = prepareFrame(scene);
    frame.job.camera =
        Camera::framing(frame.volume->worldBounds(), {0.3, 1.0, -0.4}, {0.0, 0.0, 1.0}, 30.0);
    const std::string what = std::string("sinus-") + reconstructionName(r);
    GpuRaycaster gpu;
    const Image image = gpu.render(frame.job);
    const ImageError err = compareImages(image, renderReference(frame.job));
    std::printf("[%s] rmse %.2e max %.2e over-1/255 %.4f\n", what.c_str(), err.rmse, err.maxError,
                err.fractionOver1of255);
    EXPECT_LT(err.rmse, 1e-3) << what;
    EXPECT_LT(err.fractionOver1of255, 0.002) << what;
    EXPECT_TRUE(test::matchesGolden(image, what));
  }
}

}  // namespace
}  // namespace easel
