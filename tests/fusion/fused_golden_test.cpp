// Golden images of fused scenes, each also checked against the brute-force CPU reference so a
// golden never locks a bug in: the reference is the authority, the golden catches any change.
#include <gtest/gtest.h>

#include "data/scene/scene.h"
#include "fusion/render/fused_frame.h"
#include "fusion/render/fused_raycaster.h"
#include "fusion/render/fused_reference.h"
#include "tests/fusion/fused_scenes.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"
#include "tests/support/golden.h"

namespace easel {
namespace {

using FusedGolden = test::GpuTest;

void expectGolden(const FusedJob& job, const std::string& name) {
  FusedRaycaster gpu;
  const Image image = gpu.render(job);
  const ImageError e = compareImages(image, renderFusedReference(job));
  ::testing::Test::RecordProperty("rmse_vs_reference", std::to_string(e.rmse));
  EXPECT_LT(e.rmse, 1e-4) << name;
  EXPECT_LT(e.maxError, 8e-3) << name;
  EXPECT_LE(e.fractionOver1of255, 0.001) << name;
  EXPECT_TRUE(test::matchesGolden(image, name));
}

TEST_F(FusedGolden, PhantomDemoScene) {
  Scene scene = loadScene(test::sourceRoot() / "scenes/fused-phantoms.json");
  scene.render.width = scene.render.height = 128;
  expectGolden(prepareFusedFrame(scene).job, "fused-phantoms");
}

TEST_F(FusedGolden, OverlappingVolumesWithAnOpaqueMesh) {
  test::FusedScene s = test::overlappingBlobs(128);
  const Mesh rod = test::boxMesh({-12.0, -15.0, -40.0}, {6.0, 3.0, 40.0});
  s.job.meshes.push_back({&rod, {0.3, 0.9, 0.4}, "rod"});
  s.job.settings.shading = true;
  expectGolden(s.job, "fused-blobs-mesh-shaded");
}

}  // namespace
}  // namespace easel
