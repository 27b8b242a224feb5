// The CPU reference against known answers: constant-extinction slabs, step-size independence of
// opacity correction, transparency, non-finite voxels, depth, shading of a known gradient.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <limits>

#include "renderer/reference/reference_raycaster.h"
#include "tests/support/constant_volume.h"

namespace easel {
namespace {

using test::constantVolume;

TransferFunction constantTf(double alpha, glm::dvec3 rgb = {1.0, 0.5, 0.25}) {
  return TransferFunction({{0.0, glm::dvec4(rgb, alpha)}, {2.0, glm::dvec4(rgb, alpha)}});
}

// Orthographic rays along +x entering the 16^3 box at t = 19.5 + 1/128 and leaving 16 mm later:
// entry and exit sit just past lattice points for every step 2^-n (n <= 6), so exactly 16 mm of
// samples are taken.
RenderJob slabJob(const Volume& v, double alpha, double step) {
  RenderJob job;
  job.volume = &v;
  job.lut = constantTf(alpha).bake(16);
  job.opacityUnitDistance = 1.0;
  job.camera.orthographic = true;
  job.camera.eye = {-20.0 - 1.0 / 128.0, 7.5, 7.5};
  job.camera.target = {0.0, 7.5, 7.5};
  job.camera.up = {0.0, 0.0, 1.0};
  job.camera.orthoHeight = 8.0;
  job.settings.width = job.settings.height = 8;
  job.settings.step = step;
  job.settings.earlyTermination = 1.0;
  job.settings.background = {0.0, 0.0, 0.0, 0.0};
  // Exact double-precision correction; the float table form is tested separately.
  job.settings.opacityCorrection = OpacityCorrection::PerSample;
  return job;
}

TEST(ReferenceRaycaster, ConstantExtinctionSlabMatchesBeerLambert) {
  const Volume v = constantVolume({16, 16, 16}, 1.0f);
  for (double a : {0.001, 0.05, 0.2, 0.6}) {
    const double sigma = -std::log(1.0 - a);  // per mm, unit distance 1 mm
    const double expected = 1.0 - std::exp(-sigma * 16.0);
    RenderJob job = slabJob(v, a, 0.5);
    for (OpacityCorrection mode : {OpacityCorrection::PerSample, OpacityCorrection::Table}) {
      job.settings.opacityCorrection = mode;
      const Image img = renderReference(job, nullptr, 1);
      // Table mode stores corrected opacities as float (as uploaded): 1e-6 still holds.
      for (const auto& px : img.rgba)
        ASSERT_NEAR(px.a, expected, 1e-6) << "alpha " << a << " " << opacityCorrectionName(mode);
    }
  }
}

TEST(ReferenceRaycaster, OpacityCorrectionMakesTheResultStepIndependent) {
  const Volume v = constantVolume({16, 16, 16}, 1.0f);
  RenderJob coarse = slabJob(v, 0.1, 1.0);
  const RayResult ref = traceReferenceRay(coarse, cameraRay(coarse.camera, 3, 3, 8, 8));
  EXPECT_EQ(ref.samples, 16u);
  for (double step : {0.5, 0.25, 0.125, 0.0625}) {
    RenderJob job = slabJob(v, 0.1, step);
    const RayResult r = traceReferenceRay(job, cameraRay(job.camera, 3, 3, 8, 8));
    EXPECT_EQ(r.samples, std::uint64_t(16.0 / step + 0.5)) << step;
    EXPECT_NEAR(r.rgba.a, ref.rgba.a, 1e-12) << step;
    // Colour is premultiplied: constant colour times opacity.
    EXPECT_NEAR(r.rgba.r, ref.rgba.a * 1.0, 1e-12);
    EXPECT_NEAR(r.rgba.g, ref.rgba.a * 0.5, 1e-12);
  }
}

TEST(ReferenceRaycaster, TransparentTfShowsTheBackgroundExactly) {
  const Volume v = constantVolume({16, 16, 16}, 1.0f);
  RenderJob job = slabJob(v, 0.0, 0.5);
  job.settings.background = {0.2, 0.3, 0.4, 1.0};
  const Image img = renderReference(job, nullptr, 2);
  for (const auto& px : img.rgba) {
    EXPECT_FLOAT_EQ(px.r, 0.2f);
    EXPECT_FLOAT_EQ(px.b, 0.4f);
    EXPECT_FLOAT_EQ(px.a, 1.0f);
  }
  for (float d : img.depth) EXPECT_TRUE(std::isinf(d));
}

TEST(ReferenceRaycaster, NonFiniteVoxelsAreTransparentNotBlack) {
  Volume v = constantVolume({16, 16, 16}, 1.0f);
  for (std::size_t i = 0; i < v.voxelCount(); ++i)
    v.as<float>()[i] = std::numeric_limits<float>::quiet_NaN();
  const Image img = renderReference(slabJob(v, 0.5, 0.5), nullptr, 1);
  for (const auto& px : img.rgba) {
    EXPECT_TRUE(std::isfinite(px.a));
    EXPECT_EQ(px.a, 0.0f);
  }
}

TEST(ReferenceRaycaster, DepthIsWhereOpacityFirstReachesOneHalf) {
  const Volume v = constantVolume({16, 16, 16}, 1.0f);
  RenderJob job = slabJob(v, 0.2, 0.5);
  const RayResult r = traceReferenceRay(job, cameraRay(job.camera, 0, 0, 8, 8));
  // Per 0.5 mm sample a' = 1 - 0.8^0.5 = 0.1056; opacity passes 0.5 after n samples with
  // 0.8^(n/2) <= 0.5, i.e. n = 7; the first sample is at t = 20.0.
  EXPECT_NEAR(r.depth, 20.0 + 6 * 0.5, 1e-12);
}

TEST(ReferenceRaycaster, CameraInsideTheVolumeStartsAtTheEye) {
  const Volume v = constantVolume({16, 16, 16}, 1.0f);
  RenderJob job = slabJob(v, 0.1, 0.5);
  job.camera.eye = {7.75, 7.5, 7.5};
  job.camera.target = {20.0, 7.5, 7.5};
  const RayResult r = traceReferenceRay(job, cameraRay(job.camera, 3, 3, 8, 8));
  // From t = 0.0 to t = 7.75 (box face at x = 15.5): samples k = 0..15.
  EXPECT_EQ(r.samples, 16u);
}

TEST(ReferenceRaycaster, HeadlightShadingOfARampFollowsBlinnPhong) {
  // Value grows along +x: the normal points to -x, towards an eye on the -x side.
  Volume v({16, 16, 16}, VoxelType::F32);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) v.setStored(i, j, k, 0.01 * i + 1.0);
  RenderJob job = slabJob(v, 0.3, 0.5);
  job.settings.shading = true;
  RenderJob flat = job;
  flat.settings.shading = false;
  const RayResult shaded = traceReferenceRay(job, cameraRay(job.camera, 3, 3, 8, 8));
  const RayResult unshaded = traceReferenceRay(flat, cameraRay(flat.camera, 3, 3, 8, 8));
  const ShadingParams& sp = job.shadingParams;
  // |n.l| = 1 everywhere: every sample's colour is c * (ka + kd) + ks, clamped to 1.
  const double a = unshaded.rgba.a;
  EXPECT_NEAR(shaded.rgba.a, a, 1e-12);
  EXPECT_NEAR(shaded.rgba.r, a * std::min(1.0, 1.0 * (sp.ambient + sp.diffuse) + sp.specular),
              1e-9);
  EXPECT_NEAR(shaded.rgba.b, a * (0.25 * (sp.ambient + sp.diffuse) + sp.specular), 1e-9);
}

TEST(ReferenceRaycaster, TableAndPerSampleOpacityCorrectionAgreeClosely) {
  // They differ only in whether opacity is corrected before or after the table interpolation.
  Volume v({16, 16, 16}, VoxelType::F32);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) v.setStored(i, j, k, 0.1 * i + 0.05 * j);
  RenderJob job = slabJob(v, 0.0, 0.25);
  job.lut = TransferFunction({{0.0, {1, 1, 1, 0.0}}, {2.5, {1, 0.5, 0.2, 0.8}}}).bake(64);
  job.camera.orthographic = false;
  job.settings.opacityCorrection = OpacityCorrection::Table;
  RenderJob perSample = job;
  perSample.settings.opacityCorrection = OpacityCorrection::PerSample;
  const ImageError e = compareImages(renderReference(job), renderReference(perSample));
  EXPECT_GT(e.maxError, 0.0);  // the two really are different computations
  EXPECT_LT(e.maxError, 2e-3);
}

TEST(ReferenceRaycaster, ResultDoesNotDependOnThreadCount) {
  const Volume v = constantVolume({16, 16, 16}, 1.0f);
  RenderJob job = slabJob(v, 0.3, 0.5);
  job.camera.orthographic = false;
  job.camera.fovYDegrees = 40.0;
  const Image a = renderReference(job, nullptr, 1);
  const Image b = renderReference(job, nullptr, 3);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  for (std::size_t i = 0; i < a.rgba.size(); ++i) EXPECT_EQ(a.rgba[i], b.rgba[i]);
}

}  // namespace
}  // namespace easel
