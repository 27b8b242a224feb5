// The depth-complexity histogram and what it predicts for the A-buffer methods: ppAO bucket
// populations and the fragments a fixed array drops; the CSV and PNG writers.
#include "fusion/abuffer/depth_complexity.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "data/io/load_volume.h"
#include "tests/support/data_root.h"
#include "tests/support/error_message.h"

namespace easel {
namespace {

// 5 empty pixels, 3 of complexity 1, 2 of 3, 4 of 8, 1 of 9 and 7 of 20.
std::vector<std::uint64_t> handHistogram() {
  std::vector<std::uint64_t> h(21, 0);
  h[0] = 5;
  h[1] = 3;
  h[3] = 2;
  h[8] = 4;
  h[9] = 1;
  h[20] = 7;
  return h;
}

TEST(DepthComplexity, BucketPopulationsAndDroppedFragments) {
  const std::vector<std::uint64_t> h = handHistogram();
  // Sizes 4, 8, 16: c = 1, 3 -> 4 (5 pixels); c = 8 -> 8 (4); c = 9 -> 16 (1); c = 20 deep (7).
  EXPECT_EQ(bucketPopulations(h, {4, 8, 16}), (std::vector<std::uint64_t>{5, 4, 1, 7}));
  // A size equal to a complexity holds it; no sizes: every non-empty pixel is deep.
  EXPECT_EQ(bucketPopulations(h, {1, 3, 9, 20}), (std::vector<std::uint64_t>{3, 2, 5, 7, 0}));
  EXPECT_EQ(bucketPopulations(h, {}), (std::vector<std::uint64_t>{17}));
  EXPECT_EQ(bucketPopulations({9}, {4}), (std::vector<std::uint64_t>{0, 0}));
  // Dropped by an array of 8: 1 * (9 - 8) + 7 * (20 - 8) = 85; of 0: every fragment.
  EXPECT_EQ(droppedFragments(h, 8), 85u);
  EXPECT_EQ(droppedFragments(h, 20), 0u);
  EXPECT_EQ(droppedFragments(h, 64), 0u);
  EXPECT_EQ(droppedFragments(h, 0), 3u + 6u + 32u + 9u + 140u);
  EXPECT_EQ(droppedFragments(h, 2), 2u * 1u + 4u * 6u + 1u * 7u + 7u * 18u);
  EXPECT_EQ(test::errorMessageOf([&] {
              bucketPopulations(h, {8, 4});
            }),
            "ppAO array sizes must increase: 4 follows 8");
  EXPECT_EQ(test::errorMessageOf([&] {
              bucketPopulations(h, {0, 4});
            }),
            "ppAO array size 0 must be positive");
}

TEST(DepthComplexity, HistogramOfAnImage) {
  DepthComplexity d{3, 2, {0, 2, 2, 5, 0, 2}};
  EXPECT_EQ(depthComplexityHistogram(d), (std::vector<std::uint64_t>{2, 0, 3, 0, 0, 1}));
  EXPECT_EQ(d.at(0, 1), 5u);
  EXPECT_EQ(depthComplexityHistogram(DepthComplexity{}), (std::vector<std::uint64_t>{0}));
}

TEST(DepthComplexity, WritersProduceTheCsvAndPngs) {
  const std::filesystem::path dir = test::outputDir() / "abuffer";
  std::filesystem::create_directories(dir);
  const std::vector<std::uint64_t> h = handHistogram();
  writeDchCsv(dir / "dch.csv", h);
  std::ifstream in(dir / "dch.csv");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "depth_complexity,pixels\n0,5\n1,3\n3,2\n8,4\n9,1\n20,7\n");

  DepthComplexity d{4, 3, {0, 1, 3, 8, 9, 20, 20, 1, 0, 3, 8, 20}};
  writeDchPng(dir / "complexity.png", dir / "dch.png", d, depthComplexityHistogram(d));
  const Image complexity = readImage(dir / "complexity.png");
  EXPECT_EQ(complexity.width, 4);
  EXPECT_EQ(complexity.height, 3);
  EXPECT_EQ(complexity.at(0, 0), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));  // complexity 0: black
  EXPECT_EQ(complexity.at(1, 1), glm::vec4(1.0f));                    // the largest: white
  const Image bars = readImage(dir / "dch.png");
  EXPECT_EQ(bars.width, 512);
  EXPECT_EQ(bars.height, 256);
  // The tallest bar (complexity 20: 3 pixels) reaches the top; complexity 2 (no pixels) is empty.
  const Image picture = dchPicture(depthComplexityHistogram(d));
  EXPECT_NE(picture.at(511, 0), picture.at(0, 0));
  EXPECT_EQ(picture.at(2 * 512 / 21 + 1, 255), glm::vec4(0.12f, 0.12f, 0.12f, 1.0f));
  EXPECT_NE(picture.at(1 * 512 / 21 + 1, 255), glm::vec4(0.12f, 0.12f, 0.12f, 1.0f));
  const std::string missing = (dir / "no such folder" / "dch.csv").string();
  EXPECT_NE(test::errorMessageOf([&] {
              writeDchCsv(dir / "no such folder" / "dch.csv", h);
            }).find("cannot write " + missing),
            std::string::npos);
}

}  // namespace
}  // namespace easel
