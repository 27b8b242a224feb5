// The golden-image machinery itself, on temporary golden and artefact folders.
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "data/io/load_volume.h"
#include "tests/data/io/io_test_util.h"
#include "tests/support/golden.h"

namespace easel::test {
namespace {

namespace fs = std::filesystem;

Image pattern() {
  Image img(32, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) img.at(x, y) = glm::vec4(x / 31.0f, y / 15.0f, (x ^ y) % 2 ? 0.8f : 0.2f, 1.0f);
  return img;
}

struct Folders {
  TempDir root;
  fs::path golden = root / "golden";
  fs::path out = root / "out";
  Folders() {
    fs::create_directories(golden);
    writeImage(pattern(), golden / "p.png");
  }
};

class UpdateEnv {
 public:
  explicit UpdateEnv(const char* value) { ::setenv("EASEL_UPDATE_GOLDENS", value, 1); }
  ~UpdateEnv() { ::unsetenv("EASEL_UPDATE_GOLDENS"); }
};

TEST(IoGolden, IdenticalImagePassesAndWritesNothing) {
  Folders f;
  EXPECT_TRUE(matchesGolden(pattern(), "p", f.golden, f.out));
  EXPECT_FALSE(fs::exists(f.out / "p.actual.png"));
}

TEST(IoGolden, PerturbedImageFailsAndWritesActualDiffAndMask) {
  Folders f;
  Image img = pattern();
  img.at(3, 4).r += 0.5f;
  img.at(20, 10).b = 0.0f;
  const ::testing::AssertionResult r = matchesGolden(img, "p", f.golden, f.out);
  ASSERT_FALSE(r);
  const std::string msg = r.message();
  for (const char* suffix : {".actual.png", ".diff.png", ".mask.png"}) {
    const fs::path p = f.out / (std::string("p") + suffix);
    EXPECT_TRUE(fs::exists(p)) << p;
    EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
  }
  EXPECT_NE(msg.find("2 pixels"), std::string::npos) << msg;
  const Image mask = readImage(f.out / "p.mask.png");
  EXPECT_EQ(mask.at(3, 4).r, 1.0f);
  EXPECT_EQ(mask.at(20, 10).r, 1.0f);
  EXPECT_EQ(mask.at(0, 0).r, 0.0f);
  EXPECT_GT(readImage(f.out / "p.diff.png").at(3, 4).r, 0.9f);
  // Accepting the actual image (what accept-goldens.sh does) makes the comparison pass.
  fs::copy_file(f.out / "p.actual.png", f.golden / "p.png", fs::copy_options::overwrite_existing);
  EXPECT_TRUE(matchesGolden(img, "p", f.golden, f.out));
}

TEST(IoGolden, SmallDifferencesWithinBothLimitsPass) {
  Folders f;
  Image img = pattern();
  for (auto& p : img.rgba) p.g = std::min(1.0f, p.g + 2.0f / 255.0f);  // every pixel, at the limit
  EXPECT_TRUE(matchesGolden(img, "p", f.golden, f.out));
  img.at(0, 0).g += 3.0f / 255.0f;  // one pixel over: 1/512 > 0.001 of the pixels
  EXPECT_FALSE(matchesGolden(img, "p", f.golden, f.out));
}

TEST(IoGolden, SidecarLimitsAreHonoured) {
  Folders f;
  std::ofstream(f.golden / "p.json") << R"({"max_channel_diff": 0, "max_fraction_over": 0.01})";
  Image img = pattern();
  img.at(1, 1).r = std::min(1.0f, img.at(1, 1).r + 1.0f / 255.0f);
  img.at(2, 1).r = std::min(1.0f, img.at(2, 1).r + 1.0f / 255.0f);
  img.at(3, 1).r = std::min(1.0f, img.at(3, 1).r + 1.0f / 255.0f);
  img.at(4, 1).r = std::min(1.0f, img.at(4, 1).r + 1.0f / 255.0f);
  img.at(5, 1).r = std::min(1.0f, img.at(5, 1).r + 1.0f / 255.0f);
  img.at(6, 1).r = std::min(1.0f, img.at(6, 1).r + 1.0f / 255.0f);
  EXPECT_FALSE(matchesGolden(img, "p", f.golden, f.out));  // 6/512 > 1%
  img.at(6, 1) = pattern().at(6, 1);
  EXPECT_TRUE(matchesGolden(img, "p", f.golden, f.out));  // 5/512 < 1%
  std::ofstream(f.golden / "p.json") << "{not json";
  EXPECT_FALSE(matchesGolden(pattern(), "p", f.golden, f.out));
}

TEST(IoGolden, MissingGoldenFailsAndWritesTheActualImage) {
  Folders f;
  const ::testing::AssertionResult r = matchesGolden(pattern(), "sub/new", f.golden, f.out);
  ASSERT_FALSE(r);
  EXPECT_TRUE(fs::exists(f.out / "sub/new.actual.png"));
  EXPECT_NE(std::string(r.message()).find("no golden image"), std::string::npos) << r.message();
}

TEST(IoGolden, SizeMismatchFails) {
  Folders f;
  EXPECT_FALSE(matchesGolden(Image(8, 8), "p", f.golden, f.out));
  EXPECT_TRUE(fs::exists(f.out / "p.actual.png"));
}

TEST(IoGolden, UpdateModeWritesGoldenAndDefaultSidecar) {
  Folders f;
  UpdateEnv env("1");
  ::testing::internal::CaptureStdout();
  EXPECT_TRUE(matchesGolden(pattern(), "fresh", f.golden, f.out));
  const std::string said = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(said.find((f.golden / "fresh.png").string()), std::string::npos) << said;
  EXPECT_TRUE(fs::exists(f.golden / "fresh.png"));
  EXPECT_EQ(readGoldenTolerance(f.golden / "fresh.json").maxChannelDiff, 2);
  EXPECT_DOUBLE_EQ(readGoldenTolerance(f.golden / "fresh.json").maxFractionOver, 0.001);

  // A failing comparison replaces the golden but keeps a hand-tuned sidecar.
  std::ofstream(f.golden / "p.json") << R"({"max_channel_diff": 5, "max_fraction_over": 0})";
  Image changed = pattern();
  changed.at(0, 0) = glm::vec4(1, 0, 1, 1);
  ::testing::internal::CaptureStdout();
  EXPECT_TRUE(matchesGolden(changed, "p", f.golden, f.out));
  EXPECT_NE(::testing::internal::GetCapturedStdout().find("wrote"), std::string::npos);
  EXPECT_EQ(readImage(f.golden / "p.png").at(0, 0), glm::vec4(1, 0, 1, 1));
  EXPECT_EQ(readGoldenTolerance(f.golden / "p.json").maxChannelDiff, 5);
}

TEST(IoGolden, UpdateModeLeavesPassingGoldensAlone) {
  Folders f;
  const auto before = fs::last_write_time(f.golden / "p.png");
  UpdateEnv env("1");
  ::testing::internal::CaptureStdout();
  EXPECT_TRUE(matchesGolden(pattern(), "p", f.golden, f.out));
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(fs::last_write_time(f.golden / "p.png"), before);
}

}  // namespace
}  // namespace easel::test
