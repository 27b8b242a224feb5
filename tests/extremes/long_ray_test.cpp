// Extremes (issue 12), case 8: very long rays in float precision. A 512 x 4 x 4 volume of 10 mm
// voxels (5.12 m along its long axis) placed 5 km from the world origin (voxel 0 at 5e6 mm):
// every world coordinate the GPU handles is ~5e6, where a float's ulp is 0.5 mm (0.05 voxel).
// The GPU is compared with the double-precision reference and the largest deviation (max
// absolute channel difference) is reported.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>

#include "tests/extremes/extremes_util.h"

namespace easel {
namespace {

using test::Rendered;

using ExtremeLongRay = test::GpuTest;

// Smooth along all three axes, so that a position error shows as a value error.
Volume longVolume() {
  Volume v({512, 4, 4}, VoxelType::F32);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 512; ++i)
        v.setStored(i, j, k, 110.0 + 70.0 * std::sin(i / 15.0) + 12.0 * j - 9.0 * k);
  v.invalidateStatistics();
  return v;
}

RenderJob longJob(const Volume& v, bool shading) {
  RenderJob job = test::baseJob(v, test::ballTf(), 16);
  job.opacityUnitDistance = 400.0;  // the whole 5 m ray contributes: alpha ~0.8 at its end
  job.settings.earlyTermination = 1.0;
  job.settings.shading = shading;
  return job;
}

// The stated bound. The GPU maps world to index space through a float matrix whose translation
// is -5e5 voxels, and t ~ 5e6 mm: positions are good to ~0.05-0.1 voxel, and a 0.1 voxel shift
// of this field changes a sample by up to 0.5 of 230 in value; over a ray these average out to
// a few 1e-3 of the pixel (measured rmse <= 8.9e-4, max <= 6.2e-3).
constexpr test::Bound kLongRayBound{3e-3, 2e-2};

double gWorst = 0.0;

void recordLongRay(const Rendered& r, const std::string& what) {
  test::expectWithin(r, kLongRayBound, what);
  EXPECT_GT(test::coveredPixels(r.ref, {0.05, 0.05, 0.1, 1.0}), 200) << what;
  gWorst = std::max(gWorst, r.dev.maxRgba);
}

// The camera 1 m in front of the volume, orthographic along its long axis: world coordinates
// ~5e6, t ~ 1e3..6e3 mm, 1024 samples a ray.
TEST_F(ExtremeLongRay, FiveKilometresFromTheOriginAlongTheLongAxis) {
  Volume v = longVolume();
  const glm::dvec3 origin(5e6, 5e6, 5e6);
  v.setGeometry({10.0, 10.0, 10.0}, origin, glm::dmat3(1.0));
  GpuRaycaster gpu;
  for (bool shading : {false, true}) {
    RenderJob job = longJob(v, shading);
    job.camera.orthographic = true;
    job.camera.eye = origin + glm::dvec3(-1000.0, 15.0, 15.0);
    job.camera.target = origin + glm::dvec3(0.0, 15.0, 15.0);
    job.camera.up = {0.0, 0.0, 1.0};
    job.camera.orthoHeight = 36.0;
    const std::string what = std::string("long ray, volume at 5e6 mm, camera 1 m before it") +
                             (shading ? ", shaded" : "");
    const Rendered r = test::renderBoth(gpu, job, what);
    recordLongRay(r, what);
    EXPECT_GT(r.refStats.samples, 16u * 16u * 1000u);
  }
  std::printf("[extremes] long-ray max deviation %.3g\n", gWorst);
  RecordProperty("long_ray_max_deviation", std::to_string(gWorst));
}

// The camera at the world origin, 5 km from the volume, whose long axis points away from it
// along (1, 1, 1): t runs from 5e6 to 5.005e6 mm (ulp 0.5 mm) along 5.12 m of volume, and the
// field of view (4e-4 deg) frames its 40 mm cross-section.
TEST_F(ExtremeLongRay, FiveKilometresFromTheCameraAtTheWorldOrigin) {
  Volume v = longVolume();
  const glm::dvec3 e1 = glm::normalize(glm::dvec3(1.0, 1.0, 1.0));
  const glm::dvec3 e2 = glm::normalize(glm::cross(glm::dvec3(0.0, 0.0, 1.0), e1));
  const glm::dvec3 e3 = glm::cross(e1, e2);
  const glm::dmat3 dir(e1, e2, e3);
  // Voxel 0's centre line at 5e6 mm from the origin; the cross-section centred on the axis.
  const glm::dvec3 origin = e1 * 5e6 - (e2 + e3) * 15.0;
  v.setGeometry({10.0, 10.0, 10.0}, origin, dir);
  GpuRaycaster gpu;
  for (bool shading : {false, true}) {
    RenderJob job = longJob(v, shading);
    job.camera.eye = {0.0, 0.0, 0.0};
    job.camera.target = e1 * 5e6;
    job.camera.up = {0.0, 0.0, 1.0};
    job.camera.fovYDegrees = 2.0 * std::atan(18.0 / 5e6) * 180.0 / M_PI;
    const std::string what = std::string("long ray, camera at the world origin 5e6 mm away") +
                             (shading ? ", shaded" : "");
    const Rendered r = test::renderBoth(gpu, job, what);
    recordLongRay(r, what);
    EXPECT_GT(r.refStats.samples, 16u * 16u * 1000u);
  }
  std::printf("[extremes] long-ray max deviation %.3g\n", gWorst);
  RecordProperty("long_ray_max_deviation", std::to_string(gWorst));
}

}  // namespace
}  // namespace easel
