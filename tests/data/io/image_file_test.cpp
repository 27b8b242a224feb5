// PNG writing and reading through OpenImageIO: quantisation, alpha, atomic replacement, errors.
#include <gtest/gtest.h>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "tests/data/io/io_test_util.h"

namespace easel::test {
namespace {

namespace fs = std::filesystem;

Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at(x, y) = glm::vec4(float(x) / float(w - 1), float(y) / float(h - 1), 0.25f, x < w / 2 ? 1.0f : 0.5f);
  return img;
}

TEST(IoImageFile, PngRoundTripIsExactAfterQuantisation) {
  TempDir dir;
  const Image img = gradient(17, 9);
  writeImage(img, dir / "g.png");
  const Image back = readImage(dir / "g.png");
  ASSERT_EQ(back.width, 17);
  ASSERT_EQ(back.height, 9);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 17; ++x)
      for (int c = 0; c < 4; ++c)
        ASSERT_EQ(toUnorm8(back.at(x, y)[c]), toUnorm8(img.at(x, y)[c])) << x << "," << y << " channel " << c;
  // Row 0 is the top row in both.
  EXPECT_FLOAT_EQ(back.at(0, 0).g, 0.0f);
  EXPECT_FLOAT_EQ(back.at(0, 8).g, 1.0f);
  // Values come back in [0,1], and an out-of-range float was clamped on the way out.
  Image wild(1, 1);
  wild.at(0, 0) = glm::vec4(-3.0f, 7.0f, 0.5f, 1.0f);
  writeImage(wild, dir / "w.png");
  const glm::vec4 p = readImage(dir / "w.png").at(0, 0);
  EXPECT_EQ(p, glm::vec4(0.0f, 1.0f, 128.0f / 255.0f, 1.0f));
}

TEST(IoImageFile, ReplacesAnExistingFileAndLeavesNoTemporaries) {
  TempDir dir;
  writeImage(gradient(4, 4), dir / "out.png");
  Image red(2, 3);
  for (auto& px : red.rgba) px = glm::vec4(1, 0, 0, 1);
  writeImage(red, dir / "out.png");
  EXPECT_EQ(readImage(dir / "out.png").width, 2);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(e.path().filename(), "out.png");
  }
  EXPECT_EQ(files, 1);
}

TEST(IoImageFile, Errors) {
  TempDir dir;
  EXPECT_THROW(writeImage(gradient(4, 4), dir / "no/such/dir/x.png"), Error);
  EXPECT_FALSE(fs::exists(dir / "no"));
  EXPECT_THROW(writeImage(Image(), dir / "empty.png"), Error);
  writeBytes(dir / "fake.png", "this is not a png");
  try {
    readImage(dir / "fake.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), (dir / "fake.png").string());
  }
  EXPECT_THROW(readImage(dir / "missing.png"), InputError);
}

}  // namespace
}  // namespace easel::test
