// Multi-channel volumes from the scene to the render job: the scene keys that name channels,
// the channels a frame draws (and only those), the job's checks, and the reference's sample over
// two channels against a value computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "data/phantom/phantom.h"
#include "data/scene/scene.h"
#include "renderer/frame_setup.h"
#include "renderer/reference/feature_opacity.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/support/data_root.h"
#include "tests/support/error_message.h"
#include "tests/tf/tf_test_util.h"
#include "tf/opacity_correction.h"
#include "tf/presets.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

using test::errorMessageOf;

const std::string kTwoChannelTf = "tf/dect-iodine-bone-2d.json";
const std::string kOneChannelTf = "tf/dect-iodine-bone-80kv.json";

Scene dectScene(const std::string& tfFile, std::vector<std::string> tfChannels = {}) {
  const std::string channels =
      tfChannels.empty() ? ""
                         : ", \"tf_channels\": [\"" + tfChannels[0] + "\"" +
                               (tfChannels.size() > 1 ? ", \"" + tfChannels[1] + "\"" : "") + "]";
  const std::string text =
      "{\"version\": 1, \"volumes\": [{\"phantom\": \"dual-energy\", \"dims\": [24, 24, 4], "
      "\"seed\": 3, \"noise_hu\": 10, \"transfer_function\": \"t\"" +
      channels + "}], \"transfer_functions\": {\"t\": {\"file\": \"" + tfFile +
      "\"}}, \"render\": {\"size\": [16, 16]}}";
  return parseScene(text, (test::sourceRoot() / "scenes" / "dect-test.json").string(),
                    presetNames());
}

Volume phantomPair() {
  PhantomOptions o;
  o.dims = {24, 24, 4};
  o.seed = 3;
  o.noiseHU = 10;
  return makePhantom("dual-energy", o);
}

TEST(SceneChannels, ChannelsDualEnergyAndTfChannelsRoundTrip) {
  const std::string text = R"({"version": 1, "volumes": [
    {"channels": [{"file": "T1.nii.gz", "name": "T1"}, {"file": "dicom", "series": "1.2.3"}],
     "tf_channels": ["T1", 1]},
    {"file": "dect", "dual_energy": {"low_series": "1.1", "high_series": "1.2"},
     "visible": false},
    {"file": "dect2", "dual_energy": true, "visible": false}],
   "render": {"channel_layout": "separate"}})";
  const Scene a = parseScene(text, "/data/s.json");
  ASSERT_EQ(a.volumes[0].channels.size(), 2u);
  EXPECT_EQ(a.volumes[0].channels[0].file, "/data/T1.nii.gz");
  EXPECT_EQ(a.volumes[0].channels[0].name, "T1");
  EXPECT_EQ(a.volumes[0].channels[1].series, "1.2.3");
  EXPECT_EQ(a.volumes[0].tfChannels, (std::vector<std::string>{"T1", "1"}));
  EXPECT_TRUE(a.volumes[1].dualEnergy);
  EXPECT_EQ(a.volumes[1].lowSeries, "1.1");
  EXPECT_EQ(a.volumes[1].highSeries, "1.2");
  EXPECT_TRUE(a.volumes[2].dualEnergy);
  EXPECT_TRUE(a.volumes[2].lowSeries.empty());
  EXPECT_EQ(a.render.channelLayout, ChannelLayout::Separate);
  const Scene b = parseScene(sceneToJson(a, "/data"), "/data/s.json");
  EXPECT_EQ(sceneDifference(a, b), "");
}

TEST(SceneChannels, MalformedEntriesNameTheirPointer) {
  auto error = [](const std::string& volume) {
    return errorMessageOf(
        [&] { parseScene("{\"version\": 1, \"volumes\": [" + volume + "]}", "bad.json"); });
  };
  EXPECT_NE(error(R"({"file": "a.nii", "channels": [{"file": "b.nii"}]})")
                .find("more than one of 'file', 'phantom' and 'channels'"),
            std::string::npos);
  EXPECT_NE(error(R"({"channels": []})").find("/volumes/0/channels"), std::string::npos);
  EXPECT_NE(error(R"({"channels": [{"name": "x"}]})").find("/volumes/0/channels/0"),
            std::string::npos);
  EXPECT_NE(error(R"({"channels": [{"file": "a", "name": "x"}, {"file": "b", "name": "x"}]})")
                .find("'x' is used twice"),
            std::string::npos);
  EXPECT_NE(error(R"({"phantom": "torso", "tf_channels": [0, 1, 2]})").find("1 or 2 channel"),
            std::string::npos);
  EXPECT_NE(error(R"({"phantom": "torso", "dual_energy": true})").find("needs 'file'"),
            std::string::npos);
  EXPECT_NE(error(R"({"file": "d", "dual_energy": {"low_series": "1"}})").find("high_series"),
            std::string::npos);
  EXPECT_NE(error(R"({"channels": [{"file": "a"}], "dims": [4, 4, 4]})")
                .find("does not apply to 'channels'"),
            std::string::npos);
}

