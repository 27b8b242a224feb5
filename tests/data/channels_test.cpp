// assembleChannels / selectChannels / channelIndex (data/channels.h) on small volumes built in
// memory, each voxel coded with its channel so a misplaced one is caught.
#include "data/channels.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "data/error.h"
#include "tests/support/error_message.h"

namespace easel {
namespace {

constexpr std::array<int, 3> kDims{5, 4, 3};

// Stored value of voxel (i,j,k) of a source coded `code`: unique per voxel and per source (the
// voxel part is below 60 on kDims), and within uint8 for codes up to 1.
double coded(int code, int i, int j, int k) { return code * 100 + i + 5 * (j + 4 * k); }

Volume codedVolume(int code, VoxelType type = VoxelType::I16, std::array<int, 3> dims = kDims) {
  Volume v(dims, type);
  v.setGeometry({0.5, 0.75, 2.0}, {-10.0, 20.0, 30.0}, glm::dmat3(1.0));
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.setStored(i, j, k, coded(code, i, j, k));
  return v;
}

ChannelSource source(int code, const std::string& path, VoxelType type = VoxelType::I16) {
  return {codedVolume(code, type), "", path};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(AssembleChannels, ChannelsKeepTheirOrderAndEveryVoxelItsSource) {
  std::vector<ChannelSource> in{source(2, "/d/c.nii.gz"), source(0, "/d/a.nii.gz"),
                                source(1, "/d/b.nii.gz")};
  in[1].volume.warnings.push_back("pixdim used");
  const glm::dmat4 grid = in[0].volume.voxelToWorld;
  const Volume v = assembleChannels(std::move(in));
  ASSERT_EQ(v.components(), 3);
  EXPECT_EQ(v.dims(), kDims);
  EXPECT_EQ(v.type(), VoxelType::I16);
  EXPECT_EQ(v.voxelToWorld, grid);
  const int codes[] = {2, 0, 1};
  int bad = 0;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < kDims[2]; ++k)
      for (int j = 0; j < kDims[1]; ++j)
        for (int i = 0; i < kDims[0]; ++i) bad += v.stored(i, j, k, c) != coded(codes[c], i, j, k);
  EXPECT_EQ(bad, 0);
  ASSERT_EQ(v.channels.size(), 3u);
  EXPECT_EQ(v.channelName(0), "c");
  EXPECT_EQ(v.channelName(1), "a");
  EXPECT_EQ(v.channelName(2), "b");
  EXPECT_EQ(v.source, "/d/c.nii.gz + /d/a.nii.gz + /d/b.nii.gz");
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_EQ(v.warnings[0], "a: pixdim used");
}

TEST(AssembleChannels, EachChannelKeepsTheRescaleOfItsSource) {
  std::vector<ChannelSource> in{source(0, "/d/low.nii"), source(1, "/d/high.nii")};
  in[0].volume.rescaleSlope = 1.0;
  in[0].volume.rescaleIntercept = -1024.0;
  in[1].volume.rescaleSlope = 0.5;
  in[1].volume.rescaleIntercept = -1000.0;
  in[0].volume.frameNote = "RAS (NIfTI sform)";
  const Volume v = assembleChannels(std::move(in));
  EXPECT_EQ(v.channels[0], (Volume::Channel{"low", 1.0, -1024.0}));
  EXPECT_EQ(v.channels[1], (Volume::Channel{"high", 0.5, -1000.0}));
  EXPECT_DOUBLE_EQ(v.rescaleSlope, 1.0);
  EXPECT_DOUBLE_EQ(v.rescaleIntercept, -1024.0);
  EXPECT_EQ(v.frameNote, "RAS (NIfTI sform)");
  EXPECT_DOUBLE_EQ(v.value(3, 2, 1, 0), coded(0, 3, 2, 1) - 1024.0);
  EXPECT_DOUBLE_EQ(v.value(3, 2, 1, 1), 0.5 * coded(1, 3, 2, 1) - 1000.0);
}

TEST(AssembleChannels, MixedVoxelTypesBecomeExactFloat32) {
  std::vector<ChannelSource> in{source(1, "/d/u8.mha", VoxelType::U8),
                                {Volume(kDims, VoxelType::I16), "", "/d/i16.mha"},
                                {Volume(kDims, VoxelType::U16), "", "/d/u16.mha"}};
  for (auto& s : in) s.volume.setGeometry({0.5, 0.75, 2.0}, {-10.0, 20.0, 30.0}, glm::dmat3(1.0));
  in[1].volume.setStored(1, 2, 0, -32768);
  in[1].volume.setStored(4, 3, 2, 32767);
  in[2].volume.setStored(0, 0, 0, 65535);
  in[2].volume.setStored(2, 1, 1, 12345);
  in[2].volume.rescaleSlope = 2.0;
  const Volume v = assembleChannels(std::move(in));
  ASSERT_EQ(v.type(), VoxelType::F32);
  EXPECT_EQ(v.stored(4, 3, 2, 0), coded(1, 4, 3, 2));
  EXPECT_EQ(v.stored(1, 2, 0, 1), -32768.0);
  EXPECT_EQ(v.stored(4, 3, 2, 1), 32767.0);
  EXPECT_EQ(v.stored(0, 0, 0, 2), 65535.0);
  EXPECT_EQ(v.stored(2, 1, 1, 2), 12345.0);
  EXPECT_EQ(v.value(2, 1, 1, 2), 24690.0);
}

TEST(AssembleChannels, EveryGridDifferenceIsReportedInOneMessageNamingBothFiles) {
  std::vector<ChannelSource> in{source(0, "/d/T1.nii.gz"), source(1, "/d/T2.nii.gz")};
  Volume off({5, 4, 2}, VoxelType::I16);
  const glm::dmat3 rotated(glm::rotate(glm::dmat4(1.0), 0.1, glm::dvec3(0, 0, 1)));
  off.setGeometry({0.5, 0.75, 2.5}, {-10.0, 20.0, 31.0}, rotated);
  in[1].volume = off;
  const std::string msg = test::inputErrorMessageOf([&] { assembleChannels(in); });
  EXPECT_EQ(msg.rfind("/d/T2.nii.gz: not on the grid of '/d/T1.nii.gz': ", 0), 0u) << msg;
  EXPECT_TRUE(contains(msg, "dims 5x4x2 vs 5x4x3")) << msg;
  EXPECT_TRUE(contains(msg, "spacing (0.5, 0.75, 2.5) vs (0.5, 0.75, 2) mm")) << msg;
  EXPECT_TRUE(contains(msg, "origin (-10, 20, 31) vs (-10, 20, 30) mm")) << msg;
  EXPECT_TRUE(contains(msg, "direction ((0.995004, 0.0998334, 0), ")) << msg;
  EXPECT_TRUE(contains(msg, " vs ((1, 0, 0), (0, 1, 0), (0, 0, 1))")) << msg;
}

TEST(AssembleChannels, EachGridDifferenceAloneIsRefused) {
  const auto refused = [](auto change) {
    std::vector<ChannelSource> in{source(0, "/d/a.nrrd"), source(1, "/d/b.nrrd")};
    change(in[1].volume.voxelToWorld);
    return test::inputErrorMessageOf([&] { assembleChannels(in); });
  };
  EXPECT_TRUE(contains(refused([](glm::dmat4& m) { m[0] *= 1.001; }), "spacing"));
  EXPECT_TRUE(contains(refused([](glm::dmat4& m) { m[3].z += 2e-4; }), "origin"));
  EXPECT_TRUE(contains(refused([](glm::dmat4& m) { m[0].y += 1e-5; }), "direction"));
  // Within the tolerances: one grid.
  std::vector<ChannelSource> in{source(0, "/d/a.nrrd"), source(1, "/d/b.nrrd")};
  in[1].volume.voxelToWorld[3].z += 5e-5;
  in[1].volume.voxelToWorld[0].x *= 1.0 + 1e-7;
  EXPECT_EQ(assembleChannels(in).components(), 2);
}

TEST(AssembleChannels, NamesComeFromFileStemsUnlessGiven) {
  std::vector<ChannelSource> in{source(0, "/d/T1.nii.gz"), source(1, "/d/flair.NII"),
                                source(0, "/d/dicom/pd/"), source(1, "/d/x.mhd")};
  in[3].name = "given";
  const Volume v = assembleChannels(std::move(in));
  EXPECT_EQ(v.channelName(0), "T1");
  EXPECT_EQ(v.channelName(1), "flair");
  EXPECT_EQ(v.channelName(2), "pd");
  EXPECT_EQ(v.channelName(3), "given");
}

TEST(AssembleChannels, DuplicateNamesAreRefusedNamingBothFiles) {
  std::vector<ChannelSource> in{source(0, "/a/T1.nii.gz"), source(1, "/b/T1.nrrd")};
  const std::string msg = test::inputErrorMessageOf([&] { assembleChannels(in); });
  EXPECT_EQ(msg,
            "/b/T1.nrrd: channel name 'T1' is also the name of '/a/T1.nii.gz'; channel names "
            "must be unique");
}

TEST(AssembleChannels, MultiComponentSourceIsRefusedNamingItsFile) {
  std::vector<ChannelSource> in{source(0, "/d/a.vti"),
                                {Volume(kDims, VoxelType::U8, 3), "", "/d/rgb.vti"}};
  const std::string msg = test::inputErrorMessageOf([&] { assembleChannels(in); });
  EXPECT_EQ(msg.rfind("/d/rgb.vti: has 3 components per voxel", 0), 0u) << msg;
}

TEST(AssembleChannels, NoneOrMoreThanFourSourcesAreRefused) {
  EXPECT_EQ(test::errorMessageOf([] { assembleChannels({}); }),
            "a multi-channel volume has 1 to 4 channels, got 0 sources");
  std::vector<ChannelSource> five;
  for (int c = 0; c < 5; ++c) five.push_back(source(0, "/d/" + std::to_string(c) + ".nii"));
  EXPECT_EQ(test::errorMessageOf([&] { assembleChannels(five); }),
            "a multi-channel volume has 1 to 4 channels, got 5 sources");
}

Volume threeChannels() {
  std::vector<ChannelSource> in{source(0, "/d/T1.nii"), source(1, "/d/T2.nii"),
                                source(2, "/d/FLAIR.nii")};
  in[1].volume.rescaleSlope = 2.0;
  in[1].volume.rescaleIntercept = -5.0;
  in[2].volume.rescaleIntercept = 7.0;
  return assembleChannels(std::move(in));
}

TEST(SelectChannels, OneChannelIsAPlainScalarVolumeWithItsRescale) {
  const Volume all = threeChannels();
  const Volume t2 = selectChannels(all, {1});
  EXPECT_EQ(t2.components(), 1);
  EXPECT_TRUE(t2.channels.empty());
  EXPECT_DOUBLE_EQ(t2.rescaleSlope, 2.0);
  EXPECT_DOUBLE_EQ(t2.rescaleIntercept, -5.0);
  EXPECT_EQ(t2.voxelToWorld, all.voxelToWorld);
  EXPECT_EQ(t2.type(), all.type());
  EXPECT_DOUBLE_EQ(t2.stored(4, 3, 2), coded(1, 4, 3, 2));
  EXPECT_DOUBLE_EQ(t2.value(4, 3, 2), 2.0 * coded(1, 4, 3, 2) - 5.0);
  EXPECT_DOUBLE_EQ(t2.valueRange().max, all.channelRange(1).max);
}

TEST(SelectChannels, TwoChannelsInReversedOrder) {
  const Volume all = threeChannels();
  const Volume v = selectChannels(all, {2, 1});
  ASSERT_EQ(v.components(), 2);
  ASSERT_EQ(v.channels.size(), 2u);
  EXPECT_EQ(v.channels[0], all.channels[2]);
  EXPECT_EQ(v.channels[1], all.channels[1]);
  EXPECT_DOUBLE_EQ(v.rescaleIntercept, 7.0);
  int bad = 0;
  for (int k = 0; k < kDims[2]; ++k)
    for (int j = 0; j < kDims[1]; ++j)
      for (int i = 0; i < kDims[0]; ++i)
        bad +=
            v.stored(i, j, k, 0) != coded(2, i, j, k) || v.stored(i, j, k, 1) != coded(1, i, j, k);
  EXPECT_EQ(bad, 0);
}

TEST(SelectChannels, ARepeatedChannelGetsADistinctName) {
  const Volume v = selectChannels(threeChannels(), {0, 0});
  EXPECT_EQ(v.channelName(0), "T1");
  EXPECT_EQ(v.channelName(1), "T1 (2)");
  EXPECT_DOUBLE_EQ(v.stored(1, 1, 1, 1), coded(0, 1, 1, 1));
}

TEST(SelectChannels, OutOfRangeIndexIsRefusedNamingTheVolume) {
  const Volume all = threeChannels();
  EXPECT_EQ(test::errorMessageOf([&] {
              selectChannels(all, {0, 3});
            }),
            "channel 3 does not exist in '/d/T1.nii + /d/T2.nii + /d/FLAIR.nii', which has 3 "
            "(0 'T1', 1 'T2', 2 'FLAIR')");
  EXPECT_NE(test::errorMessageOf([&] { selectChannels(all, {-1}); }), "(no error)");
  EXPECT_NE(test::errorMessageOf([&] { selectChannels(all, {}); }), "(no error)");
}

TEST(ChannelIndex, ByExactNameThenIgnoringCaseThenByIndex) {
  const Volume v = threeChannels();
  EXPECT_EQ(channelIndex(v, "T2", "scene.json"), 1);
  EXPECT_EQ(channelIndex(v, "flair", "scene.json"), 2);
  EXPECT_EQ(channelIndex(v, "0", "scene.json"), 0);
  EXPECT_EQ(channelIndex(v, "2", "scene.json"), 2);
  // Unnamed channels answer to the names channelName() gives them.
  const Volume plain(kDims, VoxelType::U8, 2);
  EXPECT_EQ(channelIndex(plain, "channel 1", "x"), 1);
}

TEST(ChannelIndex, AnExactNameWinsOverOneThatDiffersInCase) {
  std::vector<ChannelSource> in{source(0, "/d/t1.nii"), source(1, "/d/T1.nii")};
  const Volume v = assembleChannels(std::move(in));
  EXPECT_EQ(channelIndex(v, "T1", "x"), 1);
  EXPECT_EQ(channelIndex(v, "t1", "x"), 0);
  EXPECT_TRUE(
      contains(test::inputErrorMessageOf([&] { channelIndex(v, "T1 ", "x"); }), "no channel"));
  EXPECT_EQ(channelIndex(v, "1", "x"), 1);
}

TEST(ChannelIndex, UnknownNameOrIndexListsTheChannels) {
  const Volume v = threeChannels();
  EXPECT_EQ(
      test::inputErrorMessageOf([&] { channelIndex(v, "PD", "scene.json: /volumes/0/channel"); }),
      "scene.json: /volumes/0/channel: no channel 'PD'; the volume has 3 channels: 0 'T1', "
      "1 'T2', 2 'FLAIR'");
  EXPECT_TRUE(
      contains(test::inputErrorMessageOf([&] { channelIndex(v, "3", "w"); }), "no channel '3'"));
  EXPECT_TRUE(
      contains(test::inputErrorMessageOf([&] { channelIndex(v, "-1", "w"); }), "no channel '-1'"));
  EXPECT_TRUE(
      contains(test::inputErrorMessageOf([&] { channelIndex(v, "", "w"); }), "no channel ''"));
}

}  // namespace
}  // namespace easel
