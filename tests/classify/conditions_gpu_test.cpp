// Spatial conditions on the GPU against the CPU reference (same NMD, same formulas; float
// against double), for every de-emphasis mode, both conjunctions, several rules and materials,
// and the frame's shader: nothing of the conditions without rules, one channel for one material.
#include <gtest/gtest.h>

#include "classify/nmd_cache.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/classify/conditions_test_util.h"
#include "tests/classify/pocket_volume.h"
#include "tests/raycast/expect_close.h"
#include "tests/raycast/gpu_fixture.h"

namespace easel {
namespace {

using ConditionsGpu = test::GpuTest;

RenderJob pocketJob(const Volume& v, const TransferFunction& tf, NmdCache& cache) {
  RenderJob job;
  job.volume = &v;
  job.camera = Camera::framing(v.worldBounds(), {0.4, 1.0, -0.3}, {0.0, 0.0, 1.0}, 35.0);
  job.settings.width = job.settings.height = 64;
  job.settings.step = 0.5;
  job.settings.emptySpaceSkipping = false;
  job.settings.background = {0.05, 0.05, 0.1, 1.0};
  setTransferFunction(job, tf);
  job.nmd = cache.update(v, tf, 2);
  return job;
}

TEST_F(ConditionsGpu, EveryModeMatchesTheReference) {
  const Volume v = test::pocketVolume();
  for (TfEvaluation eval : {TfEvaluation::Table, TfEvaluation::Analytic})
    for (DeEmphasis mode : {DeEmphasis::Opacity, DeEmphasis::Saturation, DeEmphasis::Both}) {
      NmdCache cache;
      RenderJob job =
          pocketJob(v, test::withRules(test::airTissueBloodTf(), {"air near blood"}, mode), cache);
      job.settings.tfEvaluation = eval;
      test::expectClose(job, test::kFloatBound,
                        std::string(tfEvaluationName(eval)) + "-" + deEmphasisName(mode));
    }
}

TEST_F(ConditionsGpu, GroupTablesAgreeWithPerWidgetEvaluation) {
  // The tables' only approximation is their interpolation (1024 entries over the widgets).
  const Volume v = test::pocketVolume();
  for (DeEmphasis mode : {DeEmphasis::Opacity, DeEmphasis::Both}) {
    NmdCache cache;
    RenderJob job =
        pocketJob(v, test::withRules(test::airTissueBloodTf(), {"air near blood"}, mode), cache);
    const Image tables = renderReference(job);
    job.settings.tfEvaluation = TfEvaluation::Analytic;
    const ImageError e = compareImages(tables, renderReference(job));
    std::printf("[%s] group tables against per-widget: rmse %.2e max %.2e\n", deEmphasisName(mode),
                e.rmse, e.maxError);
    EXPECT_LT(e.rmse, 2e-3);
    EXPECT_LT(e.maxError, 2e-2);
  }
}

TEST_F(ConditionsGpu, SeveralRulesMaterialsAndConjunctionsMatchTheReference) {
  const Volume v = test::pocketVolume();
  TransferFunction tf =
      test::withRules(test::airTissueBloodTf(),
                      {"air near blood > 0.3 and not near soft-tissue > 0.6 or inside blood",
                       "soft-tissue not near air"});
  for (ConditionAnd conj : {ConditionAnd::Min, ConditionAnd::Product}) {
    tf.conditions.conjunction = conj;
    tf.conditions.rampWidth = 0.3;
    NmdCache cache;
    RenderJob job = pocketJob(v, tf, cache);
    job.settings.shading = true;
    job.settings.emptySpaceSkipping = true;  // conditions only lower opacity: the bound holds
    job.settings.skipBlock = 4;
    test::expectClose(job, test::kFloatBound, conditionAndName(conj));
  }
}

TEST_F(ConditionsGpu, GradientFunctionsAreConditionedPerWidget) {
  // A 2D widget over (value, gradient magnitude) shows the walls between materials; the rule
  // keeps the walls near blood. Its classifier sees the gradient at each voxel.
  const Volume v = test::pocketVolume();
  std::vector<Widget> w = test::airTissueBloodTf().widgets();
  Widget wall = test::makeWidget(WidgetShape::Rectangle, {-900, 250, 40, 1e4}, {0.9, 0.9, 0.3},
                                 0.3, WidgetAxes::ValueGradient);
  wall.label = "wall";
  w.push_back(wall);
  const TransferFunction tf = test::withRules(TransferFunction(w, CombineRule::MaxOpacity, "walls"),
                                              {"wall near blood > 0.2"});
  NmdCache cache;
  const RenderJob job = pocketJob(v, tf, cache);
  ASSERT_TRUE(job.analyticEvaluation());  // no group tables in 2D
  GpuRaycaster gpu;
  RaycastStats stats;
  gpu.render(job, &stats);
  EXPECT_EQ(stats.key.tfSource, TfSource::Analytic);
  EXPECT_TRUE(stats.key.tfUsesGradient);
  test::expectClose(job, test::kFloatBound, "gradient");
}

TEST_F(ConditionsGpu, BricksWhereNoRuleCanBeMetAreSkipped) {
  // Outer air under "air near blood": the NMD over those bricks shows no blood, so the air
  // widget is transparent there and nothing else is visible; the picture does not change.
  const Volume v = test::pocketVolume();
  NmdCache cache;
  RenderJob job =
      pocketJob(v, test::withRules(test::airTissueBloodTf(), {"air near blood"}), cache);
  job.settings.skipBlock = 4;
  GpuRaycaster gpu;
  RaycastStats all, skipped;
  const Image full = gpu.render(job, &all);
  job.settings.emptySpaceSkipping = true;
  const Image fast = gpu.render(job, &skipped);
  ASSERT_TRUE(skipped.key.emptySpaceSkipping) << skipped.occupiedBrickFraction;
  EXPECT_LT(skipped.samples, all.samples * 3 / 4);  // the outer air is about a third of the rays
  EXPECT_LT(compareImages(fast, full).maxError, 1e-6);
  std::printf("occupied bricks %.1f%%, samples %llu -> %llu\n",
              100.0 * skipped.occupiedBrickFraction, (unsigned long long)all.samples,
              (unsigned long long)skipped.samples);
}

TEST_F(ConditionsGpu, ConditionsChangeThePicture) {
  // Not a tautology: the conditioned image differs from the plain one where outer air was.
  const Volume v = test::pocketVolume();
  NmdCache cache;
  RenderJob plain = pocketJob(v, test::airTissueBloodTf(), cache);
  RenderJob conditioned =
      pocketJob(v, test::withRules(test::airTissueBloodTf(), {"air near blood"}), cache);
  GpuRaycaster gpu;
  const ImageError e = compareImages(gpu.render(plain), gpu.render(conditioned));
  EXPECT_GT(e.maxError, 0.05);
}

TEST_F(ConditionsGpu, TheShaderHoldsOnlyWhatTheRulesNeed) {
  const Volume v = test::pocketVolume();
  NmdCache cache;
  GpuRaycaster gpu;
  RaycastStats stats;
  gpu.render(pocketJob(v, test::airTissueBloodTf(), cache), &stats);
  EXPECT_EQ(stats.key.defines().count("SPATIAL_CONDITIONS"), 0u);
  EXPECT_EQ(stats.key.tfSource, TfSource::Table1D);
  gpu.render(pocketJob(v, test::withRules(test::airTissueBloodTf(), {"air near blood"}), cache),
             &stats);
  const auto d = stats.key.defines();
  EXPECT_EQ(d.at("SPATIAL_CONDITIONS"), "1");
  EXPECT_EQ(d.at("NMD_CHANNELS"), "1");
  EXPECT_EQ(d.at("CONDITION_RULES"), "1");
  EXPECT_EQ(d.count("DEEMPHASIS_SATURATION"), 0u);
  EXPECT_EQ(stats.key.tfSource, TfSource::GroupTables);
  EXPECT_EQ(d.count("TF_TABLE_1D"), 0u);
}

TEST_F(ConditionsGpu, JobsThatCannotBeDrawnAreRefused) {
  const Volume v = test::pocketVolume();
  NmdCache cache;
  RenderJob job =
      pocketJob(v, test::withRules(test::airTissueBloodTf(), {"air near blood"}), cache);
  RenderJob missing = job;
  missing.nmd = nullptr;
  GpuRaycaster gpu;
  EXPECT_HAS(test::errorOf([&] { gpu.render(missing); }), "no neighbourhood meta-data");
  EXPECT_HAS(test::errorOf([&] { renderReference(missing); }), "no neighbourhood meta-data");
  RenderJob pre = job;
  pre.settings.classification = Classification::Pre;
  EXPECT_HAS(test::errorOf([&] { gpu.render(pre); }), "classification \"post\"");
  // NMD of another grid (the block size changed after it was computed).
  RenderJob stale = job;
  TransferFunction tf = job.tf;
  tf.conditions.nmd.blockSize = 4;
  setTransferFunction(stale, tf);
  EXPECT_HAS(test::errorOf([&] { gpu.render(stale); }), "no neighbourhood meta-data");
}

}  // namespace
}  // namespace easel
