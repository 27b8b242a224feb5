// The stroke subject's T1, T2 and FLAIR (shared data) as one three-channel volume: channel order
// and per-channel rescale against the files read one by one, a file on another grid refused
// naming both files, and a 2D function over T2 and FLAIR drawn on the GPU against the reference.
#include <gtest/gtest.h>

#include "data/io/load_channels.h"
#include "data/io/load_volume.h"
#include "renderer/frame_setup.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/raycast/expect_close.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"
#include "tests/support/error_message.h"
#include "tf/presets.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

using MrMulticontrast = test::GpuTest;

const char* kNames[] = {"T1", "T2", "FLAIR"};

Scene strokeScene(const std::filesystem::path& dir) {
  // The checked-in demo scene, its channels pointed at the data root in use.
  Scene scene = sceneForInput((test::sourceRoot() / "scenes/stroke-t2-flair.json").string());
  for (int c = 0; c < 3; ++c)
    scene.volumes[0].channels[std::size_t(c)].file =
        (dir / (std::string(kNames[c]) + ".nii.gz")).string();
  scene.render.width = scene.render.height = 64;
  return scene;
}

TEST_F(MrMulticontrast, ThreeFilesAreOneVolumeInTheirOrderWithTheirOwnRescale) {
  EASEL_REQUIRE_DATA(dir, "mr-multicontrast-stroke");
  std::vector<ChannelFile> files;
  for (const char* n : kNames) files.push_back({dir / (std::string(n) + ".nii.gz"), n, ""});
  const Volume v = loadChannels(files);
  ASSERT_EQ(v.components(), 3);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(v.channelName(c), kNames[c]);
    const Volume one = loadVolume(files[std::size_t(c)].path);
    EXPECT_EQ(v.slopeOf(c), one.rescaleSlope) << kNames[c];
    EXPECT_EQ(v.interceptOf(c), one.rescaleIntercept) << kNames[c];
    const auto& d = v.dims();
    for (int k = 0; k < d[2]; k += 13)
      for (int j = 0; j < d[1]; j += 11)
        for (int i = 0; i < d[0]; i += 7)
          ASSERT_EQ(v.value(i, j, k, c), one.value(i, j, k)) << kNames[c] << " " << i << "," << j;
  }
  // T2 was stored with its own scale (values up to ~504 from 8 bits): kept per channel.
  EXPECT_NE(v.slopeOf(1), v.slopeOf(0));
}

TEST_F(MrMulticontrast, AFileOnAnotherGridIsRefusedNamingBoth) {
  EASEL_REQUIRE_DATA(dir, "mr-multicontrast-stroke");
  EASEL_REQUIRE_DATA(other, "mr-brain-masks-seg3d/MR.nii.gz");
  const std::string m = test::errorMessageOf([&] {
    loadChannels({{dir / "T1.nii.gz", "T1", ""}, {other, "other", ""}});
  });
  EXPECT_NE(m.find("T1.nii.gz"), std::string::npos) << m;
  EXPECT_NE(m.find("MR.nii.gz"), std::string::npos) << m;
  EXPECT_NE(m.find("dims"), std::string::npos) << m;
}

TEST_F(MrMulticontrast, ATwoDimensionalFunctionOverT2AndFlairMatchesTheReference) {
  EASEL_REQUIRE_DATA(dir, "mr-multicontrast-stroke");
  Frame f = prepareFrame(strokeScene(dir));
  EXPECT_EQ(f.channels, (std::vector<std::string>{"T2", "FLAIR"}));
  ASSERT_EQ(f.volume->components(), 2);  // T1 is not drawn, so it is not uploaded
  test::expectClose(f.job, {2e-3, 3e-2, 0.005}, "stroke-t2-flair");
  // It draws the brain, not an empty frame (the background is black).
  GpuRaycaster gpu;
  const Image image = gpu.render(f.job);
  double covered = 0.0;
  for (const glm::vec4& p : image.rgba) covered += p.r + p.g + p.b > 0.05f;
  EXPECT_GT(covered / double(image.rgba.size()), 0.05);
}

}  // namespace
}  // namespace easel
