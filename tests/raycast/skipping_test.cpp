// Empty-space skipping: far fewer samples, the same image.
#include <gtest/gtest.h>

#include "renderer/raycast/gpu_raycaster.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/raycast/scenes.h"

namespace easel {
namespace {

using Skipping = test::GpuTest;

TEST_F(Skipping, SkipsSamplesWithoutChangingTheImage) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v);
  // Only the bar (220) is visible: most of the box is empty under this TF.
  job.lut = TransferFunction({{190.0, {1, 0.8, 0.5, 0.0}}, {230.0, {1, 1, 1, 0.6}}}).bake(256);
  GpuRaycaster gpu;
  RaycastStats full, skipped;
  job.settings.emptySpaceSkipping = false;
  const Image a = gpu.render(job, &full);
  for (int block : {4, 8, 16}) {
    job.settings.emptySpaceSkipping = true;
    job.settings.skipBlock = block;
    const Image b = gpu.render(job, &skipped);
    const ImageError e = compareImages(a, b);
    std::printf("block %d: %llu of %llu samples, max diff %.2e\n", block,
                (unsigned long long)skipped.samples, (unsigned long long)full.samples,
                e.maxError);
    EXPECT_TRUE(skipped.key.emptySpaceSkipping) << "block " << block;
    EXPECT_LT(skipped.samples, full.samples / 2) << "block " << block;
    EXPECT_LE(e.maxError, 1.0 / 255.0) << "block " << block;
  }
}

TEST_F(Skipping, IsLeftOutWhenAlmostEveryBrickIsOccupied) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 32);
  // Opaque from value 0 on: every brick is occupied, so skipping cannot pay.
  job.lut = TransferFunction({{-1.0, {1, 1, 1, 0.05}}, {300.0, {1, 1, 1, 0.5}}}).bake(64);
  job.settings.emptySpaceSkipping = true;
  GpuRaycaster gpu;
  RaycastStats stats;
  const Image a = gpu.render(job, &stats);
  EXPECT_GT(stats.occupiedBrickFraction, kSkippingPaysBelow);
  EXPECT_FALSE(stats.key.emptySpaceSkipping);
  for (const auto& alloc : gl::liveAllocations())
    EXPECT_EQ(alloc.label.find("occupancy"), std::string::npos) << alloc.label;
  job.settings.emptySpaceSkipping = false;
  EXPECT_EQ(compareImages(a, gpu.render(job)).maxError, 0.0);
}

TEST_F(Skipping, AFullyTransparentTfTakesNoSamples) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 32);
  job.lut = TransferFunction({{0.0, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 0}}}).bake(8);
  job.settings.emptySpaceSkipping = true;
  GpuRaycaster gpu;
  RaycastStats stats;
  const Image img = gpu.render(job, &stats);
  EXPECT_EQ(stats.samples, 0u);
  for (const auto& px : img.rgba) EXPECT_FLOAT_EQ(px.r, 0.05f);
}

}  // namespace
}  // namespace easel
