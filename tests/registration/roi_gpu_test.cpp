// Regions of interest on the GPU against the CPU reference (the same distance grid; float
// against double, and the sampler's interpolation of the distances) for every de-emphasis mode,
// shading, pre-classification, analytic evaluation and a step margin; the shader keys and GPU
// memory; goldens of the torso with and without the region.
#include <gtest/gtest.h>

#include "classify/lattice_filters.h"
#include "classify/nmd_cache.h"
#include "renderer/gl/objects.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/reference/feature_opacity.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/classify/conditions_test_util.h"
#include "tests/classify/pocket_volume.h"
#include "tests/raycast/expect_close.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/registration/roi_test_util.h"
#include "tests/support/golden.h"

namespace easel {
namespace {

using RoiGpu = test::GpuTest;

// The distances change by at most 12.5 mm per grid voxel; with 8 fractional bits of
// interpolation weight a sample's distance is off by up to 0.05 mm, a factor by 0.05 / 40 of its
// range: the float bound holds.
TEST_F(RoiGpu, MatchesTheReference) {
  for (DeEmphasis mode : {DeEmphasis::Opacity, DeEmphasis::Saturation, DeEmphasis::Both})
    for (bool shading : {false, true}) {
      RenderJob job = test::roiJob(mode);
      job.settings.shading = shading;
      test::expectClose(job, test::kFloatBound,
                        std::string(deEmphasisName(mode)) + (shading ? "-shaded" : ""));
    }
  RenderJob pre = test::roiJob(DeEmphasis::Both);
  pre.settings.classification = Classification::Pre;
  test::expectClose(pre, test::kFloatBound, "pre-classified");
  RenderJob analytic = test::roiJob(DeEmphasis::Opacity);
  analytic.settings.tfEvaluation = TfEvaluation::Analytic;
  test::expectClose(analytic, test::kFloatBound, "analytic");
  RenderJob floor0 = test::roiJob(DeEmphasis::Opacity, 40.0, 0.0);
  floor0.settings.emptySpaceSkipping = false;
  test::expectClose(floor0, test::kFloatBound, "floor0-noskip");
}

// A margin of 0 is a step at the region's surface: samples within the interpolation error of
// d = 0 may fall on either side, so a few pixels differ more.
TEST_F(RoiGpu, StepMarginMatchesTheReferenceExceptAtTheSurface) {
  test::expectClose(test::roiJob(DeEmphasis::Opacity, 0.0, 0.2), {5e-3, 0.25, 0.02}, "step");
}

// Spatial conditions and regions of interest in one frame: "air near blood" on the pocket
// phantom with a region around its centre. The two factors multiply (checked sample by sample
// in the reference, at a step of one opacity unit so that correction leaves alpha alone), and
// the GPU agrees with the reference for table and analytic evaluation.
TEST_F(RoiGpu, ConditionsAndRegionsMultiply) {
  const Volume v = test::pocketVolume();
  const glm::dvec3 centre = v.worldBounds().centre();
  ScalarGrid d = makeGrid(v.dims(), v.voxelToWorld);
  for (int k = 0; k < v.dims()[2]; ++k)
    for (int j = 0; j < v.dims()[1]; ++j)
      for (int i = 0; i < v.dims()[0]; ++i)
        d.at(i, j, k) = float(
            glm::length(glm::dvec3(v.voxelToWorld * glm::dvec4(i, j, k, 1.0)) - centre) - 8.0);
  const auto distance = std::make_shared<const ScalarGrid>(std::move(d));
  for (TfEvaluation eval : {TfEvaluation::Table, TfEvaluation::Analytic}) {
    NmdCache cache;
    const TransferFunction tf = test::withRules(test::airTissueBloodTf(), {"air near blood"});
    RenderJob job;
    job.volume = &v;
    job.camera = Camera::framing(v.worldBounds(), {0.4, 1.0, -0.3}, {0.0, 0.0, 1.0}, 35.0);
    job.settings.width = job.settings.height = 64;
    job.settings.emptySpaceSkipping = false;
    job.settings.tfEvaluation = eval;
    setTransferFunction(job, tf);
    job.nmd = cache.update(v, tf, 2);
    job.opacityUnitDistance = job.worldStep();
    RenderJob conditionsOnly = job;
    job.roi.distance = distance;
    job.roi.deEmphasis = {10.0, 0.05, DeEmphasis::Opacity};
    std::vector<glm::dvec3> points;
    for (int n = 0; n < 400; ++n)
      points.push_back(glm::dvec3(2.0 + 0.09 * n, 19.5 + 9.0 * std::sin(0.1 * n), 20.0));
    const auto both = referenceSamples(job, points);
    const auto alone = referenceSamples(conditionsOnly, points);
    int deEmphasised = 0;
    for (std::size_t n = 0; n < points.size(); ++n) {
      // The distance grid shares the volume's lattice: read at the sample's index position.
      const double factor = job.roi.deEmphasis.factor(sampleTrilinear(*distance, points[n]));
      EXPECT_NEAR(both[n].a, alone[n].a * factor, 1e-12) << n;
      if (factor < 1.0 && alone[n].a > 0.0) ++deEmphasised;
    }
    EXPECT_GT(deEmphasised, 50);
    test::expectClose(job, test::kFloatBound,
                      std::string("conditions-roi-") + tfEvaluationName(eval));
  }
}

TEST_F(RoiGpu, ShaderKeysAndGpuMemoryFollowTheScene) {
  RenderJob job = test::roiJob(DeEmphasis::Saturation);
  const ShaderKey key = shaderKeyFor(job);
  EXPECT_TRUE(key.roi);
  EXPECT_EQ(key.defines().count("ROI_DISTANCE"), 1u);
  EXPECT_EQ(key.defines().count("ROI_SATURATION"), 1u);
  EXPECT_EQ(key.defines().count("ROI_OPACITY"), 0u);
  EXPECT_TRUE(key.opacityPerSample);  // the correction follows the de-emphasis
  EXPECT_NE(key.name().find("-roi-saturation"), std::string::npos);
  GpuRaycaster gpu;
  gpu.render(job);
  auto roiTextures = [] {
    int n = 0;
    for (const gl::Allocation& a : gl::liveAllocations())
      if (a.label.find("region-of-interest distances (28x28x28)") != std::string::npos) ++n;
    return n;
  };
  EXPECT_EQ(roiTextures(), 1);
  job.roi = RoiJob();
  const ShaderKey plain = shaderKeyFor(job);
  EXPECT_FALSE(plain.roi);
  EXPECT_EQ(plain.defines().count("ROI_DISTANCE"), 0u);
  gpu.render(job);
  EXPECT_EQ(roiTextures(), 0);  // a frame without regions frees their texture
}

TEST_F(RoiGpu, PreIntegrationIsRefused) {
  RenderJob job = test::roiJob(DeEmphasis::Opacity);
  job.settings.classification = Classification::PreIntegrated;
  try {
    shaderKeyFor(job);
    FAIL() << "pre-integration with regions of interest was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("use classification \"post\" or \"pre\""),
              std::string::npos)
        << e.what();
  }
}

// The torso with the region around the heart: the plain render, and context faded by opacity
// and by saturation. Inside the region the three agree; outside they must differ.
TEST_F(RoiGpu, Goldens) {
  GpuRaycaster gpu;
  RenderJob plain = test::roiJob(DeEmphasis::Opacity, 40.0, 0.1, 128);
  plain.roi = RoiJob();
  const Image p = gpu.render(plain);
  EXPECT_TRUE(test::matchesGolden(p, "roi-torso-plain"));
  for (DeEmphasis mode : {DeEmphasis::Opacity, DeEmphasis::Saturation}) {
    const Image r = gpu.render(test::roiJob(mode, 40.0, 0.1, 128));
    EXPECT_TRUE(test::matchesGolden(r, std::string("roi-torso-") + deEmphasisName(mode)));
    EXPECT_GT(compareImages(r, p).maxError, 0.2) << deEmphasisName(mode);
  }
}

}  // namespace
}  // namespace easel
