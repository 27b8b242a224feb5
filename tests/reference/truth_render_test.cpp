// The ground-truth renderer: where the true value is what nearest-neighbour reconstruction
// gives it matches the reference exactly; through the sinus phantom it sees the right materials
// in the right order and composites them as the product of their transmittances.
#include "renderer/reference/truth_render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "data/error.h"
#include "data/phantom/partial_volume_phantom.h"
#include "data/phantom/sinus_phantom.h"

namespace easel {
namespace {

constexpr glm::dvec3 kSoftColour{0.9, 0.4, 0.3};

// Only soft tissue (40 HU) is opaque, `alpha` per mm; air and bone are transparent.
TransferFunction softOnly(double alpha) {
  return TransferFunction({{-1000.0, {0.1, 0.1, 0.1, 0.0}},
                           {-100.0, {0.1, 0.1, 0.1, 0.0}},
                           {40.0, glm::dvec4(kSoftColour, alpha)},
                           {200.0, {1.0, 1.0, 1.0, 0.0}},
                           {1000.0, {1.0, 1.0, 1.0, 0.0}}});
}

// An orthographic view along +axis `dir` from `eye`, `px` pixels over `height` mm.
RenderJob viewJob(const Volume& v, const TransferFunction& tf, glm::dvec3 eye, glm::dvec3 dir,
                  glm::dvec3 up, int px, double height) {
  RenderJob job;
  job.volume = &v;
  setTransferFunction(job, tf);
  job.camera.orthographic = true;
  job.camera.eye = eye;
  job.camera.target = eye + dir;
  job.camera.up = up;
  job.camera.orthoHeight = height;
  job.settings.width = job.settings.height = px;
  job.settings.step = 0.5;
  job.settings.kernel = Kernel::Nearest;
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  job.settings.opacityCorrection = OpacityCorrection::PerSample;
  job.settings.earlyTermination = 1.0;
  job.settings.background = {0.2, 0.3, 0.4, 1.0};
  return job;
}

TEST(TruthRender, MatchesTheReferenceWhereReconstructionIsExact) {
  // Hard-edged slabs sampled at voxel centres: inside the soft slab (|x| < 8 mm), nearest
  // reconstruction returns the nominal value, so truth and reference must agree to rounding.
  PhantomOptions o;
  o.dims = {48, 16, 16};
  o.psfSigma = 0.0;
  const PartialVolumePhantom slabs(o);
  const Volume v = slabs.sample();
  auto truth = [&](const glm::dvec3& p) {
    switch (slabs.material(p)) {
      case Material::Air: return PartialVolumePhantom::kAirHU;
      case Material::SoftTissue: return PartialVolumePhantom::kSoftTissueHU;
      default: return PartialVolumePhantom::kBoneHU;
    }
  };
  // Rays along +y through x in [-2, 2] mm, far from the slab edges at +-8 mm.
  const RenderJob job =
      viewJob(v, softOnly(0.05), {0.0, -50.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}, 4, 4.0);
  const Image ref = renderReference(job, nullptr, 1);
  const Image got = renderTruth(job, truth, 2);
  ASSERT_EQ(ref.rgba.size(), got.rgba.size());
  for (std::size_t i = 0; i < ref.rgba.size(); ++i)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got.rgba[i][c], ref.rgba[i][c], 1e-9) << i << " " << c;
  ASSERT_EQ(ref.depth, got.depth);
  // The soft tissue is really seen (16 mm of it at 5 % per mm), so the test is not vacuous.
  EXPECT_GT(got.rgba[0].a, 0.5);

  const Ray ray = cameraRay(job.camera, 1, 2, 4, 4);
  const RayResult a = traceReferenceRay(job, ray), b = traceTruthRay(job, ray, truth);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_NEAR(glm::length(a.rgba - b.rgba), 0.0, 1e-12);
  EXPECT_EQ(a.depth, b.depth);
}

class TruthRenderSinus : public ::testing::Test {
 protected:
  // 32^3 at 1 mm: R1 = 4.8, R2 = 8.8, R3 = 12.8 mm, box [-16, 16] mm.
  TruthRenderSinus() : phantom_(options()), volume_(phantom_.sample()) {}

  static PhantomOptions options() {
    PhantomOptions o;
    o.dims = {32, 32, 32};
    return o;
  }
  double trueValue(const glm::dvec3& p) const {
    return SinusPhantom::nominalHU(phantom_.material(p));
  }

