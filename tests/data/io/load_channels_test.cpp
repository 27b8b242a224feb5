// loadChannels(): NIfTI files written by writeVolume() and read back as one multi-channel volume.
#include "data/io/load_channels.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "data/error.h"
#include "data/io/write_volume.h"
#include "tests/data/io/io_test_util.h"
#include "tests/support/error_message.h"

namespace easel::test {
namespace {

constexpr std::array<int, 3> kDims{6, 5, 4};

// Oblique, so that a reader that dropped part of the frame would put the channels apart.
glm::dmat3 obliqueDirection() {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(glm::dvec3(1, 2, 3))));
}

// Voxel (i,j,k) holds `offset` + its linear index: each channel's voxels tell where they came
// from.
Volume codedVolume(VoxelType type, int offset, glm::dvec3 spacing = {0.5, 0.75, 1.25}) {
  Volume v(kDims, type);
  v.setGeometry(spacing, {-20.0, 10.0, 35.0}, obliqueDirection());
  for (int k = 0; k < kDims[2]; ++k)
    for (int j = 0; j < kDims[1]; ++j)
      for (int i = 0; i < kDims[0]; ++i) v.setStored(i, j, k, offset + voxelCode(kDims, i, j, k));
  return v;
}

TEST(LoadChannels, TwoFilesOnOneGridBecomeTwoNamedChannels) {
  TempDir dir;
  Volume t1 = codedVolume(VoxelType::I16, 1000);
  t1.rescaleSlope = 2.0;
  t1.rescaleIntercept = -100.0;
  writeVolume(t1, dir / "T1.nii.gz");
  writeVolume(codedVolume(VoxelType::U8, 0), dir / "T2.nii");

  const Volume v = loadChannels({{dir / "T2.nii", "", ""}, {dir / "T1.nii.gz", "", ""}});
  ASSERT_EQ(v.components(), 2);
  EXPECT_EQ(v.type(), VoxelType::F32);  // uint8 and int16 files
  EXPECT_EQ(v.channelName(0), "T2");
  EXPECT_EQ(v.channelName(1), "T1");
  EXPECT_EQ(v.channels[1], (Volume::Channel{"T1", 2.0, -100.0}));
  EXPECT_EQ(v.source, (dir / "T2.nii").string() + " + " + (dir / "T1.nii.gz").string());
  EXPECT_TRUE(matricesNear(v.voxelToWorld, t1.voxelToWorld, 1e-4));
  int bad = 0;
  for (int k = 0; k < kDims[2]; ++k)
    for (int j = 0; j < kDims[1]; ++j)
      for (int i = 0; i < kDims[0]; ++i) {
        const double code = voxelCode(kDims, i, j, k);
        bad += v.stored(i, j, k, 0) != code;
        bad += v.value(i, j, k, 1) != 2.0 * (1000 + code) - 100.0;
      }
  EXPECT_EQ(bad, 0);
}

TEST(LoadChannels, GivenNamesReplaceTheStems) {
  TempDir dir;
  writeVolume(codedVolume(VoxelType::I16, 0), dir / "a.nii");
  writeVolume(codedVolume(VoxelType::I16, 500), dir / "b.nii");
  const Volume v = loadChannels({{dir / "a.nii", "80 kV", ""}, {dir / "b.nii", "140 kV", ""}});
  EXPECT_EQ(v.type(), VoxelType::I16);
  EXPECT_EQ(v.channelName(0), "80 kV");
  EXPECT_EQ(v.channelName(1), "140 kV");
  EXPECT_EQ(v.stored(5, 4, 3, 1), 500 + voxelCode(kDims, 5, 4, 3));
}

TEST(LoadChannels, AFileOffTheGridIsRefusedNamingBothFiles) {
  TempDir dir;
  writeVolume(codedVolume(VoxelType::I16, 0), dir / "T1.nii.gz");
  writeVolume(codedVolume(VoxelType::I16, 0, {0.5, 0.75, 1.5}), dir / "T2.nii.gz");
  try {
    loadChannels({{dir / "T1.nii.gz", "", ""}, {dir / "T2.nii.gz", "", ""}});
    FAIL() << "a file on another grid was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), (dir / "T2.nii.gz").string());
    const std::string msg = e.what();
    EXPECT_NE(msg.find("not on the grid of '" + (dir / "T1.nii.gz").string() + "'"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("spacing (0.5, 0.75, 1.5) vs (0.5, 0.75, 1.25) mm"), std::string::npos)
        << msg;
  }
}

TEST(LoadChannels, AMissingFileIsNamed) {
  TempDir dir;
  writeVolume(codedVolume(VoxelType::I16, 0), dir / "T1.nii");
  try {
    loadChannels({{dir / "T1.nii", "", ""}, {dir / "T2.nii", "", ""}});
    FAIL() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), (dir / "T2.nii").string()) << e.what();
  }
}

TEST(LoadChannels, MoreThanFourFilesAreRefusedBeforeAnyIsRead) {
  std::vector<ChannelFile> files;
  for (int c = 0; c < 5; ++c) files.push_back({"/nowhere/" + std::to_string(c) + ".nii", "", ""});
  EXPECT_EQ(errorMessageOf([&] { loadChannels(files); }),
            "a multi-channel volume is made of 1 to 4 files, got 5: /nowhere/0.nii, "
            "/nowhere/1.nii, /nowhere/2.nii, /nowhere/3.nii, /nowhere/4.nii");
  EXPECT_EQ(errorMessageOf([&] { loadChannels({}); }),
            "a multi-channel volume is made of 1 to 4 files, got 0");
}

}  // namespace
}  // namespace easel::test
