// The quality ladder: its Pareto front and CSV (known answers), resampling, and a quick ladder
// on the GPU whose rows behave as the image model says they must.
#include <gtest/gtest.h>

#include <map>

#include "renderer/quality/quality_ladder.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/raycast/scenes.h"

namespace easel {
namespace {

QualityRow row(const char* setting, double ms, double rmse) {
  QualityRow r;
  r.knob = "step";
  r.setting = setting;
  r.milliseconds = ms;
  r.error.rmse = rmse;
  return r;
}

TEST(QualityLadder, ParetoFrontKeepsOnlyUndominatedRows) {
  std::vector<QualityRow> rows = {row("a", 10, 0.1), row("b", 20, 0.01), row("c", 30, 0.05),
                                  row("d", 10, 0.1), row("e", 5, 0.5), row("f", 40, 0.001)};
  markParetoFront(rows);
  std::map<std::string, bool> front;
  for (const auto& r : rows) front[r.setting] = r.pareto;
  EXPECT_TRUE(front["a"]);
  EXPECT_TRUE(front["d"]);   // a tie in both keeps both
  EXPECT_TRUE(front["b"]);
  EXPECT_FALSE(front["c"]);  // b is faster and more accurate
  EXPECT_TRUE(front["e"]);
  EXPECT_TRUE(front["f"]);
}

TEST(QualityLadder, CsvHasAHeaderAndOneLinePerRow) {
  std::vector<QualityRow> rows = {row("0.5", 1.5, 2e-3)};
  rows[0].pareto = true;
  rows[0].variant = "raycast-trilinear";
  EXPECT_EQ(qualityCsv(rows),
            "knob,setting,ms,rmse,max_error,fraction_over_1_255,pareto,variant\n"
            "step,0.5,1.5,0.002,0,0,1,raycast-trilinear\n");
}

TEST(QualityLadder, ResamplingIsIdentityAtTheSameSizeAndKeepsConstants) {
  Image a(4, 3);
  for (auto& p : a.rgba) p = glm::vec4(0.25f, 0.5f, 0.75f, 1.0f);
  a.at(1, 1) = glm::vec4(1.0f);
  const Image same = resampleBilinear(a, 4, 3);
  EXPECT_EQ(same.rgba, a.rgba);
  Image c(2, 2);
  for (auto& p : c.rgba) p = glm::vec4(0.25f, 0.5f, 0.75f, 1.0f);
  const Image up = resampleBilinear(c, 7, 5);
  for (const auto& p : up.rgba)
    for (int ch = 0; ch < 4; ++ch)
      EXPECT_NEAR(p[ch], glm::vec4(0.25f, 0.5f, 0.75f, 1.0f)[ch], 1e-6);  // float weights
}

using QualityLadderGpu = test::GpuTest;

TEST_F(QualityLadderGpu, QuickLadderCoversEveryKnobAndFinerStepsAreMoreAccurate) {
  const Volume v = test::blobVolume();
  RenderJob job = test::blobJob(v, 24);
  setTransferFunction(job, test::blobTf());
  GpuRaycaster gpu;
  QualityOptions o;
  o.frames = 1;
  o.quick = true;
  o.referenceStep = 0.125;
  const auto rows = runQualityLadder(gpu, job, o);
  std::map<std::string, int> knobs;
  std::map<std::string, const QualityRow*> bySetting;
  int front = 0;
  for (const auto& r : rows) {
    ++knobs[r.knob];
    bySetting[r.knob + " " + r.setting] = &r;
    front += r.pareto;
    EXPECT_GE(r.error.rmse, 0.0);
    EXPECT_GT(r.milliseconds, 0.0);
  }
  for (const char* k : {"step", "kernel", "classification", "skip_block", "resolution", "tf"})
    EXPECT_GT(knobs[k], 0) << k;
  EXPECT_GE(front, 1);
  // The image model: a finer step is closer to the fine reference; skipping changes nothing.
  EXPECT_LT(bySetting.at("step 0.25")->error.rmse, bySetting.at("step 1")->error.rmse);
  EXPECT_NEAR(bySetting.at("skip_block off")->error.rmse, bySetting.at("skip_block 8")->error.rmse,
              1e-6);
  EXPECT_NE(bySetting.at("classification pre-integrated")->variant.find("pre-integrated"),
            std::string::npos);
}

}  // namespace
}  // namespace easel
