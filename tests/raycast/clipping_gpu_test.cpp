// Clipping on the GPU raycaster against the CPU reference (the float bound of expect_close.h),
// with and without empty-space skipping, everything clipped away, and the shader variants.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/raycast/expect_close.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/raycast/scenes.h"
#include "tests/support/constant_volume.h"

namespace easel {
namespace {

using test::expectClose;
using GpuClipping = test::GpuTest;

Clipping obliqueCut(const Volume& v) {
  const glm::dvec3 c = v.worldBounds().centre();
  Clipping clip;
  // Off the voxel centres and the sample lattice, so float and double agree on which side
  // every sample lies (a sample within float rounding of a cut is the bound's isolated pixel).
  clip.planes = {{c + glm::dvec3(0.37, -0.21, 0.13), {0.6, -0.3, 0.74}},
                 {c + glm::dvec3(0.0, 9.3, 0.0), {0.1, -1.0, 0.2}}};
  clip.cropBox = CropBox{c - glm::dvec3(40.0, 40.0, 12.3), c + glm::dvec3(40.0, 40.0, 40.0)};
  return clip;
}

TEST_F(GpuClipping, PlanesAndCropBoxMatchTheReference) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 64);
  job.settings.clipping = obliqueCut(v);
  expectClose(job, test::kFloatBound, "clip-planes-box");
  job.settings.shading = true;
  job.camera.orthographic = true;
  expectClose(job, test::kFloatBound, "clip-planes-box-shaded-ortho");
}

TEST_F(GpuClipping, SkippingStaysExactUnderClipping) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 64);
  job.settings.clipping = obliqueCut(v);
  job.settings.emptySpaceSkipping = true;
  job.settings.skipBlock = 4;
  GpuRaycaster gpu;
  RaycastStats withSkip;
  const Image skipped = gpu.render(job, &withSkip);
  ASSERT_TRUE(withSkip.key.emptySpaceSkipping);
  job.settings.emptySpaceSkipping = false;
  RaycastStats without;
  const Image full = gpu.render(job, &without);
  EXPECT_LT(withSkip.samples, without.samples);
  EXPECT_LT(compareImages(skipped, full).maxError, 1e-6);
  EXPECT_LT(compareImages(skipped, renderReference(job)).rmse, test::kFloatBound.rmse);
}

TEST_F(GpuClipping, OnlyCropBoxOnlyPlanes) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 48);
  Clipping c = obliqueCut(v);
  job.settings.clipping.cropBox = c.cropBox;
  expectClose(job, test::kFloatBound, "crop-box-only");
  job.settings.clipping = {};
  job.settings.clipping.planes = c.planes;
  expectClose(job, test::kFloatBound, "clip-planes-only");
}

TEST_F(GpuClipping, EverythingClippedAwayIsTheBackground) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 32);
  const glm::dvec3 c = v.worldBounds().centre();
  job.settings.clipping.planes = {{c + glm::dvec3(200.0, 0.0, 0.0), {1.0, 0.0, 0.0}}};
  GpuRaycaster gpu;
  RaycastStats stats;
  const Image img = gpu.render(job, &stats);
  EXPECT_EQ(stats.samples, 0u);
  for (const auto& px : img.rgba) ASSERT_EQ(px, glm::vec4(job.settings.background));
}

// A constant 16^3 cube seen along +x with samples on the voxel centres (eye at x = -20, step
// 0.5 mm): the cuts below fall exactly on lattice samples, where float and double agree.
RenderJob latticeCubeJob(const Volume& v) {
  RenderJob job;
  job.volume = &v;
  job.lut = TransferFunction({{0.0, {1.0, 0.5, 0.25, 0.2}}, {2.0, {1.0, 0.5, 0.25, 0.2}}}).bake(16);
  job.camera.orthographic = true;
  job.camera.eye = {-20.0, 7.5, 7.5};
  job.camera.target = {0.0, 7.5, 7.5};
  job.camera.orthoHeight = 16.0;
  job.settings.width = job.settings.height = 16;
  job.settings.step = 0.5;
  job.settings.emptySpaceSkipping = false;
  job.settings.earlyTermination = 1.0;
  job.settings.background = {0.0, 0.0, 0.0, 0.0};
  job.settings.opacityCorrection = OpacityCorrection::PerSample;
  return job;
}

TEST_F(GpuClipping, PlanesThroughVoxelCentresAndTangentToTheBox) {
  const Volume v = test::constantVolume({16, 16, 16}, 1.0f);
  RenderJob job = latticeCubeJob(v);
  GpuRaycaster gpu;
  const Image plain = gpu.render(job);
  // Keep x <= 7, a plane of voxel centres: samples x = -0.5 .. 7, 16 of them (8 mm).
  job.settings.clipping.planes = {{{7.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}}};
  RaycastStats stats;
  const Image cut = gpu.render(job, &stats);
  EXPECT_EQ(stats.samples, 256u * 16u);
  for (const auto& px : cut.rgba) ASSERT_NEAR(px.a, 1.0 - std::pow(0.8, 8.0), 1e-5);
  EXPECT_LT(compareImages(cut, renderReference(job)).maxError, 1e-5);
  // Tangent to the entry face (keeps everything) and to the exit face (keeps its samples).
  job.settings.clipping.planes = {{{-0.5, 0.0, 0.0}, {1.0, 0.0, 0.0}}};
  EXPECT_LT(compareImages(gpu.render(job), plain).maxError, 1e-6);
  job.settings.clipping.planes = {{{15.5, 0.0, 0.0}, {1.0, 0.0, 0.0}}};
  gpu.render(job, &stats);
  EXPECT_EQ(stats.samples, 256u);
  // A crop box equal to the volume's box changes nothing.
  job.settings.clipping.planes.clear();
  job.settings.clipping.cropBox = CropBox{glm::dvec3(-0.5), glm::dvec3(15.5)};
  EXPECT_LT(compareImages(gpu.render(job), plain).maxError, 1e-6);
}

TEST_F(GpuClipping, ClipCodeIsCompiledOnlyWhenTheSceneClips) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 16);
  EXPECT_EQ(shaderKeyFor(job).defines().count("EASEL_CLIP"), 0u);
  job.settings.clipping.planes = {{v.worldBounds().centre(), {0.0, 0.0, 1.0}}};
  ShaderKey k = shaderKeyFor(job);
  EXPECT_EQ(k.defines().at("EASEL_CLIP_PLANES"), "1");
  EXPECT_EQ(k.defines().count("EASEL_CLIP_BOX"), 0u);
  EXPECT_NE(k.name().find("-clip1"), std::string::npos);
  job.settings.clipping.cropBox = CropBox{glm::dvec3(-1.0), glm::dvec3(1.0)};
  k = shaderKeyFor(job);
  EXPECT_EQ(k.defines().at("EASEL_CLIP_BOX"), "1");
  GpuRaycaster gpu;
  gpu.render(job);
  job.settings.clipping.planes[0].point.z += 1.0;  // dragging a plane: same program
  gpu.render(job);
  EXPECT_EQ(gpu.compiledVariants().size(), 1u);
}

}  // namespace
}  // namespace easel
