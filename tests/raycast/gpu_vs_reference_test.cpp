// Whole frames from the GPU raycaster against the CPU reference, with stated bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "data/error.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/raycast/expect_close.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/raycast/scenes.h"
#include "tests/support/constant_volume.h"

namespace easel {
namespace {

using test::expectClose;

using GpuVsReference = test::GpuTest;

// Bounds: float vs double arithmetic, and rays whose first or last sample falls on the other
// side of the box face in float, contribute isolated pixels; everything else is ~1e-5.
TEST_F(GpuVsReference, Trilinear) {
  const Volume v = test::blobVolume();
  expectClose(test::blobJob(v), {1e-3, 2e-2, 0.002}, "trilinear");
}

TEST_F(GpuVsReference, TrilinearOn16BitSnormData) {
  const Volume v = test::blobVolume(VoxelType::I16);
  expectClose(test::blobJob(v), {1e-3, 2e-2, 0.002}, "trilinear-int16");
}

TEST_F(GpuVsReference, Nearest) {
  const Volume v = test::blobVolume(VoxelType::U8);
  RenderJob job = test::blobJob(v);
  job.settings.kernel = Kernel::Nearest;
  expectClose(job, {1e-3, 2e-2, 0.002}, "nearest");
}

TEST_F(GpuVsReference, TricubicShaded) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 64);
  job.settings.kernel = Kernel::TricubicBSpline;
  job.settings.shading = true;
  expectClose(job, {2e-3, 3e-2, 0.005}, "tricubic-shaded");
}

TEST_F(GpuVsReference, PerSampleOpacityCorrection) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v);
  job.settings.opacityCorrection = OpacityCorrection::PerSample;
  expectClose(job, {1e-3, 2e-2, 0.002}, "trilinear-per-sample-opacity");
}

TEST_F(GpuVsReference, TrilinearShadedOrthographic) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v);
  job.settings.shading = true;
  job.camera.orthographic = true;
  expectClose(job, {1e-3, 2e-2, 0.002}, "trilinear-shaded-ortho");
}

TEST_F(GpuVsReference, DepthMatchesTheReference) {
  const Volume v = test::blobVolume();
  const RenderJob job = test::blobJob(v, 64);
  GpuRaycaster gpu;
  const Image g = gpu.render(job);
  const Image r = renderReference(job);
  int both = 0, disagree = 0;
  for (std::size_t i = 0; i < g.depth.size(); ++i) {
    if (std::isinf(g.depth[i]) != std::isinf(r.depth[i])) ++disagree;
    if (std::isinf(g.depth[i]) || std::isinf(r.depth[i])) continue;
    ++both;
    EXPECT_NEAR(g.depth[i], r.depth[i], job.worldStep() * 1.01);
  }
  EXPECT_GT(both, 100);
  EXPECT_LE(disagree, int(g.depth.size() / 200));
}

TEST_F(GpuVsReference, ConstantSlabGivesBeerLambertOnTheGpu) {
  const Volume v = test::constantVolume({16, 16, 16}, 1.0f);
  RenderJob job;
  job.volume = &v;
  job.lut = TransferFunction({{0.0, {1, 1, 1, 0.2}}, {2.0, {1, 1, 1, 0.2}}}).bake(8);
  job.camera.orthographic = true;
  job.camera.eye = {-20.25, 7.5, 7.5};
  job.camera.target = {0.0, 7.5, 7.5};
  job.camera.orthoHeight = 8.0;
  job.settings.width = job.settings.height = 8;
  job.settings.earlyTermination = 1.0;
  job.settings.background = {0, 0, 0, 0};
  GpuRaycaster gpu;
  const Image img = gpu.render(job);
  const double expected = 1.0 - std::exp(std::log(0.8) * 16.0);
  for (const auto& px : img.rgba) EXPECT_NEAR(px.a, expected, 1e-5);
}

TEST_F(GpuVsReference, NonFiniteVoxelsAreTransparentOnTheGpu) {
  Volume v = test::blobVolume();
  for (std::size_t i = 0; i < v.voxelCount(); i += 3)
    v.as<float>()[i] = (i % 2) ? std::numeric_limits<float>::quiet_NaN()
                               : std::numeric_limits<float>::infinity();
  v.invalidateStatistics();
  RenderJob job = test::blobJob(v, 48);
  GpuRaycaster gpu;
  const Image g = gpu.render(job);
  const Image r = renderReference(job);
  for (const auto& px : g.rgba)
    for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(px[c]));
  EXPECT_LT(compareImages(g, r).maxError, 2e-2);
}

TEST_F(GpuVsReference, ProgramsAreCompiledOncePerKey) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 16);
  GpuRaycaster gpu;
  gpu.render(job);
  gpu.render(job);
  EXPECT_EQ(gpu.compiledVariants().size(), 1u);
  job.settings.shading = true;
  gpu.render(job);
  EXPECT_EQ(gpu.compiledVariants(),
            (std::vector<std::string>{"raycast-trilinear", "raycast-trilinear-shaded"}));
}

}  // namespace
}  // namespace easel

namespace easel {
namespace {

TEST_F(GpuVsReference, VolumeBeyondTheTextureLimitIsRefusedNamingTheLimit) {
  Volume v({2049, 2, 2}, VoxelType::U8);
  RenderJob job = test::blobJob(v, 8);
  GpuRaycaster gpu;
  try {
    gpu.render(job);
    FAIL() << "a 2049-voxel axis must exceed GL_MAX_3D_TEXTURE_SIZE here";
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("GL_MAX_3D_TEXTURE_SIZE"), std::string::npos)
        << e.what();
  }
}

TEST_F(GpuVsReference, AOneVoxelThickVolumeRendersLikeTheReference) {
  Volume v({24, 24, 1}, VoxelType::F32);
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i) v.setStored(i, j, 0, 10.0 * i);
  RenderJob job = test::blobJob(v, 32);
  job.camera = Camera::framing(v.worldBounds(), {0.2, 0.1, 1.0}, {0.0, 1.0, 0.0}, 30.0);
  GpuRaycaster gpu;
  EXPECT_LT(compareImages(gpu.render(job), renderReference(job)).maxError, 2e-2);
}

}  // namespace
}  // namespace easel