  SinusPhantom phantom_;
  Volume volume_;
};

TEST_F(TruthRenderSinus, ARayThroughOutsideAirOnlyShowsTheBackground) {
  // x = 14 mm lies outside R3 everywhere along a ray parallel to z.
  const RenderJob job =
      viewJob(volume_, softOnly(0.3), {14.0, 0.0, -60.0}, {0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, 1, 1.0);
  const Image img = renderTruth(job, [&](const glm::dvec3& p) { return trueValue(p); }, 1);
  const glm::vec4 bg(job.settings.background);
  EXPECT_EQ(img.at(0, 0), bg);
  EXPECT_TRUE(std::isinf(img.depth[0]));
}

TEST_F(TruthRenderSinus, ARayThroughTheCentreCompositesTheSoftSegments) {
  // Along +z through the centre; the eye offset of 1/8 mm keeps every boundary (and the box's
  // faces) between lattice points, so each 4 mm shell holds exactly 8 samples of 0.5 mm.
  const double a0 = 0.07;
  const RenderJob job = viewJob(volume_, softOnly(a0), {0.0, 0.0, -100.125}, {0.0, 0.0, 1.0},
                                {0.0, 1.0, 0.0}, 1, 1.0);
  std::vector<std::pair<Material, int>> runs;
  auto value = [&](const glm::dvec3& p) {
    const Material m = phantom_.material(p);
    if (runs.empty() || runs.back().first != m) runs.push_back({m, 0});
    ++runs.back().second;
    return SinusPhantom::nominalHU(m);
  };
  const RayResult r = traceTruthRay(job, cameraRay(job.camera, 0, 0, 1, 1), value);
  EXPECT_EQ(r.samples, 64u);
  const std::vector<std::pair<Material, int>> expected = {
      {Material::Air, 6},  {Material::SoftTissue, 8}, {Material::Bone, 8}, {Material::Air, 19},
      {Material::Bone, 8}, {Material::SoftTissue, 8}, {Material::Air, 7}};
  ASSERT_EQ(runs.size(), expected.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].first, expected[i].first) << i << ": " << materialName(runs[i].first);
    EXPECT_EQ(runs[i].second, expected[i].second) << i;
  }
  // Each soft shell is R3 - R2 = 4 mm thick along the axis; opacity is per mm.
  const double shell = phantom_.r3() - phantom_.r2();
  const double transmittance = std::pow(1.0 - a0, shell) * std::pow(1.0 - a0, shell);
  EXPECT_NEAR(r.rgba.a, 1.0 - transmittance, 1e-12);
  EXPECT_NEAR(glm::length(glm::dvec3(r.rgba) - kSoftColour * r.rgba.a), 0.0, 1e-12);

  // The image adds the background behind what is left.
  const Image img = renderTruth(job, [&](const glm::dvec3& p) { return trueValue(p); }, 1);
  const glm::dvec4 bg = job.settings.background;
  const glm::dvec3 rgb = glm::dvec3(r.rgba) + (1.0 - r.rgba.a) * glm::dvec3(bg);
  EXPECT_NEAR(img.at(0, 0).r, rgb.r, 1e-6);
  EXPECT_NEAR(img.at(0, 0).a, 1.0, 1e-6);
  EXPECT_EQ(img.depth[0], float(r.depth));
}

TEST_F(TruthRenderSinus, EarlyTerminationStopsTheRay) {
  RenderJob job = viewJob(volume_, softOnly(0.9), {0.0, 0.0, -100.125}, {0.0, 0.0, 1.0},
                          {0.0, 1.0, 0.0}, 1, 1.0);
  job.settings.earlyTermination = 0.95;
  const RayResult r = traceTruthRay(job, cameraRay(job.camera, 0, 0, 1, 1),
                                    [&](const glm::dvec3& p) { return trueValue(p); });
  // Each 0.5 mm sample of 90 %-per-mm tissue keeps 0.1^0.5 of the light: after the soft
  // samples 1, 2, 3 the opacity is 0.68, 0.9, 0.968, so the third stops the ray (6 air before).
  EXPECT_EQ(r.samples, 6u + 3u);
  EXPECT_NEAR(r.rgba.a, 1.0 - std::pow(0.1, 1.5), 1e-12);
  // Depth is the first soft sample's t (it alone passes 0.5): z = -12.625, 100.125 mm behind.
  EXPECT_DOUBLE_EQ(r.depth, 87.5);
}

TEST_F(TruthRenderSinus, RejectsJobsItCannotRender) {
  auto expectError = [&](const RenderJob& job, const std::string& fragment) {
    try {
      renderTruth(job, [](const glm::dvec3&) { return 0.0; }, 1);
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  const RenderJob good =
      viewJob(volume_, softOnly(0.1), {0.0, 0.0, -50.0}, {0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, 1, 1.0);
  RenderJob job = good;
  job.volume = nullptr;
  expectError(job, "no volume");
  job = good;
  job.tf = TransferFunction();
  expectError(job, "no widgets");
  job = good;
  job.settings.step = 0.0;
  expectError(job, "step must be positive");
  job = good;
  job.settings.clipping.planes.push_back({glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 0.0)});
  expectError(job, "the job clips");
}

}  // namespace
}  // namespace easel
