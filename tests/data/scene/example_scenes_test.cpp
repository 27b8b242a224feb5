// The scenes shipped in scenes/ parse against the real presets and say what they promise.
#include <gtest/gtest.h>

#include "data/phantom/phantom.h"
#include "data/scene/scene.h"
#include "tests/support/data_root.h"
#include "tf/presets.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

namespace fs = std::filesystem;

fs::path scenes() { return test::sourceRoot() / "scenes"; }

TEST(ExampleScenes, AllParseAndRoundTrip) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(scenes())) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene s = loadScene(entry.path(), presetNames());
    EXPECT_FALSE(s.volumes.empty());
    EXPECT_FALSE(s.output.empty());
    EXPECT_EQ(sceneDifference(s, parseScene(sceneToJson(s), s.path, presetNames())), "");
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(ExampleScenes, TorsoDemoLooksFromTheFront) {
  const Scene s = loadScene(scenes() / "phantom-torso.json", presetNames());
  ASSERT_EQ(s.volumes.size(), 1u);
  EXPECT_EQ(s.volumes[0].phantom, "torso");
  // Its own chest TF: labelled widgets for lungs, soft tissue, contrast blood and bone.
  EXPECT_EQ(s.volumes[0].transferFunction, "chest");
  ASSERT_TRUE(s.transferFunctions.count("chest"));
  const TransferFunction chest = transferFunctionFromSpec(s.transferFunctions.at("chest"));
  EXPECT_EQ(chest.labels(), (std::vector<std::string>{"bone", "contrast", "lung", "soft-tissue"}));
  ASSERT_TRUE(s.camera.has_value());
  // Anterior is -y in LPS: the eye sits in front of the patient, head up.
  EXPECT_LT(s.camera->eye.y, s.camera->target.y);
  EXPECT_GT(s.camera->up.z, 0.0);
  // The phantom the scene describes can be built (the truth only: sampling is tested elsewhere).
  EXPECT_EQ(makePhantomTruth("torso", s.volumes[0].phantomOptions)->name(), "torso");
}

TEST(ExampleScenes, VesselsUseTheirOwnTransferFunction) {
  const Scene s = loadScene(scenes() / "phantom-vessels.json", presetNames());
  EXPECT_EQ(s.volumes[0].phantom, "vessels");
  ASSERT_TRUE(s.transferFunctions.count(s.volumes[0].transferFunction));
  EXPECT_FALSE(
      transferFunctionFromSpec(s.transferFunctions.at(s.volumes[0].transferFunction)).widgets().empty());
}

TEST(ExampleScenes, BonsaiReferencesTheSharedStudy) {
  const Scene s = loadScene(scenes() / "bonsai.json", presetNames());
  ASSERT_EQ(s.volumes.size(), 1u);
  EXPECT_EQ(s.volumes[0].transferFunction, "ramp");
  EXPECT_EQ(fs::path(s.volumes[0].file).filename(), "bonsai.nii.gz");
  EASEL_REQUIRE_DATA(bonsai, "vr-bonsai-opensci/bonsai.nii.gz");
  EXPECT_TRUE(fs::equivalent(s.volumes[0].file, bonsai)) << s.volumes[0].file;
}

}  // namespace
}  // namespace easel
