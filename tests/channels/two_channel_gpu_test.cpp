// Two-channel volumes on the GPU against the CPU reference: both GPU layouts (one RG texture or
// one texture per channel) with every kernel, table and analytic evaluation, shading, spatial
// conditions over two-channel classifiers and boundary-aware reconstruction; the layouts against
// each other, channel order end to end, and goldens of the dual-energy phantom through the best
// single-energy function, the 2D function, and the 2D function with boundary-aware
// reconstruction.
#include <gtest/gtest.h>

#include "renderer/frame_setup.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/raycast/expect_close.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"
#include "tests/support/golden.h"
#include "tf/presets.h"
#include "tf/spatial_rules.h"

namespace easel {
namespace {

using TwoChannelGpu = test::GpuTest;

// The phantom's inserts are cylinders along z: a view from above and in front shows all eight.
Scene dectScene(const std::string& tf, int dims = 48, int size = 64) {
  const std::string text =
      "{\"version\": 1, \"volumes\": [{\"phantom\": \"dual-energy\", \"dims\": [" +
      std::to_string(dims) + ", " + std::to_string(dims) +
      ", 16], \"seed\": 3, \"noise_hu\": "
      "10, \"transfer_function\": \"t\"}], \"transfer_functions\": {\"t\": {\"file\": \"tf/" +
      tf +
      "\"}}, \"camera\": {\"eye\": [0, -105, 80], \"target\": [0, 0, 0], \"up\": [0, 0, 1], "
      "\"fov_y\": 30}, \"render\": {\"size\": [" +
      std::to_string(size) + ", " + std::to_string(size) +
      "], \"background\": [0.05, 0.05, 0.1, 1]}}";
  return parseScene(text, (test::sourceRoot() / "scenes" / "dect-test.json").string(),
                    presetNames());
}

const char* kTwoD = "dect-iodine-bone-2d.json";

TEST_F(TwoChannelGpu, BothLayoutsMatchTheReferenceForEveryKernel) {
  for (ChannelLayout layout : {ChannelLayout::Packed, ChannelLayout::Separate})
    for (Kernel kernel : {Kernel::Nearest, Kernel::Trilinear, Kernel::TricubicBSpline}) {
      Scene scene = dectScene(kTwoD);
      scene.render.channelLayout = layout;
      scene.render.kernel = kernel;
      scene.render.shading = kernel == Kernel::TricubicBSpline;
      Frame f = prepareFrame(scene);
      test::expectClose(
          f.job,
          kernel == Kernel::TricubicBSpline ? test::Bound{2e-3, 3e-2, 0.005} : test::kFloatBound,
          std::string(channelLayoutName(layout)) + "-" + kernelName(kernel));
    }
}

TEST_F(TwoChannelGpu, AnalyticEvaluationAndNoSkippingMatchTheReference) {
  Scene scene = dectScene(kTwoD);
  scene.render.tfEvaluation = TfEvaluation::Analytic;
  scene.render.emptySpaceSkipping = false;
  Frame f = prepareFrame(scene);
  test::expectClose(f.job, test::kFloatBound, "analytic");
}

TEST_F(TwoChannelGpu, TheLayoutsDrawTheSameImage) {
  Scene scene = dectScene(kTwoD);
  Frame packed = prepareFrame(scene);
  scene.render.channelLayout = ChannelLayout::Separate;
  Frame separate = prepareFrame(scene);
  GpuRaycaster gpu;
  RaycastStats a, b;
  const Image ia = gpu.render(packed.job, &a), ib = gpu.render(separate.job, &b);
  EXPECT_FALSE(a.key.separateChannels);
  EXPECT_TRUE(b.key.separateChannels);
  // The same texels filtered by the same hardware path: equal to float rounding.
  EXPECT_LT(compareImages(ia, ib).maxError, 1e-5);
}

// The 2D function mirrored (its axes swapped) over the channels in the other order must draw the
// same picture: a channel mixed up anywhere between file and shader would change it.
TEST_F(TwoChannelGpu, SwappingTheChannelsAndTheFunctionsAxesChangesNothing) {
  Scene scene = dectScene(kTwoD);
  scene.render.tfEvaluation = TfEvaluation::Analytic;
  Frame straight = prepareFrame(scene);
  std::vector<Widget> mirrored = straight.transferFunction.widgets();
  for (Widget& w : mirrored) {
    ASSERT_EQ(w.shape, WidgetShape::Ellipse);
    std::swap(w.p[0], w.p[1]);  // centre
    std::swap(w.p[2], w.p[3]);  // radii
  }
  scene.volumes[0].tfChannels = {"140 kV", "80 kV"};
  Frame swapped = prepareFrame(scene, [&](TransferFunction& tf) {
    tf = TransferFunction(mirrored, tf.combineRule(), "mirrored");
  });
  GpuRaycaster gpu;
  const ImageError e = compareImages(gpu.render(straight.job), gpu.render(swapped.job));
  EXPECT_LT(e.maxError, 1e-5);
}

TEST_F(TwoChannelGpu, SpatialConditionsOverTwoChannelClassifiersMatchTheReference) {
  // Bone only where contrast is near: a rule whose NMD comes from two-channel classifiers.
  Scene scene = dectScene(kTwoD);
  Frame f = prepareFrame(scene);
  SpatialConditions c;
  c.rules.push_back(parseSpatialRule("bone near contrast", f.transferFunction.labels(), "test"));
  c.minOpacity = 0.1;
  c.nmd.blockSize = 4;
  setSpatialConditions(f, c);
  ASSERT_TRUE(f.job.nmd);
  test::expectClose(f.job, test::kFloatBound, "conditions");
  // The condition does something: it removes bone far from contrast.
  GpuRaycaster gpu;
  Frame plain = prepareFrame(scene);
  EXPECT_GT(compareImages(gpu.render(f.job), gpu.render(plain.job)).rmse, 1e-3);
}

TEST_F(TwoChannelGpu, BoundaryAwareReconstructionOverTwoChannelsMatchesTheReference) {
  for (ChannelLayout layout : {ChannelLayout::Packed, ChannelLayout::Separate})
    for (bool shading : {false, true}) {
      Scene scene = dectScene(kTwoD);
      scene.render.reconstruction = Reconstruction::BoundaryAware;
      scene.render.channelLayout = layout;
      scene.render.shading = shading;
      Frame f = prepareFrame(scene);
      ASSERT_TRUE(f.job.boundary);
      EXPECT_TRUE(f.job.boundary->features.overChannels);
      test::expectClose(
          f.job, shading ? test::Bound{2e-3, 3e-2, 0.005} : test::kFloatBound,
          std::string("boundary-aware-") + channelLayoutName(layout) + (shading ? "-shaded" : ""));
    }
}

struct DectGolden {
  const char* name;
  const char* tf;
  Reconstruction reconstruction;
};

void PrintTo(const DectGolden& c, std::ostream* os) { *os << c.name; }

class DectGoldens : public test::GpuTest, public ::testing::WithParamInterface<DectGolden> {};

TEST_P(DectGoldens, MatchGoldenAndReference) {
  const DectGolden& c = GetParam();
  Scene scene = dectScene(c.tf, 64, 128);
  scene.render.shading = true;
  scene.render.reconstruction = c.reconstruction;
  Frame f = prepareFrame(scene);
  GpuRaycaster gpu;
  const Image image = gpu.render(f.job);
  const ImageError err = compareImages(image, renderReference(f.job));
  EXPECT_LT(err.rmse, 2e-3) << c.name;
  EXPECT_LT(err.maxError, 4.0 / 255.0) << c.name;
  EXPECT_TRUE(test::matchesGolden(image, c.name));
}

INSTANTIATE_TEST_SUITE_P(DualEnergy, DectGoldens,
                         ::testing::Values(DectGolden{"dect-80kv", "dect-iodine-bone-80kv.json",
                                                      Reconstruction::Standard},
                                           DectGolden{"dect-2d", kTwoD, Reconstruction::Standard},
                                           DectGolden{"dect-2d-boundary-aware", kTwoD,
                                                      Reconstruction::BoundaryAware}),
                         [](const auto& param) {
                           std::string n = param.param.name;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace easel
