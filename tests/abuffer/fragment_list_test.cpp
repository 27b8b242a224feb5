// The whole-image fragment lists (triangles binned into screen tiles) against the brute-force
// per-ray lists, and their cost on large meshes.
#include "fusion/abuffer/fragment_list.h"

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "fusion/abuffer/abuffer_reference.h"
#include "fusion/abuffer/depth_complexity.h"
#include "tests/abuffer/hybrid_scenes.h"

namespace easel {
namespace {

using test::HybridScene;

// Every fragment of pixel (x, y) as the binned image has it equals the brute-force list.
int mismatchedPixels(const HybridJob& job, const FragmentImage& img, int stride = 1) {
  int bad = 0;
  const int w = job.fused.settings.width, h = job.fused.settings.height;
  for (int p = 0; p < w * h; p += stride) {
    const int x = p % w, y = p / w;
    const std::vector<Fragment> want =
        collectFragments(job, cameraRay(job.fused.camera, x, y, w, h));
    const std::span<const Fragment> got = img.pixel(x, y);
    bool same = got.size() == want.size();
    for (std::size_t i = 0; same && i < want.size(); ++i)
      same = got[i].key == want[i].key && got[i].t == want[i].t && got[i].rgba == want[i].rgba;
    bad += !same;
  }
  return bad;
}

// A perspective camera at y = -100 over 128x128, four meshes of random small triangles in view,
// some triangles reaching behind the eye plane (binned to every tile) and a volume box.
HybridScene randomScene(int perMesh, double size, std::uint32_t seed) {
  HybridScene s;
  test::axisCamera(s.job, 128, false);
  std::mt19937 rng(seed);
  for (int m = 0; m < 4; ++m)
    s.addMesh(test::randomTriangles(rng, perMesh, {-30.0, -20.0, -30.0}, {30.0, 60.0, 30.0}, size),
              glm::dvec4(0.2 * m, 0.5, 1.0 - 0.2 * m, 0.1 + 0.2 * m));
  // Long triangles from behind the camera to far in front of it.
  Mesh crossing = test::randomTriangles(rng, 8, {-20.0, -150.0, -20.0}, {20.0, 50.0, 20.0}, 80.0);
  s.addMesh(std::move(crossing), glm::dvec4(1.0, 1.0, 0.0, 0.5));
  s.job.fused.settings.tfTableSize = 256;
  s.addVolume(test::constantCube(), test::flatTf({1.0, 0.0, 0.0}, 0.05),
              test::rigid(20.0, {0.3, 0.1, 1.0}, {3.0, 10.0, -2.0}));
  return s;
}

TEST(FragmentImage, BinningFindsTheSameFragmentsAsBruteForce) {
  // 2000 small random triangles at 128x128: the binned lists equal, pixel by pixel, those of
  // testing every triangle against the pixel's ray (keys, exact t and colour).
  HybridScene s = randomScene(500, 1.5, 7);
  const FragmentImage img = collectFragmentImage(s.job, 2);
  ASSERT_EQ(img.width, 128);
  ASSERT_EQ(img.offsets.size(), 128u * 128u + 1);
  EXPECT_GT(img.fragments.size(), 20000u);  // the test sees fragments of every kind
  EXPECT_EQ(mismatchedPixels(s.job, img), 0);
  // The thread count changes nothing; nor does the depth complexity of the reference.
  const FragmentImage one = collectFragmentImage(s.job, 1);
  EXPECT_EQ(one.offsets, img.offsets);
  HybridReferenceStats stats;
  renderHybridReference(s.job, &stats, 2);
  EXPECT_EQ(stats.depthComplexity.count, depthComplexity(img).count);
  EXPECT_EQ(stats.totalFragments, img.fragments.size());
}

TEST(FragmentImage, OrthographicBinningFindsTheSameFragments) {
  HybridScene s = randomScene(300, 2.0, 11);
  s.job.fused.camera.orthographic = true;
  s.job.fused.camera.orthoHeight = 70.0;
  s.job.fused.settings.width = 96;  // not square, not a multiple of the tile size
  s.job.fused.settings.height = 61;
  const FragmentImage img = collectFragmentImage(s.job, 2);
  EXPECT_GT(img.fragments.size(), 5000u);
  EXPECT_EQ(mismatchedPixels(s.job, img), 0);
}

TEST(FragmentImage, ThreeHundredThousandTrianglesTakeSeconds) {
  // ~300k small triangles at 128x128 on 2 threads: the lists (checked against brute force on
  // a sample of pixels) and the reference image, timed.
  HybridScene s = randomScene(75000, 0.6, 3);
  auto start = std::chrono::steady_clock::now();
  const FragmentImage img = collectFragmentImage(s.job, 2);
  const double lists =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  start = std::chrono::steady_clock::now();
  HybridReferenceStats stats;
  renderHybridReference(s.job, &stats, 2);
  const double render =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "300k triangles at 128x128, 2 threads: fragment image " << lists
            << " s, reference image " << render << " s, " << img.fragments.size() << " fragments\n";
  RecordProperty("fragment_image_s", std::to_string(lists));
  RecordProperty("reference_image_s", std::to_string(render));
  EXPECT_EQ(stats.totalFragments, img.fragments.size());
  EXPECT_EQ(mismatchedPixels(s.job, img, 211), 0);
}

}  // namespace
}  // namespace easel
