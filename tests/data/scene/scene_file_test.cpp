// loadScene / saveScene: files, atomic replacement, refusal to clobber non-scenes.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "data/scene/scene.h"
#include "tests/support/data_root.h"

namespace easel {
namespace {

namespace fs = std::filesystem;

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = test::outputDir() / "scene-files" / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
  }
  std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::size_t fileCount() {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++n;
    return n;
  }
  fs::path dir_;
};

const std::string kScene =
    R"({"version": 1, "volumes": [{"file": "vol/ct.nii.gz", "transfer_function": "ramp"}]})";

TEST_F(SceneFiles, LoadResolvesAgainstTheFilesDirectory) {
  write(dir_ / "s.json", kScene);
  const Scene s = loadScene(dir_ / "s.json");
  EXPECT_EQ(s.path, (dir_ / "s.json").string());
  EXPECT_EQ(fs::path(s.volumes[0].file), (dir_ / "vol/ct.nii.gz").lexically_normal());
}

TEST_F(SceneFiles, LoadErrorsNameTheFile) {
  try {
    loadScene(dir_ / "missing.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), (dir_ / "missing.json").string());
  }
  EXPECT_THROW(loadScene(dir_), InputError);  // a directory
  write(dir_ / "bad.json", "{\n\"version\": 1,\n\"render\": {\"step\": -1}}");
  try {
    loadScene(dir_ / "bad.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir_ / "bad.json").string() + ":3: /render/step: ", 0),
              0u)
        << e.what();
  }
}

TEST_F(SceneFiles, SaveThenLoadRoundTripsAndLeavesNoTemporaryFiles) {
  write(dir_ / "in.json", kScene);
  const Scene a = loadScene(dir_ / "in.json");
  saveScene(a, dir_ / "out.json");
  const Scene b = loadScene(dir_ / "out.json");
  EXPECT_EQ(sceneDifference(a, b), "");
  EXPECT_EQ(fileCount(), 2u);
  // Replacing an existing scene is allowed.
  Scene c = a;
  c.render.step = 2.0;
  saveScene(c, dir_ / "out.json");
  EXPECT_EQ(loadScene(dir_ / "out.json").render.step, 2.0);
  EXPECT_EQ(fileCount(), 2u);
}

TEST_F(SceneFiles, SavingElsewhereKeepsTheSameFilesReferenced) {
  write(dir_ / "in.json", kScene);
  const Scene a = loadScene(dir_ / "in.json");
  fs::create_directories(dir_ / "sub" / "deeper");
  saveScene(a, dir_ / "sub" / "deeper" / "moved.json");
  EXPECT_NE(read(dir_ / "sub" / "deeper" / "moved.json").find("\"../../vol/ct.nii.gz\""),
            std::string::npos);
  const Scene b = loadScene(dir_ / "sub" / "deeper" / "moved.json");
  EXPECT_EQ(fs::path(b.volumes[0].file).lexically_normal(),
            fs::path(a.volumes[0].file).lexically_normal());
}

TEST_F(SceneFiles, RefusesToOverwriteAFileThatIsNotAScene) {
  const Scene s = parseScene(kScene, "s.json");
  for (const std::string& content : {std::string("\x89PNG\r\n\x1a\n binary", 16),
                                     std::string("[1, 2]"), std::string("{\"no_version\": 1}")}) {
    write(dir_ / "victim.png", content);
    try {
      saveScene(s, dir_ / "victim.png");
      FAIL() << "overwrote " << content;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not an Easel scene"), std::string::npos) << e.what();
    }
    EXPECT_EQ(read(dir_ / "victim.png"), content);
    EXPECT_EQ(fileCount(), 1u);
  }
  EXPECT_THROW(saveScene(s, dir_), InputError);  // a directory
}

TEST_F(SceneFiles, UnwritableTargetIsAnInputErrorAndLeavesNothing) {
  const Scene s = parseScene(kScene, "s.json");
  EXPECT_THROW(saveScene(s, dir_ / "no" / "such" / "dir" / "s.json"), InputError);
  EXPECT_EQ(fileCount(), 0u);
}

}  // namespace
}  // namespace easel
