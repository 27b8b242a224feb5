// Every way of classifying (table 1D/2D, analytic widgets, pre-classification, pre-integration)
// on the GPU against the CPU reference, with stated bounds, and the accuracy claims each mode
// makes checked on the reference itself.
#include <gtest/gtest.h>

#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/raycast/expect_close.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/raycast/scenes.h"
#include "tests/tf/tf_test_util.h"

namespace easel {
namespace {

using TfModes = test::GpuTest;

using test::expectClose;
using test::makeWidget;

// One widget of every 1D shape over the blob's values (ball 60..180, bar 220).
TransferFunction everyShape(CombineRule rule) {
  Widget pts;
  pts.shape = WidgetShape::Points;
  pts.opacityPoints = {{150, 0.0}, {170, 0.1}, {175, 0.1}, {185, 0.0}};
  pts.colourPoints = {{150, {0.2, 0.9, 0.2}}, {185, {0.9, 0.9, 0.2}}};
  return TransferFunction({makeWidget(WidgetShape::Trapezoid, {50, 70, 90, 110}, {0.3, 0.5, 0.9}, 0.03),
                           makeWidget(WidgetShape::Gaussian, {130, 8, 0, 0}, {0.9, 0.6, 0.3}, 0.2),
                           makeWidget(WidgetShape::Box, {100, 104, 0, 0}, {0.9, 0.2, 0.2}, 0.3),
                           makeWidget(WidgetShape::Ramp, {200, 220, 0, 0}, {1.0, 1.0, 0.9}, 0.7), pts},
                          rule, "every shape");
}

RenderJob jobWith(const Volume& v, const TransferFunction& tf, int size = 64) {
  RenderJob job = test::blobJob(v, size);
  setTransferFunction(job, tf);
  return job;
}


TEST_F(TfModes, AnalyticMaxOpacityMatchesTheReference) {
  const Volume v = test::blobVolume();
  RenderJob job = jobWith(v, everyShape(CombineRule::MaxOpacity));
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  expectClose(job, test::kFloatBound, "analytic-max");
}

TEST_F(TfModes, AnalyticAdditiveShadedWithSkippingMatchesTheReference) {
  const Volume v = test::blobVolume();
  RenderJob job = jobWith(v, everyShape(CombineRule::Additive));
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  job.settings.shading = true;
  job.settings.emptySpaceSkipping = true;
  job.settings.skipBlock = 4;
  expectClose(job, {2e-3, 3e-2, 0.005}, "analytic-additive-shaded-skip");
}

TEST_F(TfModes, TableOfEveryShapeMatchesTheReference) {
  const Volume v = test::blobVolume();
  expectClose(jobWith(v, everyShape(CombineRule::MaxOpacity)), test::kFloatBound, "table-every-shape");
}

TransferFunction gradientTf() {
  // Boundaries (high gradient) of the ball's shell, and the bar's faces by an arch.
  return TransferFunction(
      {makeWidget(WidgetShape::Ellipse, {120, 12, 60, 8}, {0.9, 0.5, 0.3}, 0.3,
              WidgetAxes::ValueGradient),
       makeWidget(WidgetShape::Triangle, {220, 60, 5, 150}, {1.0, 1.0, 0.9}, 0.6,
              WidgetAxes::ValueGradient),
       makeWidget(WidgetShape::Trapezoid, {50, 60, 80, 90}, {0.3, 0.5, 0.9}, 0.02)},
      CombineRule::MaxOpacity, "gradient");
}

TEST_F(TfModes, GradientTableMatchesTheReference) {
  const Volume v = test::blobVolume();
  RenderJob job = jobWith(v, gradientTf());
  job.settings.tfTableSize = 256;
  expectClose(job, {2e-3, 3e-2, 0.005}, "table2d-gradient");
}

TEST_F(TfModes, GradientAnalyticMatchesTheReference) {
  const Volume v = test::blobVolume();
  RenderJob job = jobWith(v, gradientTf());
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  job.settings.shading = true;
  expectClose(job, {2e-3, 3e-2, 0.005}, "analytic-gradient-shaded");
}

TEST_F(TfModes, PreClassificationMatchesTheReference) {
  const Volume v = test::blobVolume();
  RenderJob job = jobWith(v, everyShape(CombineRule::MaxOpacity));
  job.settings.classification = Classification::Pre;
  expectClose(job, test::kFloatBound, "pre-classified-trilinear");
  job.settings.kernel = Kernel::Nearest;
  job.settings.shading = true;
  expectClose(job, {2e-3, 3e-2, 0.005}, "pre-classified-nearest-shaded");
}

TEST_F(TfModes, PreIntegrationMatchesTheReference) {
  const Volume v = test::blobVolume();
  RenderJob job = jobWith(v, everyShape(CombineRule::MaxOpacity));
  job.settings.classification = Classification::PreIntegrated;
  job.settings.step = 1.0;
  expectClose(job, test::kFloatBound, "pre-integrated");
  job.settings.kernel = Kernel::TricubicBSpline;
  job.settings.shading = true;
  expectClose(job, {2e-3, 3e-2, 0.005}, "pre-integrated-tricubic-shaded");
}

// The claims, on the reference: at a coarse step a sharp TF is missed by post-classification
// and caught by pre-integration; pre-classification blurs; a 4096-entry table is near exact.
TEST(TfModeAccuracy, PreIntegrationBeatsPostClassificationAtACoarseStep) {
  const Volume v = test::blobVolume();
  const TransferFunction sharp(
      {makeWidget(WidgetShape::Box, {100, 104, 0, 0}, {0.9, 0.2, 0.2}, 0.6),
       makeWidget(WidgetShape::Box, {200, 203, 0, 0}, {1.0, 1.0, 0.9}, 0.8)},
      CombineRule::MaxOpacity, "thin shells");
  RenderJob fine = jobWith(v, sharp, 40);
  fine.settings.tfEvaluation = TfEvaluation::Analytic;
  fine.settings.step = 0.05;
  const Image truth = renderReference(fine);
  RenderJob coarse = jobWith(v, sharp, 40);
  coarse.settings.step = 2.0;
  const double post = compareImages(renderReference(coarse), truth).rmse;
  coarse.settings.classification = Classification::PreIntegrated;
  const double pre = compareImages(renderReference(coarse), truth).rmse;
  std::printf("[thin shells at step 2] post rmse %.3e, pre-integrated rmse %.3e\n", post, pre);
  EXPECT_LT(pre, 0.5 * post);
}

TEST(TfModeAccuracy, LargerTablesConvergeToAnalyticEvaluation) {
  const Volume v = test::blobVolume();
  RenderJob job = jobWith(v, everyShape(CombineRule::MaxOpacity), 40);
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  const Image exact = renderReference(job);
  double previous = 1.0;
  for (int n : {64, 256, 4096}) {
    RenderJob t = job;
    t.settings.tfEvaluation = TfEvaluation::Table;
    t.settings.tfTableSize = n;
    setTransferFunction(t, job.tf);
    const double e = compareImages(renderReference(t), exact).rmse;
    std::printf("[table %d vs analytic] rmse %.3e\n", n, e);
    EXPECT_LT(e, previous);
    previous = e;
  }
  EXPECT_LT(previous, 2e-3);
}

}  // namespace
}  // namespace easel