TEST(FrameChannels, ATwoChannelFunctionDrawsBothChannelsInTheOrderNamed) {
  const Volume pair = phantomPair();
  Frame f = prepareFrame(dectScene(kTwoChannelTf));
  EXPECT_EQ(f.channels, (std::vector<std::string>{"80 kV", "140 kV"}));
  ASSERT_EQ(f.volume->components(), 2);
  Frame swapped = prepareFrame(dectScene(kTwoChannelTf, {"140 kV", "80 kV"}));
  EXPECT_EQ(swapped.channels, (std::vector<std::string>{"140 kV", "80 kV"}));
  ASSERT_EQ(swapped.volume->components(), 2);
  for (int i = 0; i < 24; i += 5)
    for (int j = 0; j < 24; j += 3) {
      EXPECT_EQ(f.volume->value(i, j, 1, 1), pair.value(i, j, 1, 1));
      EXPECT_EQ(swapped.volume->value(i, j, 1, 0), pair.value(i, j, 1, 1));
      EXPECT_EQ(swapped.volume->value(i, j, 1, 1), pair.value(i, j, 1, 0));
    }
  EXPECT_EQ(swapped.volume->channelName(0), "140 kV");
}

TEST(FrameChannels, AOneChannelFunctionDrawsOnlyItsChannel) {
  const Volume pair = phantomPair();
  Frame low = prepareFrame(dectScene(kOneChannelTf));
  EXPECT_EQ(low.channels, (std::vector<std::string>{"80 kV"}));
  Frame high = prepareFrame(dectScene(kOneChannelTf, {"140 kV"}));
  EXPECT_EQ(high.channels, (std::vector<std::string>{"140 kV"}));
  Frame byIndex = prepareFrame(dectScene(kOneChannelTf, {"1"}));
  EXPECT_EQ(byIndex.channels, (std::vector<std::string>{"140 kV"}));
  for (const Frame* f : {&low, &high, &byIndex}) {
    ASSERT_EQ(f->volume->components(), 1);  // the other channel never reaches the renderer
    EXPECT_TRUE(f->volume->channels.empty());
  }
  for (int i = 0; i < 24; i += 4) {
    EXPECT_EQ(low.volume->value(i, 12, 2), pair.value(i, 12, 2, 0));
    EXPECT_EQ(high.volume->value(i, 12, 2), pair.value(i, 12, 2, 1));
  }
}

TEST(FrameChannels, TheDefaultFunctionIsDerivedFromTheChannelItDraws) {
  const Volume pair = phantomPair();
  Scene scene = dectScene(kOneChannelTf, {"140 kV"});
  scene.volumes[0].transferFunction.clear();
  Frame f = prepareFrame(scene);
  EXPECT_EQ(f.channels, (std::vector<std::string>{"140 kV"}));
  ASSERT_EQ(f.volume->components(), 1);
  EXPECT_EQ(f.volume->valueRange().max, pair.channelRange(1).max);
  EXPECT_EQ(f.transferFunction.name(), presetTransferFunction("ct-bone").name());  // air present
}

TEST(FrameChannels, ChannelMistakesSayWhatToChange) {
  // A function over two channels on a one-channel study.
  Scene torso = dectScene(kTwoChannelTf);
  torso.volumes[0].phantom = "torso";
  std::string m = errorMessageOf([&] { prepareFrame(torso); });
  EXPECT_NE(m.find("2D over two channels, but the volume has one"), std::string::npos) << m;
  m = errorMessageOf([&] { prepareFrame(dectScene(kOneChannelTf, {"80 kV", "140 kV"})); });
  EXPECT_NE(m.find("reads 1 channel, but tf_channels names 2"), std::string::npos) << m;
  m = errorMessageOf([&] { prepareFrame(dectScene(kOneChannelTf, {"100 kV"})); });
  EXPECT_NE(m.find("80 kV"), std::string::npos) << m;  // lists the channels there are
  EXPECT_NE(m.find("100 kV"), std::string::npos) << m;
  m = errorMessageOf([&] { prepareFrame(dectScene(kTwoChannelTf, {"80 kV", "0"})); });
  EXPECT_NE(m.find("names channel '80 kV' twice"), std::string::npos) << m;
}

