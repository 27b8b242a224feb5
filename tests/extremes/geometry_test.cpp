// Extremes (issue 12), cases 4-6: voxel spacing from 0.01 to 10 mm and 100:1 anisotropy on a
// rotated grid; volumes of 1x1x1, 1x16x16 and 2048x2x2; rays grazing faces and edges; cameras
// inside the volume and 1e5 mm away.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>

#include "data/camera.h"
#include "tests/extremes/extremes_util.h"
#include "tf/opacity_correction.h"

namespace easel {
namespace {

using test::Bound;
using test::Rendered;

using ExtremeGeometry = test::GpuTest;
using ExtremeCamera = test::GpuTest;

// Rotation by `angle` about `axis` (Rodrigues), as direction cosines.
glm::dmat3 rotation(glm::dvec3 axis, double angle) {
  axis = glm::normalize(axis);
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  // Columns.
  return glm::dmat3(glm::dvec3(t * x * x + c, t * x * y + s * z, t * x * z - s * y),
                    glm::dvec3(t * x * y - s * z, t * y * y + c, t * y * z + s * x),
                    glm::dvec3(t * x * z + s * y, t * y * z - s * x, t * z * z + c));
}

const glm::dvec3 kView{0.3, 1.0, -0.4};

// ---------------------------------------------------------------------------------------------
// Case 4: spacing.

// The same ball at 0.01, 1 and 10 mm isotropic spacing on a rotated grid, with the opacity unit
// distance scaled with it: the image model is scale invariant (samples at k * dt with dt and
// every distance scaled alike), so the three images must agree with each other as well as GPU
// with reference.
TEST_F(ExtremeGeometry, IsotropicSpacingFrom0p01To10mmIsScaleInvariant) {
  GpuRaycaster gpu;
  const glm::dmat3 dir = rotation({1.0, 2.0, 3.0}, 0.7);
  Image refAt1mm;
  for (double s : {1.0, 0.01, 10.0}) {
    Volume v = test::ballVolume(16);
    v.setGeometry({s, s, s}, dir * glm::dvec3(-7.5 * s) + glm::dvec3(3.0 * s), dir);
    RenderJob job = test::baseJob(v, test::ballTf(), 24);
    job.opacityUnitDistance = s;
    job.camera = Camera::framing(v.worldBounds(), kView, {0.0, 0.0, 1.0}, 30.0);
    job.settings.shading = true;
    char what[64];
    std::snprintf(what, sizeof what, "spacing %g mm isotropic, rotated", s);
    const Rendered r = test::renderBoth(gpu, job, what);
    test::expectWithin(r, {1e-3, 2e-2}, what);
    if (s == 1.0) {
      refAt1mm = r.ref;
      continue;
    }
    // A lattice point within rounding of the box face may fall on either side at another scale:
    // isolated pixels, hence the max bound; everything else agrees to float output precision.
    const test::Deviation scale = test::measure(r.ref, refAt1mm);
    std::printf("[extremes]   reference at %g mm vs at 1 mm: rmse %.3g max %.3g\n", s, scale.rmse,
                scale.maxRgba);
    EXPECT_LT(scale.rmse, 1e-4) << what;
    EXPECT_LT(scale.maxRgba, 2e-2) << what;
  }
}

// 100:1 anisotropy, both ways (a needle of 0.1 x 0.1 x 10 mm voxels and a pancake of
// 10 x 10 x 0.1 mm), on a rotated grid, shaded or not. The step follows the smallest spacing
// (0.05 mm), so rays along a 160 mm axis take 3200 samples. Orthographic views sized to the
// volume: along its odd axis, and across it, edge-on.
TEST_F(ExtremeGeometry, Anisotropy100To1OnARotatedGrid) {
  GpuRaycaster gpu;
  const glm::dmat3 dir = rotation({-1.0, 0.5, 2.0}, 0.5);
  for (glm::dvec3 spacing : {glm::dvec3(0.1, 0.1, 10.0), glm::dvec3(10.0, 10.0, 0.1)}) {
    Volume v = test::ballVolume(16);
    v.setGeometry(spacing, {5.0, -3.0, 2.0}, dir);
    const glm::dvec3 centre(v.voxelToWorld * glm::dvec4(7.5, 7.5, 7.5, 1.0));
    const glm::dvec3 ax = dir[0], az = dir[2];
    const double wide = 16.0 * std::max(spacing.x, spacing.z);  // 160 mm
    const double thin = 16.0 * std::min(spacing.x, spacing.z);  // 1.6 mm
    const bool needle = spacing.z > spacing.x;
    struct View {
      const char* name;
      glm::dvec3 forward, up;
      double height;
    };
    // Along z: the needle's long axis (thin cross-section) or the pancake's thin one (wide).
    const View views[] = {
        {"along the odd axis", az, ax, needle ? thin : wide},
        {"edge-on", glm::normalize(ax + 0.3 * dir[1]), az, thin},
    };
    for (const View& view : views) {
      for (bool shading : {false, true}) {
        RenderJob job = test::baseJob(v, test::ballTf(), 24);
        job.opacityUnitDistance = needle ? 5.0 : 0.5;  // keep the long rays from saturating
        job.camera.orthographic = true;
        job.camera.eye = centre - view.forward * 400.0;
        job.camera.target = centre;
        job.camera.up = view.up;
        job.camera.orthoHeight = view.height;
        job.settings.shading = shading;
        char what[100];
        std::snprintf(what, sizeof what, "anisotropy %g x %g x %g mm, rotated, %s%s", spacing.x,
                      spacing.y, spacing.z, view.name, shading ? ", shaded" : "");
        const Rendered r = test::renderBoth(gpu, job, what);
        // Shading takes gradients through the inverse transpose of a 100:1 matrix in float.
        test::expectWithin(r, {shading ? 2e-3 : 1e-3, shading ? 3e-2 : 2e-2}, what);
        EXPECT_GT(test::coveredPixels(r.ref, job.settings.background), 24 * 24 / 4) << what;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Case 5: degenerate and huge dimensions.

// For a constant volume under a constant TF, a ray's alpha is 1 - (1 - a)^n for its n lattice
// samples (the reference's count for that ray); the GPU may count one more or one fewer at
// either end in float.
void expectConstantVolumeLattice(const RenderJob& job, const Rendered& r, double aSample) {
  const int w = job.settings.width, h = job.settings.height;
  int checked = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const RayResult rr = traceReferenceRay(job, cameraRay(job.camera, x, y, w, h));
      const double n = double(rr.samples);
      const double expected = test::latticeAlpha(aSample, n);
      EXPECT_NEAR(r.ref.at(x, y).a, expected, 1e-6) << x << "," << y;
      const double lo = test::latticeAlpha(aSample, std::max(0.0, n - 2)) - 1e-5;
      const double hi = test::latticeAlpha(aSample, n + 2) + 1e-5;
      EXPECT_GE(r.gpu.at(x, y).a, lo) << x << "," << y << " (" << n << " samples)";
      EXPECT_LE(r.gpu.at(x, y).a, hi) << x << "," << y << " (" << n << " samples)";
      checked += rr.samples > 0;
    }
  EXPECT_GT(checked, 0);
}

TEST_F(ExtremeGeometry, OneVoxelVolume) {
  const Volume v = test::filledVolume({1, 1, 1}, 100.0);
  const glm::dvec4 c(0.7, 0.5, 0.3, 0.3);
  const TransferFunction tf({{0.0, c}, {200.0, c}});
  GpuRaycaster gpu;
  for (Kernel kernel : {Kernel::Nearest, Kernel::Trilinear, Kernel::TricubicBSpline}) {
    RenderJob job = test::baseJob(v, tf, 16);
    job.camera = Camera::framing(v.worldBounds(), kView, {0.0, 0.0, 1.0}, 30.0);
    job.settings.kernel = kernel;
    job.settings.shading = kernel == Kernel::TricubicBSpline;  // gradient 0: unshaded
    job.settings.step = 0.05;
    job.settings.background = {0.0, 0.0, 0.0, 0.0};
    const std::string what = std::string("1x1x1, ") + kernelName(kernel);
    SCOPED_TRACE(what);
    const Rendered r = test::renderBoth(gpu, job, what);
    test::expectWithin(r, {1e-3, 1e-2}, what);
    expectConstantVolumeLattice(job, r, double(float(correctedOpacity(c.a, job.stepInUnits()))));
  }
}

TEST_F(ExtremeGeometry, OneVoxelThickVolume) {
  Volume v({1, 16, 16}, VoxelType::F32);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j) v.setStored(0, j, k, 10.0 * j + 5.0 * k);
  v.invalidateStatistics();
  const TransferFunction tf({{0.0, {0.2, 0.3, 0.9, 0.1}}, {225.0, {0.9, 0.5, 0.1, 0.9}}});
  GpuRaycaster gpu;
  for (Kernel kernel : {Kernel::Trilinear, Kernel::TricubicBSpline}) {
    // Through the single voxel (1 mm of path) and at a grazing 80 degrees to it.
    for (glm::dvec3 view : {glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(1.0, 5.67, 0.3)}) {
      RenderJob job = test::baseJob(v, tf, 24);
      job.camera = Camera::framing(v.worldBounds(), view, {0.0, 0.0, 1.0}, 30.0);
      job.settings.kernel = kernel;
      job.settings.shading = true;
      char what[80];
      std::snprintf(what, sizeof what, "1x16x16, %s, view (%g, %g, %g)", kernelName(kernel),
                    view.x, view.y, view.z);
      const Rendered r = test::renderBoth(gpu, job, what);
      test::expectWithin(r, {2e-3, 3e-2}, what);
      EXPECT_GT(test::coveredPixels(r.ref, job.settings.background), 20) << what;
    }
  }
}

// 2048 voxels along x: GL_MAX_3D_TEXTURE_SIZE on llvmpipe, the largest axis it takes.
TEST_F(ExtremeGeometry, TwoThousandFortyEightVoxelsAlongAnAxis) {
  Volume v({2048, 2, 2}, VoxelType::F32);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2048; ++i)
        v.setStored(i, j, k, 100.0 + 80.0 * std::sin(i / 50.0) + 10.0 * j + 5.0 * k);
  v.invalidateStatistics();
  const TransferFunction tf({{0.0, {0.2, 0.3, 0.9, 0.0}}, {200.0, {0.9, 0.5, 0.1, 0.06}}});
  GpuRaycaster gpu;
  // Along the long axis (2048 mm, 4096 samples a ray) and tilted so that rays leave through the
  // long faces after between 0 and 2048 voxels.
  for (glm::dvec3 dir : {glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(1.0, 4e-4, 3e-4)}) {
    RenderJob job = test::baseJob(v, tf, 16);
    job.opacityUnitDistance = 100.0;
    job.camera.orthographic = true;
    job.camera.eye = {-10.0, 0.5, 0.5};
    job.camera.target = job.camera.eye + glm::normalize(dir) * 100.0;
    job.camera.up = {0.0, 0.0, 1.0};
    job.camera.orthoHeight = 2.0;
    job.settings.earlyTermination = 1.0;
    char what[80];
    std::snprintf(what, sizeof what, "2048x2x2, view (%g, %g, %g)", dir.x, dir.y, dir.z);
    const Rendered r = test::renderBoth(gpu, job, what);
    test::expectWithin(r, {1e-3, 2e-2}, what);
    EXPECT_GT(r.refStats.samples, 16u * 16u * 100u) << what;
  }
}

// ---------------------------------------------------------------------------------------------
// Case 6: grazing rays and extreme camera positions.

// An orthographic camera along +x whose ray grid (1 mm apart, exactly representable in float)
// puts rows and columns exactly on the box faces y, z = -0.5 and 7.5, and so four rays exactly
// along edges. A ray on a face is inside (ray_box.cpp, ray_box.glsl): all 9 x 9 rays with
// y, z in [-0.5, 7.5] hit, the others miss, in both renderers.
TEST_F(ExtremeCamera, OrthographicRaysInTheFacePlanesAndAlongEdges) {
  const Volume v = test::ballVolume(8);
  RenderJob job = test::baseJob(v, test::ballTf(), 16);
  job.camera.orthographic = true;
  job.camera.eye = {-10.0, 3.0, 3.0};
  job.camera.target = {0.0, 3.0, 3.0};
  job.camera.up = {0.0, 0.0, 1.0};
  job.camera.orthoHeight = 16.0;
  job.settings.background = {0.0, 0.0, 0.0, 0.0};
  // A floor of opacity everywhere so that every ray inside the box composites something.
  setTransferFunction(job, TransferFunction({{0.0, {0.2, 0.3, 0.8, 0.05}},
                                             {230.0, {1.0, 0.9, 0.7, 0.6}}}));
  GpuRaycaster gpu;
  for (Kernel kernel : {Kernel::Nearest, Kernel::Trilinear, Kernel::TricubicBSpline}) {
    job.settings.kernel = kernel;
    const std::string what = std::string("grazing faces and edges, orthographic, ") +
                             kernelName(kernel);
    SCOPED_TRACE(what);
    const Rendered r = test::renderBoth(gpu, job, what);
    test::expectWithin(r, {1e-3, 2e-2}, what);
    EXPECT_EQ(test::alphaCount(r.ref, 0.0f), 81);
    EXPECT_EQ(test::alphaCount(r.gpu, 0.0f), 81);
  }
}

// Perspective cameras whose eye lies in a face plane (the middle row's rays lie in it, rows
// next to it enter or leave through the face at grazing angles) and on an edge line (the middle
// ray runs along the edge).
TEST_F(ExtremeCamera, PerspectiveRaysGrazingAFaceAndAnEdge) {
  const Volume v = test::ballVolume(8);
  GpuRaycaster gpu;
  const TransferFunction tf({{0.0, {0.2, 0.3, 0.8, 0.05}}, {230.0, {1.0, 0.9, 0.7, 0.6}}});
  for (glm::dvec3 eye : {glm::dvec3(-20.0, -0.5, 3.5), glm::dvec3(-20.0, -0.5, -0.5)}) {
    RenderJob job = test::baseJob(v, tf, 17);  // odd: the middle row and column are exact
    job.camera.eye = eye;
    job.camera.target = {3.5, eye.y, eye.z};
    job.camera.up = {0.0, 1.0, 0.0};
    job.camera.fovYDegrees = 40.0;
    job.settings.background = {0.0, 0.0, 0.0, 0.0};
    const char* what = eye.z == 3.5 ? "grazing a face, perspective" : "along an edge, perspective";
    const Rendered r = test::renderBoth(gpu, job, what);
    test::expectWithin(r, {2e-3, 3e-2}, what);
    EXPECT_GT(r.ref.at(8, 8).a, 0.0f) << what << ": the middle ray lies on the face";
    EXPECT_GT(r.gpu.at(8, 8).a, 0.0f) << what << ": the middle ray lies on the face";
  }
}

// The eye at the centre of the volume: rays start inside (t0 clamped to 0), perspective with a
// wide field of view, and an orthographic view plane through the centre.
TEST_F(ExtremeCamera, CameraInsideTheVolume) {
  const Volume v = test::ballVolume(16);
  GpuRaycaster gpu;
  for (bool ortho : {false, true}) {
    for (bool shading : {false, true}) {
      RenderJob job = test::baseJob(v, test::ballTf(), 24);
      job.camera.eye = {7.5, 7.5, 7.5};
      job.camera.target = {20.0, 10.0, 9.0};
      job.camera.up = {0.0, 0.0, 1.0};
      job.camera.fovYDegrees = 90.0;
      job.camera.orthographic = ortho;
      job.camera.orthoHeight = 10.0;
      job.settings.shading = shading;
      char what[80];
      std::snprintf(what, sizeof what, "eye at the volume centre, %s%s",
                    ortho ? "orthographic" : "perspective 90 deg", shading ? ", shaded" : "");
      const Rendered r = test::renderBoth(gpu, job, what);
      test::expectWithin(r, {shading ? 2e-3 : 1e-3, shading ? 3e-2 : 2e-2}, what);
      EXPECT_EQ(test::coveredPixels(r.ref, job.settings.background), 24 * 24) << what;
    }
  }
}

// The eye 1e5 mm (100 m) from a 16 mm volume, with a field of view (0.016 deg) that frames it:
// nearly parallel rays, t ~ 1e5 in float (ulp 0.008 mm) and directions that differ by 1e-5.
// Such a camera is almost orthographic: its image matches the orthographic framing's.
TEST_F(ExtremeCamera, Camera1e5mmAway) {
  const Volume v = test::ballVolume(16);
  GpuRaycaster gpu;
  RenderJob job = test::baseJob(v, test::ballTf(), 24);
  const Bounds b = v.worldBounds();
  const double radius = 0.5 * glm::length(b.extent());
  const double fov = 2.0 * std::asin(radius / 1e5) * 180.0 / M_PI;
  job.camera = Camera::framing(b, kView, {0.0, 0.0, 1.0}, fov);
  ASSERT_NEAR(glm::length(job.camera.eye - b.centre()), 1e5, 1.0);
  for (bool shading : {false, true}) {
    job.settings.shading = shading;
    const std::string what = std::string("camera 1e5 mm away") + (shading ? ", shaded" : "");
    const Rendered r = test::renderBoth(gpu, job, what);
    // Float ray directions are good to ~6e-8, i.e. 6e-3 mm (voxels) at 1e5 mm.
    test::expectWithin(r, {2e-3, 3e-2}, what);
    EXPECT_GT(test::coveredPixels(r.ref, job.settings.background), 200) << what;
    if (shading) continue;
    RenderJob ortho = job;
    ortho.camera = Camera::framing(b, kView, {0.0, 0.0, 1.0}, 30.0);
    ortho.camera.orthographic = true;
    const test::Deviation d = test::measure(r.ref, renderReference(ortho));
    std::printf("[extremes]   camera 1e5 mm away vs orthographic (reference): rmse %.3g max %.3g\n",
                d.rmse, d.maxRgba);
    // Only the sample lattice's phase (t is counted from a different eye) differs.
    EXPECT_LT(d.rmse, 1e-2);
  }
}

// A far camera and a tiny step together: a 0.2 mm slab of 0.1 mm voxels at step 1e-4 (dt =
// 1e-5 mm, 20,000 samples a ray) seen from `distance` mm, so the first lattice index is
// t0 / dt = distance * 1e5. Returns the GPU's centre alpha against the lattice expectation.
void expectFarSlab(GpuRaycaster& gpu, double distance) {
  Volume v = test::filledVolume({4, 4, 2}, 1.0);
  v.setGeometry({0.1, 0.1, 0.1}, {0.0, 0.0, 0.0}, glm::dmat3(1.0));
  RenderJob job;
  job.volume = &v;
  const glm::dvec4 c(0.8, 0.6, 0.4, 0.3);
  job.lut = TransferFunction({{0.0, c}, {2.0, c}}).bake(8);
  job.opacityUnitDistance = 0.1;
  job.camera.orthographic = true;
  job.camera.eye = {0.15, 0.15, -distance - 0.0123456};
  job.camera.target = {0.15, 0.15, 0.0};
  job.camera.up = {0.0, 1.0, 0.0};
  job.camera.orthoHeight = 0.2;
  job.settings.width = job.settings.height = 8;
  job.settings.step = 1e-4;
  job.settings.earlyTermination = 1.0;
  job.settings.background = {0.0, 0.0, 0.0, 0.0};
  job.settings.emptySpaceSkipping = false;
  const double dt = job.worldStep();
  const double t0 = -0.05 - job.camera.eye.z, t1 = 0.15 - job.camera.eye.z;
  const double n = std::floor(t1 / dt) - std::ceil(t0 / dt) + 1.0;
  const double aSample =
      double(float(correctedOpacity(double(job.lut.rgba[3].a), job.stepInUnits())));
  const double expected = test::latticeAlpha(aSample, n);
  char what[80];
  std::snprintf(what, sizeof what, "eye %g mm away, step 1e-4 (first lattice index %.3g)",
                distance, t0 / dt);
  SCOPED_TRACE(what);
  const Rendered r = test::renderBoth(gpu, job, what);
  const double g = r.gpu.at(4, 4).a, f = r.ref.at(4, 4).a;
  std::printf("[extremes]   %s: expected alpha %.6f, reference %.6f, GPU %.6f, GPU samples "
              "%llu of %.0f\n",
              what, expected, f, g, static_cast<unsigned long long>(r.stats.samples), 64.0 * n);
  EXPECT_NEAR(f, expected, 1e-6);
  // t0 and t1 in float are good to an ulp, i.e. ulp(t0) / dt lattice points at each end:
  // 6e-5 / 1e-5 at 1e3 mm, 1e-3 / 1e-5 at 1e4 mm: up to a few hundred of 20,000 samples.
  const double slack = 2.0 * std::ldexp(1.0, std::ilogb(float(t0)) - 23) / dt + 1.0;
  EXPECT_GE(g, test::latticeAlpha(aSample, n - slack) - 1e-4) << what;
  EXPECT_LE(g, test::latticeAlpha(aSample, n + slack) + 1e-4) << what;
}

TEST_F(ExtremeCamera, FarCameraWithTinySteps) {
  GpuRaycaster gpu;
  expectFarSlab(gpu, 1e3);  // lattice index 1e8: float(k) is exact to 8, the count is right
  expectFarSlab(gpu, 1e4);  // lattice index 1e9: below 2^31
}

// Fixed (was a bug): the GPU's lattice index was a 32-bit int (shaders/raycast/raycast.comp.glsl: int k =
// int(ceil(span.x / dt)), kEnd = int(floor(span.y / dt))); past 2^31 = 2.1e9 the conversion is
// undefined, and llvmpipe gives INT_MIN for both, so the ray takes one sample (at t = -2^31 dt,
// outside the box, clamped to the edge voxel) instead of 20,000. Here: eye 1e5 mm from a 0.2 mm
// slab of 0.1 mm voxels at step 1e-4 (dt = 1e-5 mm, t0 / dt = 1e10): the GPU's alpha is 3.6e-5
// against 0.51 in the reference, and its sample counter reads 64 (one per ray) for 1,280,000.
// Any t0 / dt above 2^31 does it, e.g. 0.5 mm voxels at step 1e-3 seen from 1.1 m. The
// reference counts k in int64. Now the index is ray-local: k0 = ceil(t0 / dt) as a float, and
// beyond 2^24 positions are taken relative to the ray's first sample.
TEST_F(ExtremeCamera, FarCameraWithTinyStepsBeyondA32BitLatticeIndex) {
  GpuRaycaster gpu;
  expectFarSlab(gpu, 1e5);
}

}  // namespace
}  // namespace easel
