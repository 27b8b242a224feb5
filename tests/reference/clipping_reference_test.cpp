// Clipping in the CPU reference against known answers: a constant cube cut by planes and crop
// boxes (kept pixels equal the unclipped image bit for bit, removed ones are the background),
// Beer-Lambert over the kept length, planes through voxel centres and tangent to the box, and
// an oblique cut through a rotated volume under a perspective camera.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/matrix.hpp>

#include "renderer/reference/ray_box.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/raycast/scenes.h"
#include "tests/support/constant_volume.h"

namespace easel {
namespace {

// Identity voxel-to-world: index = world, box [-0.5, 15.5]^3.
Volume constantCube() { return test::constantVolume({16, 16, 16}, 1.0f); }

// Orthographic rays along +x over the whole y-z face (pixels 1 mm apart, centres at .0); the
// eye 1/128 mm off the lattice so that no sample falls on a box face, unless `onLattice`.
RenderJob cubeJob(const Volume& v, bool onLattice = false) {
  RenderJob job;
  job.volume = &v;
  job.lut = TransferFunction({{0.0, {1.0, 0.5, 0.25, 0.2}}, {2.0, {1.0, 0.5, 0.25, 0.2}}}).bake(16);
  job.camera.orthographic = true;
  const double x = onLattice ? -20.0 : -20.0 - 1.0 / 128.0;
  job.camera.eye = {x, 7.5, 7.5};
  job.camera.target = {0.0, 7.5, 7.5};
  job.camera.up = {0.0, 0.0, 1.0};
  job.camera.orthoHeight = 16.0;
  job.settings.width = job.settings.height = 16;
  job.settings.step = 0.5;
  job.settings.earlyTermination = 1.0;
  job.settings.background = {0.1, 0.2, 0.3, 1.0};
  job.settings.opacityCorrection = OpacityCorrection::PerSample;
  return job;
}

glm::vec4 background(const RenderJob& job) { return glm::vec4(job.settings.background); }

// Beer-Lambert over `mm` of samples of opacity 0.2 per mm, composited over the background.
double alphaOver(double mm, const RenderJob& job) {
  const double a = 1.0 - std::pow(0.8, mm);
  return a + (1.0 - a) * job.settings.background.a;
}
double redOver(double mm, const RenderJob& job) {
  const double a = 1.0 - std::pow(0.8, mm);
  return a * 1.0 + (1.0 - a) * job.settings.background.r;
}

TEST(ClippingReference, PlaneKeepsOneSideExactly) {
  const Volume v = constantCube();
  RenderJob job = cubeJob(v);
  const Image plain = renderReference(job, nullptr, 2);
  job.settings.clipping.planes = {{{0.0, 7.5, 0.0}, {0.0, 1.0, 0.0}}};  // keep y >= 7.5
  const Image cut = renderReference(job, nullptr, 2);
  int kept = 0, removed = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const Ray r = cameraRay(job.camera, x, y, 16, 16);
      if (r.origin.y >= 7.5) {
        ++kept;
        EXPECT_EQ(cut.at(x, y), plain.at(x, y)) << x << "," << y;
        EXPECT_EQ(cut.depth[std::size_t(y) * 16 + x], plain.depth[std::size_t(y) * 16 + x]);
      } else {
        ++removed;
        EXPECT_EQ(cut.at(x, y), background(job)) << x << "," << y;
        EXPECT_TRUE(std::isinf(cut.depth[std::size_t(y) * 16 + x]));
      }
    }
  EXPECT_EQ(kept, 128);
  EXPECT_EQ(removed, 128);
}

TEST(ClippingReference, CropBoxHalfTheVolumeAlongTheRaysHalvesTheSlab) {
  const Volume v = constantCube();
  RenderJob job = cubeJob(v);
  // x in [-100, 7.5]: samples from t = 20 to 27.5 (the box enters at 19.5 + 1/128): 8 mm.
  job.settings.clipping.cropBox = CropBox{{-100.0, -100.0, -100.0}, {7.5, 100.0, 100.0}};
  ReferenceStats stats;
  const Image img = renderReference(job, &stats, 2);
  EXPECT_EQ(stats.samples, 256u * 16u);
  for (const auto& px : img.rgba) {
    ASSERT_NEAR(px.a, alphaOver(8.0, job), 1e-6);
    ASSERT_NEAR(px.r, redOver(8.0, job), 1e-6);
  }
}

TEST(ClippingReference, CropBoxAcrossTheRaysKeepsItsPixels) {
  const Volume v = constantCube();
  RenderJob job = cubeJob(v);
  const Image plain = renderReference(job, nullptr, 2);
  job.settings.clipping.cropBox = CropBox{{-50.0, 3.5, 3.5}, {50.0, 11.5, 11.5}};
  const Image cut = renderReference(job, nullptr, 2);
  int kept = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const Ray r = cameraRay(job.camera, x, y, 16, 16);
      const bool inside = r.origin.y >= 3.5 && r.origin.y <= 11.5 && r.origin.z >= 3.5 &&
                          r.origin.z <= 11.5;
      kept += inside;
      EXPECT_EQ(cut.at(x, y), inside ? plain.at(x, y) : background(job)) << x << "," << y;
    }
  EXPECT_EQ(kept, 64);
}