TEST(RenderJobChannels, RefusesAOneChannelFunctionOnTwoChannelsAndPreClassification) {
  const Volume pair({4, 4, 4}, VoxelType::I16, 2);
  RenderJob job;
  job.volume = &pair;
  setTransferFunction(job, presetTransferFunction("ct-bone"));
  std::string m = errorMessageOf([&] { job.checkSupported(); });
  EXPECT_NE(m.find("pick it with \"tf_channels\""), std::string::npos) << m;
  setTransferFunction(
      job, TransferFunction({test::makeWidget(WidgetShape::Rectangle, {0, 10, 0, 10}, {1, 1, 1},
                                              0.5, WidgetAxes::TwoChannels)},
                            CombineRule::MaxOpacity));
  EXPECT_NO_THROW(job.checkSupported());
  job.settings.classification = Classification::Pre;
  m = errorMessageOf([&] { job.checkSupported(); });
  EXPECT_NE(m.find("pre-classification is implemented for 1D"), std::string::npos) << m;
}

// Two voxels along x: channel 0 {0, 100}, channel 1 {200, 0}. At x = 0.25 trilinear gives
// (25, 150); the sample must be the function there, whatever the kernel reads in between.
TEST(ReferenceChannels, ASampleReadsBothChannelsAtItsPosition) {
  Volume v({2, 1, 1}, VoxelType::F32, 2);
  v.channels = {{"a", 1.0, 0.0}, {"b", 2.0, 10.0}};  // b = 2 * stored + 10
  v.setStored(0, 0, 0, 0.0, 0);
  v.setStored(1, 0, 0, 100.0, 0);
  v.setStored(0, 0, 0, 95.0, 1);  // 200
  v.setStored(1, 0, 0, -5.0, 1);  // 0
  const TransferFunction tf({test::makeWidget(WidgetShape::Ellipse, {20, 140, 30, 40},
                                              {0.8, 0.4, 0.2}, 0.6, WidgetAxes::TwoChannels)},
                            CombineRule::MaxOpacity);
  RenderJob job;
  job.volume = &v;
  job.settings.shading = false;
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  setTransferFunction(job, tf);
  const auto samples = referenceSamples(job, {{0.25, 0.0, 0.0}, {0.75, 0.0, 0.0}});
  const glm::dvec4 want = tf.evaluate(25.0, 150.0);
  ASSERT_GT(want.a, 0.0);
  EXPECT_NEAR(samples[0].a, correctedOpacity(want.a, job.stepInUnits()), 1e-12);
  EXPECT_NEAR(samples[0].r, want.r, 1e-12);
  // (75, 50) lies outside the ellipse.
  EXPECT_EQ(samples[1].a, 0.0);
  // Through the table: its discretisation only.
  job.settings.tfEvaluation = TfEvaluation::Table;
  const auto table = referenceSamples(job, {{0.25, 0.0, 0.0}});
  EXPECT_NEAR(table[0].a, correctedOpacity(want.a, job.stepInUnits()), 5e-3);
}

TEST(ReferenceChannels, ANonFiniteSecondChannelMakesTheSampleTransparent) {
  Volume v({2, 1, 1}, VoxelType::F32, 2);
  v.setStored(0, 0, 0, 25.0, 0);
  v.setStored(1, 0, 0, 25.0, 0);
  v.setStored(0, 0, 0, 150.0, 1);
  v.setStored(1, 0, 0, std::nan(""), 1);
  RenderJob job;
  job.volume = &v;
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  setTransferFunction(
      job, TransferFunction({test::makeWidget(WidgetShape::Rectangle, {0, 50, 100, 200}, {1, 1, 1},
                                              0.5, WidgetAxes::TwoChannels)},
                            CombineRule::MaxOpacity));
  EXPECT_LT(referenceSamples(job, {{0.5, 0.0, 0.0}})[0].a, 0.0);  // -1: not finite
  job.settings.kernel = Kernel::Nearest;
  EXPECT_GT(referenceSamples(job, {{0.2, 0.0, 0.0}})[0].a, 0.0);  // its voxel is finite
}

}  // namespace
}  // namespace easel
