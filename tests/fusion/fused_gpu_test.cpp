// The BSP raycaster and its brute-force GPU baseline against the brute-force CPU reference
// (same step, same rule), degenerate scenes, meshes, tree reuse, and what gets compiled.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>

#include "data/error.h"
#include "fusion/render/fused_raycaster.h"
#include "fusion/render/fused_reference.h"
#include "fusion/render/image_intermix.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "tests/fusion/fused_scenes.h"
#include "tests/raycast/gpu_fixture.h"

namespace easel {
namespace {

using FusedGpu = test::GpuTest;
using test::FusedScene;

struct Bound {
  double rmse, maxError, fractionOver;
};

// Float against double, and samples on a box face that float puts on the other side, leave
// isolated pixels. Measured on llvmpipe: rmse <= 4e-6, max <= 4e-4, no pixel over 1/255.
constexpr Bound kVolumeBound{1e-4, 8e-3, 0.001};

ImageError expectClose(const Image& gpu, const Image& ref, Bound b, const std::string& what) {
  const ImageError e = compareImages(gpu, ref);
  std::printf("[%s] rmse %.2e max %.2e over-1/255 %.4f\n", what.c_str(), e.rmse, e.maxError,
              e.fractionOver1of255);
  ::testing::Test::RecordProperty(what + "_rmse", std::to_string(e.rmse));
  EXPECT_LT(e.rmse, b.rmse) << what;
  EXPECT_LT(e.maxError, b.maxError) << what;
  EXPECT_LE(e.fractionOver1of255, b.fractionOver) << what;
  return e;
}

void expectBothModesMatchReference(const FusedJob& job, Bound b, const std::string& what) {
  FusedRaycaster gpu;
  const Image ref = renderFusedReference(job);
  expectClose(gpu.render(job), ref, b, what + "-bsp");
  expectClose(gpu.render(job, nullptr, FusionMode::BruteForce), ref, b, what + "-brute-force");
}

TEST_F(FusedGpu, OverlappingRotatedVolumesMatchTheReference) {
  FusedScene s = test::overlappingBlobs();
  expectBothModesMatchReference(s.job, kVolumeBound, "overlapping");
}

TEST_F(FusedGpu, SmallHighResolutionVolumeInsideALargeOne) {
  FusedScene s = test::nestedPhantoms();
  expectBothModesMatchReference(s.job, kVolumeBound, "nested");
}

TEST_F(FusedGpu, OrthographicShadedTricubicPerSample) {
  FusedScene s = test::overlappingBlobs(64);
  s.job.camera.orthographic = true;
  s.job.camera.orthoHeight = 90.0;
  s.job.settings.kernel = Kernel::TricubicBSpline;
  s.job.settings.shading = true;
  s.job.settings.opacityCorrection = OpacityCorrection::PerSample;
  expectBothModesMatchReference(s.job, kVolumeBound, "ortho-tricubic-shaded");
}

TEST_F(FusedGpu, NearestKernelWithWeights) {
  FusedScene s = test::overlappingBlobs(64);
  s.job.settings.kernel = Kernel::Nearest;
  s.job.volumes[0].weight = 0.3;
  expectBothModesMatchReference(s.job, kVolumeBound, "nearest-weighted");
}

TEST_F(FusedGpu, OneVolumeRendersAsTheSingleVolumeRaycaster) {
  FusedScene s = test::overlappingBlobs();
  s.job.volumes.resize(1);
  FusedRaycaster fused;
  GpuRaycaster single;
  RenderJob alone = s.job.volumeJob(0);
  alone.settings.emptySpaceSkipping = false;
  // Positions are formed in world space here and in index space there: float rounding only.
  expectClose(fused.render(s.job), single.render(alone), {2e-4, 8e-3, 0.001}, "one-volume");
}

TEST_F(FusedGpu, TwoIdenticalVolumesAreOneRegion) {
  FusedScene s;
  test::smallSettings(s.job);
  s.add(test::blobVolume(), glm::dmat4(1.0), test::tintedTf({0.9, 0.5, 0.2}));
  s.add(test::blobVolume(), glm::dmat4(1.0), test::tintedTf({0.2, 0.6, 1.0}));
  s.frame();
  FusedRaycaster gpu;
  FusedStats st;
  const Image img = gpu.render(s.job, &st);
  EXPECT_EQ(st.regions, 1);
  EXPECT_EQ(st.key.combos, (std::vector<std::uint32_t>{3u}));
  expectClose(img, renderFusedReference(s.job), kVolumeBound, "identical");
}

TEST_F(FusedGpu, VolumeOneVoxelThick) {
  FusedScene s = test::overlappingBlobs();
  Volume slab({40, 36, 1}, VoxelType::F32);
  for (int j = 0; j < 36; ++j)
    for (int i = 0; i < 40; ++i) slab.setStored(i, j, 0, 150.0 + 2.0 * i);
  slab.setGeometry({1.0, 1.0, 1.5}, {-20.0, -18.0, 2.0}, glm::dmat3(1.0));
  s.add(std::move(slab), test::rigid(40.0, {1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}),
        test::tintedTf({0.2, 1.0, 0.3}, 0.6));
  expectBothModesMatchReference(s.job, kVolumeBound, "one-voxel-thick");
}

TEST_F(FusedGpu, VolumeFarOutsideTheViewChangesNothing) {
  FusedScene s = test::overlappingBlobs();
  FusedRaycaster gpu;
  const Image withoutFar = gpu.render(s.job);
  s.add(test::blobVolume(), test::rigid(10.0, {0, 0, 1}, {4000.0, 0.0, 0.0}),
        test::tintedTf({1.0, 1.0, 1.0}, 0.9));
  FusedStats st;
  const Image withFar = gpu.render(s.job, &st);
  EXPECT_EQ(st.visibleVolumes, 3);
  EXPECT_LT(compareImages(withFar, withoutFar).maxError, 1e-6);
}

TEST_F(FusedGpu, TreeIsRebuiltOnlyWhenABoxChanges) {
  FusedScene s = test::overlappingBlobs(32);
  FusedRaycaster gpu;
  FusedStats st;
  gpu.render(s.job, &st);
  EXPECT_TRUE(st.bspRebuilt);
  s.job.camera.eye += glm::dvec3(30.0, -20.0, 15.0);  // the camera moves: same tree
  gpu.render(s.job, &st);
  EXPECT_FALSE(st.bspRebuilt);
  EXPECT_EQ(st.bspMilliseconds, 0.0);
  s.job.settings.shading = true;  // settings change the shader, not the boxes
  gpu.render(s.job, &st);
  EXPECT_FALSE(st.bspRebuilt);
  s.volumes[1]->voxelToWorld = test::rigid(5.0, {0, 0, 1}, {2.0, 0, 0}) * s.volumes[1]->voxelToWorld;
  gpu.render(s.job, &st);
  EXPECT_TRUE(st.bspRebuilt);  // a transform changed
  // A TF that shows only the bright rod shrinks the extent: a new tree.
  setTransferFunction(s.job, 0,
                      TransferFunction({{210.0, {1, 1, 1, 0.0}}, {220.0, {1, 1, 1, 0.8}}}));
  gpu.render(s.job, &st);
  EXPECT_TRUE(st.bspRebuilt);
  s.job.volumes[1].weight = 0.0;  // hidden by its weight: out of the tree
  gpu.render(s.job, &st);
  EXPECT_TRUE(st.bspRebuilt);
  EXPECT_EQ(st.visibleVolumes, 1);
}

TEST_F(FusedGpu, OneRaycasterFollowsChangesOfVolumeCountAndTableSize) {
  FusedScene s = test::overlappingBlobs(32);
  FusedRaycaster reused;
  reused.render(s.job);  // two tables of 256 entries
  FusedJob one = s.job;
  one.volumes.resize(1);
  one.settings.tfTableSize = 512;  // one table of 512: the same number of entries
  setTransferFunction(one, 0, one.volumes[0].tf);
  FusedRaycaster fresh;
  EXPECT_EQ(compareImages(reused.render(one), fresh.render(one)).maxError, 0.0);
}

TEST_F(FusedGpu, OnlyTheCombinationsPresentAreCompiled) {
  FusedScene s = test::overlappingBlobs(32);
  FusedRaycaster gpu;
  FusedStats st;
  gpu.render(s.job, &st);
  std::set<std::uint32_t> present;
  for (const auto& r : gpu.tree().regions()) present.insert(r.mask);
  EXPECT_EQ(std::set<std::uint32_t>(st.key.combos.begin(), st.key.combos.end()), present);
  EXPECT_EQ(present, (std::set<std::uint32_t>{1u, 2u, 3u}));
  EXPECT_FALSE(st.key.generic);
  EXPECT_EQ(gpu.compiledVariants().size(), 1u);
  s.job.camera.eye.y -= 10.0;
  gpu.render(s.job, &st);
  EXPECT_EQ(gpu.compiledVariants().size(), 1u);  // a new view reuses the variant
}

TEST_F(FusedGpu, GenericCaseDrawsWhatTheSpecialisedCasesDraw) {
  FusedScene s = test::overlappingBlobs(64);
  FusedRaycaster gpu;
  gpu.setMaxSpecialisedCombos(kMaxSpecialisedCombos);
  const Image all = gpu.render(s.job);
  const Image ref = renderFusedReference(s.job);
  for (int n : {0, 1, 2}) {
    gpu.setMaxSpecialisedCombos(n);
    FusedStats st;
    const Image img = gpu.render(s.job, &st);
    EXPECT_EQ(int(st.key.combos.size()), n);
    EXPECT_TRUE(st.key.generic);
    EXPECT_LT(compareImages(img, all).maxError, 1e-6) << n << " specialised cases";
    expectClose(img, ref, kVolumeBound, "generic-" + std::to_string(n));
  }
}

TEST_F(FusedGpu, BspSamplesFewerPositionsThanBruteForce) {
  FusedScene s = test::nestedPhantoms(64);
  FusedRaycaster gpu;
  FusedStats bsp, brute;
  gpu.render(s.job, &bsp);
  gpu.render(s.job, &brute, FusionMode::BruteForce);
  std::printf("samples: bsp %llu, brute force %llu\n", (unsigned long long)bsp.samples,
              (unsigned long long)brute.samples);
  EXPECT_LT(bsp.samples, brute.samples);  // the shrunk extents skip empty space
}

TEST_F(FusedGpu, ImageLevelIntermixingIsWrongWhereVolumesOverlapInDepth) {
  FusedScene s = test::overlappingBlobs();
  const Image ref = renderFusedReference(s.job);
  FusedRaycaster gpu;
  ImageIntermixer mixer;
  const ImageError bsp = compareImages(gpu.render(s.job), ref);
  const ImageError image = compareImages(mixer.render(s.job), ref);
  std::printf("error against the reference: bsp rmse %.2e, image-level rmse %.2e\n", bsp.rmse,
              image.rmse);
  EXPECT_GT(image.rmse, 5.0 * bsp.rmse);
  s.job.volumes.resize(1);  // one volume: both are the single-volume image
  EXPECT_LT(compareImages(mixer.render(s.job), gpu.render(s.job)).rmse, 2e-4);
}

TEST_F(FusedGpu, OpaqueMeshEndsRaysAtItsDepth) {
  FusedScene s = test::overlappingBlobs();
  const Mesh box = test::boxMesh({-12.0, -15.0, -40.0}, {6.0, 3.0, 40.0});
  FusedRaycaster gpu;
  const Image noMesh = gpu.render(s.job);
  s.job.meshes.push_back({&box, {0.3, 0.9, 0.4}, "rod"});
  FusedStats st;
  const Image img = gpu.render(s.job, &st);
  EXPECT_TRUE(st.key.meshes);
  EXPECT_GT(compareImages(img, noMesh).maxError, 0.3);  // the rod shows
  // Silhouette pixels: rasterisation and the exact hit test may disagree where an edge passes
  // through a pixel centre (none did on llvmpipe: rmse 1.5e-7).
  expectClose(img, renderFusedReference(s.job), {1e-3, 1.0, 0.01}, "opaque-mesh");
  const Image brute = gpu.render(s.job, nullptr, FusionMode::BruteForce);
  expectClose(brute, img, {1e-3, 3e-2, 0.005}, "opaque-mesh-brute-vs-bsp");
}

TEST_F(FusedGpu, OpaqueMeshOrthographic) {
  FusedScene s = test::overlappingBlobs(64);
  s.job.camera.orthographic = true;
  s.job.camera.orthoHeight = 90.0;
  const Mesh box = test::boxMesh({-10.0, -10.0, -10.0}, {10.0, 10.0, 10.0});
  s.job.meshes.push_back({&box, {0.9, 0.9, 0.2}, "cube"});
  FusedRaycaster gpu;
  expectClose(gpu.render(s.job), renderFusedReference(s.job), {1e-3, 1.0, 0.01}, "mesh-ortho");
}

TEST_F(FusedGpu, TooManyVolumesForTheTextureUnitsIsALimitError) {
  FusedScene s = test::overlappingBlobs(16);
  while (int(s.job.volumes.size()) < kMaxFusedVolumes) s.job.volumes.push_back(s.job.volumes[0]);
  FusedRaycaster gpu;
  GLint units = 0;
  glGetIntegerv(GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS, &units);
  if (units >= kMaxFusedVolumes + 3) {
    EXPECT_NO_THROW(gpu.render(s.job));  // 13 volumes fit this GPU
  } else {
    EXPECT_THROW(gpu.render(s.job), LimitError);
  }
  s.job.volumes.push_back(s.job.volumes[0]);
  try {
    gpu.render(s.job);
    ADD_FAILURE() << "14 volumes rendered";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at most 13"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace easel
