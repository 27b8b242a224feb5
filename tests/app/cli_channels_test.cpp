// Multi-channel volumes through the easel executable: a dual-energy DICOM folder opened with
// --dual-energy, the channels a function reads chosen with --tf-channels, the joint histogram of
// `easel info --joint` in text and JSON, and their mistakes as clear errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "data/io/load_volume.h"
#include "tests/app/cli_run.h"
#include "tests/support/data_root.h"

namespace easel {
namespace {

using test::CliRun;
using test::easel;
using test::scratch;

std::string sceneFile(const std::string& name) {
  return (test::sourceRoot() / "scenes" / name).string();
}

TEST(CliChannels, TwoChannelSceneRendersAndExplainsItsChannels) {
  const auto out = scratch("dect-2d.png").string();
  CliRun r = easel("render " + sceneFile("dect-phantom-2d.json") +
                   " --size 32x32 --explain -o " + out);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("channels drawn: 80 kV, 140 kV (packed layout)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("raycast-trilinear-table2d-channels2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("volume voxels (2 channels)"), std::string::npos) << r.output;
  EXPECT_EQ(readImage(out).width, 32);
}

TEST(CliChannels, TfChannelsPicksTheChannelAOneDimensionalFunctionReads) {
  const auto out = scratch("dect-140.png").string();
  CliRun r = easel("render " + sceneFile("dect-phantom-80kv.json") +
                   " --tf-channels '140 kV' --size 32x32 --explain -o " + out);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("channels drawn: 140 kV"), std::string::npos) << r.output;
  // Only the drawn channel is uploaded.
  EXPECT_EQ(r.output.find("2 channels"), std::string::npos) << r.output;
  r = easel("render " + sceneFile("dect-phantom-80kv.json") + " --tf-channels '80 kV,140 kV' -o " +
            out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--tf-channels"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("reads 1 channel, but tf_channels names 2"), std::string::npos)
      << r.output;
  r = easel("render " + sceneFile("dect-phantom-80kv.json") + " --tf-channels 'a,b,c' -o " + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("expected one or two channel names"), std::string::npos) << r.output;
  r = easel("render " + sceneFile("dect-phantom-80kv.json") + " --tf-channels '120 kV' -o " + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("120 kV"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("140 kV"), std::string::npos) << r.output;  // the names there are
}

TEST(CliChannels, InfoPrintsEachChannelAndTheJointHistogram) {
  CliRun r = easel("info phantom:dual-energy --joint '80 kV,140 kV' --bins 16");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("channel 0:    80 kV"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("channel 1:    140 kV"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("joint histogram of '80 kV' (x) and '140 kV' (y)"), std::string::npos)
      << r.output;
  r = easel("info phantom:dual-energy --joint 0,1 --bins 8 --json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["channels"].size(), 2u);
  EXPECT_EQ(j["channels"][1]["name"], "140 kV");
  const auto& h = j["jointHistogram"];
  EXPECT_EQ(h["x"]["name"], "80 kV");
  EXPECT_EQ(h["y"]["channel"], 1);
  // Every voxel of the 128^3 phantom is counted once.
  std::uint64_t total = 0;
  for (const auto& row : h["counts"])
    for (const auto& c : row) total += c.get<std::uint64_t>();
  EXPECT_EQ(total, 128u * 128u * 128u);
  EXPECT_EQ(h["counts"].size(), std::size_t(h["y"]["bins"].get<int>()));
  r = easel("info phantom:dual-energy --joint 0,0");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("two different channels"), std::string::npos) << r.output;
  r = easel("info phantom:torso --joint 0,1");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--joint"), std::string::npos) << r.output;
  r = easel("info phantom:dual-energy --joint 80kV");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("expected two channels"), std::string::npos) << r.output;
}

TEST(CliChannels, DualEnergyNeedsAFolderWithAPair) {
  const auto out = scratch("dect-none.png").string();
  CliRun r = easel("render phantom:dual-energy --dual-energy -o " + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--dual-energy opens a DICOM folder"), std::string::npos) << r.output;
  // A folder of one series is no pair: the error lists what is there.
  EASEL_REQUIRE_DATA(ct, "ct-dicom-headneck-cerr/dicom");
  r = easel("render " + ct.string() + " --dual-energy -o " + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find(ct.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no KVP"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace easel
