#include <gtest/gtest.h>

#include "renderer/raycast/shader_key.h"
#include "renderer/render_job.h"
#include "tests/tf/tf_test_util.h"

namespace easel {
namespace {

TEST(ShaderKey, DefinesOnlyWhatTheSettingsUse) {
  RenderSettings s;
  s.kernel = Kernel::Trilinear;
  s.shading = false;
  s.emptySpaceSkipping = false;
  const auto d = shaderKeyFor(s).defines();
  EXPECT_EQ(d.size(), 2u);
  EXPECT_TRUE(d.count("KERNEL_TRILINEAR"));
  EXPECT_TRUE(d.count("TF_TABLE_1D"));
  s.shading = true;
  s.emptySpaceSkipping = true;
  s.kernel = Kernel::TricubicBSpline;
  const ShaderKey k = shaderKeyFor(s);
  EXPECT_EQ(k.defines().size(), 4u);
  EXPECT_EQ(k.name(), "raycast-tricubic-shaded-skip");
  EXPECT_FALSE(k == shaderKeyFor(RenderSettings{}));
}

Widget widget(WidgetShape shape, std::array<double, 4> p, WidgetAxes axes = WidgetAxes::Value) {
  return test::makeWidget(shape, p, {1, 1, 1}, 1.0, axes);
}

TEST(ShaderKey, AnalyticKeyCompilesOnlyTheShapesTheFunctionHas) {
  RenderJob job;
  Widget off = widget(WidgetShape::Box, {5, 6, 0, 0});
  off.enabled = false;
  setTransferFunction(job, TransferFunction({widget(WidgetShape::Gaussian, {0, 1, 0, 0}),
                                             widget(WidgetShape::Ramp, {0, 1, 0, 0}), off},
                                            CombineRule::Additive));
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  const ShaderKey k = shaderKeyFor(job);
  const auto d = k.defines();
  EXPECT_TRUE(d.count("TF_ANALYTIC"));
  EXPECT_TRUE(d.count("WIDGET_GAUSSIAN"));
  EXPECT_TRUE(d.count("WIDGET_RAMP"));
  EXPECT_FALSE(d.count("WIDGET_BOX"));  // disabled: not drawn, not compiled
  EXPECT_TRUE(d.count("TF_COMBINE_ADDITIVE"));
  EXPECT_TRUE(k.opacityPerSample);  // no table to hold corrected opacities
  EXPECT_EQ(k.name(), "raycast-trilinear-analytic-gaussian-ramp-additive-skip-persample");
}

TEST(ShaderKey, GradientFunctionsUseTheirTableAndTheGradient) {
  RenderJob job;
  setTransferFunction(
      job, TransferFunction({widget(WidgetShape::Ellipse, {100, 50, 20, 20},
                                    WidgetAxes::ValueGradient)},
                            CombineRule::MaxOpacity));
  const ShaderKey k = shaderKeyFor(job);
  EXPECT_EQ(k.tfSource, TfSource::Table2D);
  EXPECT_TRUE(k.defines().count("TF_USES_GRADIENT"));
  job.settings.classification = Classification::PreIntegrated;
  EXPECT_THROW(shaderKeyFor(job), Error);
}

TEST(ShaderKey, PreIntegrationNeitherCorrectsNorSkips) {
  RenderJob job;
  setTransferFunction(job, TransferFunction({{0.0, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 1}}}));
  job.settings.classification = Classification::PreIntegrated;
  job.settings.opacityCorrection = OpacityCorrection::PerSample;
  const ShaderKey k = shaderKeyFor(job);
  EXPECT_FALSE(k.opacityPerSample);
  EXPECT_FALSE(k.emptySpaceSkipping);
  EXPECT_TRUE(k.defines().count("CLASSIFY_PREINTEGRATED"));
}

TEST(ShaderKey, ImpossibleCombinationsSayWhatToChange) {
  RenderJob job;
  job.lut = TransferFunction({{0.0, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 1}}}).bake(8);
  job.settings.tfEvaluation = TfEvaluation::Analytic;  // a table alone has no widgets
  try {
    shaderKeyFor(job);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("use tf_evaluation \"table\""), std::string::npos);
  }
  job.settings.tfEvaluation = TfEvaluation::Table;
  job.settings.classification = Classification::Pre;
  job.settings.kernel = Kernel::TricubicBSpline;
  EXPECT_THROW(shaderKeyFor(job), Error);
  // A function over two channels needs a volume of two; a 1D one, a volume of one.
  RenderJob two;
  setTransferFunction(two, TransferFunction({widget(WidgetShape::Rectangle, {0, 1, 0, 1},
                                                    WidgetAxes::TwoChannels)},
                                            CombineRule::MaxOpacity));
  const Volume scalar({4, 4, 4}, VoxelType::I16), pair({4, 4, 4}, VoxelType::I16, 2);
  two.volume = &scalar;
  EXPECT_THROW(shaderKeyFor(two), Error);
  two.volume = &pair;
  EXPECT_TRUE(shaderKeyFor(two).twoChannels);
  two.settings.channelLayout = ChannelLayout::Separate;
  EXPECT_TRUE(shaderKeyFor(two).separateChannels);
  EXPECT_NE(shaderKeyFor(two).name().find("channels2-separate"), std::string::npos);
  job.volume = &pair;
  job.settings.classification = Classification::Post;
  job.settings.kernel = Kernel::Trilinear;
  EXPECT_THROW(shaderKeyFor(job), Error);  // a 1D function on two channels: pick one
}

}  // namespace
}  // namespace easel