TEST(ClippingReference, EverythingClippedAwayIsTheBackground) {
  const Volume v = constantCube();
  RenderJob job = cubeJob(v);
  for (int c = 0; c < 3; ++c) {
    job.settings.clipping = {};
    if (c == 0) job.settings.clipping.planes = {{{100.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}};
    if (c == 1) job.settings.clipping.cropBox = CropBox{{20.0, 0.0, 0.0}, {30.0, 15.0, 15.0}};
    // Two planes each keeping half, together nothing.
    if (c == 2)
      job.settings.clipping.planes = {{{0.0, 0.0, 8.0}, {0.0, 0.0, 1.0}},
                                      {{0.0, 0.0, 6.0}, {0.0, 0.0, -1.0}}};
    ReferenceStats stats;
    const Image img = renderReference(job, &stats, 2);
    EXPECT_EQ(stats.samples, 0u) << c;
    for (const auto& px : img.rgba) ASSERT_EQ(px, background(job)) << c;
  }
}

TEST(ClippingReference, PlaneThroughVoxelCentresKeepsTheSampleOnIt) {
  const Volume v = constantCube();
  RenderJob job = cubeJob(v, true);  // samples at x = -0.5, 0, 0.5, ...: on voxel centres
  job.settings.clipping.planes = {{{7.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}}};  // keep x <= 7
  ReferenceStats stats;
  const Image img = renderReference(job, &stats, 2);
  // x = -0.5 (on the entry face: the box is closed) to 7 (on the plane): 16 samples, 8 mm.
  EXPECT_EQ(stats.samples, 256u * 16u);
  for (const auto& px : img.rgba) ASSERT_NEAR(px.a, alphaOver(8.0, job), 1e-6);
  // The opposite side keeps x = 7 to 15.5 (the exit face): 18 samples.
  job.settings.clipping.planes = {{{7.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}};
  renderReference(job, &stats, 2);
  EXPECT_EQ(stats.samples, 256u * 18u);
}

TEST(ClippingReference, PlanesTangentToTheBox) {
  const Volume v = constantCube();
  RenderJob job = cubeJob(v);
  const Image plain = renderReference(job, nullptr, 2);
  // On the entry face, keeping the volume; on the exit face keeping nothing of the lattice.
  job.settings.clipping.planes = {{{-0.5, 0.0, 0.0}, {1.0, 0.0, 0.0}}};
  EXPECT_EQ(compareImages(renderReference(job, nullptr, 2), plain).maxError, 0.0);
  job.settings.clipping.planes = {{{15.5, 0.0, 0.0}, {1.0, 0.0, 0.0}}};
  for (const auto& px : renderReference(job, nullptr, 2).rgba) ASSERT_EQ(px, background(job));
  // Parallel to the rays on a side face: keeps all (inside) or nothing (outside).
  job.settings.clipping.planes = {{{0.0, -0.5, 0.0}, {0.0, 1.0, 0.0}}};
  EXPECT_EQ(compareImages(renderReference(job, nullptr, 2), plain).maxError, 0.0);
  job.settings.clipping.planes = {{{0.0, 15.5, 0.0}, {0.0, 1.0, 0.0}}};
  for (const auto& px : renderReference(job, nullptr, 2).rgba) ASSERT_EQ(px, background(job));
  // A crop box equal to the volume's box changes nothing.
  job.settings.clipping.planes.clear();
  job.settings.clipping.cropBox = CropBox{glm::dvec3(-0.5), glm::dvec3(15.5)};
  EXPECT_EQ(compareImages(renderReference(job, nullptr, 2), plain).maxError, 0.0);
}

// Perspective rays through a rotated, anisotropic volume: a ray the cut does not shorten keeps
// its pixel bit for bit, a ray it removes entirely shows the background.
TEST(ClippingReference, ObliqueCutLeavesUncutRaysUnchanged) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 48);
  const Image plain = renderReference(job, nullptr, 2);
  const glm::dvec3 centre = v.worldBounds().centre();
  job.settings.clipping.planes = {{centre, {0.6, -0.3, 0.74}}};
  job.settings.clipping.cropBox = CropBox{centre - glm::dvec3(40.0, 40.0, 12.0),
                                          centre + glm::dvec3(40.0, 40.0, 40.0)};
  const Image cut = renderReference(job, nullptr, 2);
  const glm::dmat4 worldToIndex = glm::inverse(v.voxelToWorld);
  int same = 0, gone = 0, changed = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const Ray r = cameraRay(job.camera, x, y, 48, 48);
      const RaySpan s = intersectIndexBox(glm::dvec3(worldToIndex * glm::dvec4(r.origin, 1.0)),
                                          glm::dvec3(worldToIndex * glm::dvec4(r.dir, 0.0)),
                                          v.dims());
      if (!s.hit()) continue;
      const ClipInterval c = clipInterval(job.settings.clipping, r.origin, r.dir, s.t0, s.t1);
      if (c.empty()) {
        ++gone;
        EXPECT_EQ(cut.at(x, y), background(job)) << x << "," << y;
      } else if (c.t0 == s.t0 && c.t1 == s.t1) {
        ++same;
        EXPECT_EQ(cut.at(x, y), plain.at(x, y)) << x << "," << y;
      } else {
        ++changed;
      }
    }
  EXPECT_GT(same, 50);
  EXPECT_GT(gone, 50);
  EXPECT_GT(changed, 200);
}

TEST(ClippingReference, InvalidClippingIsRefused) {
  const Volume v = constantCube();
  RenderJob job = cubeJob(v);
  job.settings.clipping.planes = {{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}};
  try {
    renderReference(job, nullptr, 1);
    ADD_FAILURE() << "a zero normal was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("clip_planes[0]: the normal has zero length"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace easel
