// Clipping in fused frames: the BSP raycaster and its brute-force baseline against the
// brute-force CPU reference (the fused bound of fused_gpu_test.cpp), clipped-away frames, and
// the CPU reference's kept rays unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include <glm/matrix.hpp>

#include "fusion/render/fused_raycaster.h"
#include "fusion/render/fused_reference.h"
#include "fusion/render/fused_shader_key.h"
#include "renderer/reference/ray_box.h"
#include "tests/fusion/fused_scenes.h"
#include "tests/raycast/gpu_fixture.h"

namespace easel {
namespace {

using FusedClipping = test::GpuTest;

// Measured for unclipped fused frames on llvmpipe (fused_gpu_test.cpp): rmse, max, fraction of
// pixels more than 1/255 off. The cuts add float-vs-double side decisions only.
struct Bound {
  double rmse, maxError, fractionOver;
};
constexpr Bound kVolumeBound{1e-4, 8e-3, 0.001};

void expectClose(const Image& gpu, const Image& ref, const std::string& what) {
  const ImageError e = compareImages(gpu, ref);
  std::printf("[%s] rmse %.2e max %.2e over-1/255 %.4f\n", what.c_str(), e.rmse, e.maxError,
              e.fractionOver1of255);
  EXPECT_LT(e.rmse, kVolumeBound.rmse) << what;
  EXPECT_LT(e.maxError, kVolumeBound.maxError) << what;
  EXPECT_LE(e.fractionOver1of255, kVolumeBound.fractionOver) << what;
}

Clipping cutThrough(const FusedJob& job) {
  const glm::dvec3 c = job.volumes[0].volume->worldBounds().centre();
  Clipping clip;
  clip.planes = {{c + glm::dvec3(4.37, 0.21, -0.13), {0.7, 0.2, -0.5}}};
  clip.cropBox = CropBox{c - glm::dvec3(30.3, 50.0, 9.7), c + glm::dvec3(50.0, 50.0, 50.0)};
  return clip;
}

TEST_F(FusedClipping, BspAndBruteForceMatchTheReference) {
  test::FusedScene s = test::overlappingBlobs(64);
  s.job.settings.clipping = cutThrough(s.job);
  FusedRaycaster gpu;
  FusedStats st;
  const Image ref = renderFusedReference(s.job);
  expectClose(gpu.render(s.job, &st), ref, "fused-clip-bsp");
  EXPECT_TRUE(st.key.clip.box);
  EXPECT_EQ(st.key.clip.planes, 1);
  EXPECT_EQ(st.key.defines().count("EASEL_CLIP"), 1u);
  expectClose(gpu.render(s.job, nullptr, FusionMode::BruteForce), ref, "fused-clip-brute-force");
  // The cut changes the picture: the test would pass vacuously otherwise.
  test::FusedScene plain = test::overlappingBlobs(64);
  EXPECT_GT(compareImages(renderFusedReference(plain.job), ref).maxError, 0.05);
}

TEST_F(FusedClipping, EverythingClippedAwayIsTheBackground) {
  test::FusedScene s = test::overlappingBlobs(32);
  s.job.settings.clipping.cropBox = CropBox{glm::dvec3(500.0), glm::dvec3(600.0)};
  FusedRaycaster gpu;
  FusedStats st;
  const Image img = gpu.render(s.job, &st);
  EXPECT_EQ(st.samples, 0u);
  for (const auto& px : img.rgba) ASSERT_EQ(px, glm::vec4(s.job.settings.background));
  for (const auto& px : renderFusedReference(s.job).rgba)
    ASSERT_EQ(px, glm::vec4(s.job.settings.background));
}

TEST(FusedClippingReference, RaysTheCutDoesNotShortenAreUnchanged) {
  test::FusedScene s = test::overlappingBlobs(32);
  const Image plain = renderFusedReference(s.job, nullptr, 2);
  s.job.settings.clipping = cutThrough(s.job);
  const Image cut = renderFusedReference(s.job, nullptr, 2);
  int same = 0, changed = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const Ray r = cameraRay(s.job.camera, x, y, 32, 32);
      // The union of the boxes' spans, as the reference marches it.
      double t0 = 1e300, t1 = -1e300;
      for (const FusedVolume& v : s.job.volumes) {
        const glm::dmat4 w = glm::inverse(v.volume->voxelToWorld);
        const RaySpan sp = intersectIndexBox(glm::dvec3(w * glm::dvec4(r.origin, 1.0)),
                                             glm::dvec3(w * glm::dvec4(r.dir, 0.0)),
                                             v.volume->dims());
        if (sp.hit()) t0 = std::min(t0, sp.t0), t1 = std::max(t1, sp.t1);
      }
      if (!(t1 >= t0)) continue;
      const ClipInterval c = clipInterval(s.job.settings.clipping, r.origin, r.dir, t0, t1);
      if (c.t0 == t0 && c.t1 == t1) {
        ++same;
        EXPECT_EQ(cut.at(x, y), plain.at(x, y)) << x << "," << y;
      } else {
        ++changed;
      }
    }
  EXPECT_GT(same, 20);
  EXPECT_GT(changed, 100);
}

}  // namespace
}  // namespace easel
