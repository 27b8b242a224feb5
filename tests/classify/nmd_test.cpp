// Neighbourhood meta-data: block layout, block averages against a direct sum, half overlap,
// NaN voxels, quantisation bound, interpolation, memory, and the cache's recomputation rule.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "classify/nmd_cache.h"
#include "classify/nmd_encoder.h"
#include "tests/classify/conditions_test_util.h"

namespace easel {
namespace {

// Direct evaluation of block (x, y, z)'s average: what the separable passes must reproduce.
double directAverage(const std::vector<float>& p, const NmdGrid& g, int x, int y, int z) {
  const auto sx = g.voxelSpan(0, x), sy = g.voxelSpan(1, y), sz = g.voxelSpan(2, z);
  double sum = 0.0, count = 0.0;
  for (int k = sz[0]; k < sz[1]; ++k)
    for (int j = sy[0]; j < sy[1]; ++j)
      for (int i = sx[0]; i < sx[1]; ++i) {
        const float v = p[(std::size_t(k) * g.volumeDims[1] + j) * g.volumeDims[0] + i];
        if (std::isfinite(v)) {
          sum += v;
          count += 1.0;
        }
      }
  return count > 0.0 ? sum / count : 0.0;
}

TEST(NmdGrid, BlocksCoverTheVolumeAtTheirStride) {
  const NmdGrid plain = NmdGrid::forVolume({20, 16, 1}, {8, false});
  EXPECT_EQ(plain.dims, (std::array<int, 3>{3, 2, 1}));
  EXPECT_EQ(plain.voxelSpan(0, 0), (std::array<int, 2>{0, 8}));
  EXPECT_EQ(plain.voxelSpan(0, 2), (std::array<int, 2>{16, 20}));  // clipped
  EXPECT_DOUBLE_EQ(plain.firstCentre(), 3.5);
  // Half overlap: twice as many blocks, each B wide, centred every B/2.
  const NmdGrid half = NmdGrid::forVolume({20, 16, 1}, {8, true});
  EXPECT_EQ(half.dims, (std::array<int, 3>{5, 4, 1}));
  EXPECT_EQ(half.voxelSpan(0, 0), (std::array<int, 2>{0, 6}));  // [-2, 6) clipped
  EXPECT_EQ(half.voxelSpan(0, 1), (std::array<int, 2>{2, 10}));
  EXPECT_EQ(half.voxelSpan(0, 4), (std::array<int, 2>{14, 20}));  // [14, 22) clipped
  EXPECT_DOUBLE_EQ(half.firstCentre(), 1.5);
  EXPECT_DOUBLE_EQ(half.blockCoordinate({5.5, 0, 0}).x, 1.0);  // the centre of [2, 10)
  // An odd stride (B = 6): the centre is the span's midpoint, not j*s + (s-1)/2.
  const NmdGrid six = NmdGrid::forVolume({12, 1, 1}, {6, true});
  EXPECT_EQ(six.voxelSpan(0, 1), (std::array<int, 2>{2, 8}));
  EXPECT_DOUBLE_EQ(six.blockCoordinate({4.5, 0, 0}).x, 1.0);
  // A volume smaller than one block: one block of everything.
  const NmdGrid tiny = NmdGrid::forVolume({1, 1, 1}, {16, true});
  EXPECT_EQ(tiny.blockCount(), 1u);
  EXPECT_EQ(tiny.voxelSpan(2, 0), (std::array<int, 2>{0, 1}));
}

TEST(NmdEncoder, HalfSpaceGivesTheCoveredFraction) {
  // P = 1 for x < 5, else 0: block averages are the share of each span below 5.
  const std::array<int, 3> dims{16, 4, 4};
  std::vector<float> p(16 * 4 * 4);
  for (std::size_t n = 0; n < p.size(); ++n) p[n] = (n % 16) < 5 ? 1.0f : 0.0f;
  for (bool overlap : {false, true}) {
    const NmdGrid g = NmdGrid::forVolume(dims, {4, overlap});
    const std::vector<double> a = blockAverages(p, g, 2);
    for (int x = 0; x < g.dims[0]; ++x) {
      const auto s = g.voxelSpan(0, x);
      const double expected = double(std::clamp(5, s[0], s[1]) - s[0]) / (s[1] - s[0]);
      EXPECT_DOUBLE_EQ(a[std::size_t(x)], expected) << "block " << x << " overlap " << overlap;
    }
  }
}

TEST(NmdEncoder, SeparableSumsMatchDirectAveragesWithNaNVoxels) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (const std::array<int, 3> dims :
       {std::array<int, 3>{1, 1, 1}, {3, 5, 2}, {17, 9, 11}, {33, 20, 7}}) {
    std::vector<float> p(std::size_t{1} * dims[0] * dims[1] * dims[2]);
    for (float& v : p) v = u(rng) < 0.05f ? std::numeric_limits<float>::quiet_NaN() : u(rng);
    for (int b : {4, 6, 8, 16})
      for (bool overlap : {false, true}) {
        const NmdGrid g = NmdGrid::forVolume(dims, {b, overlap});
        const std::vector<double> a = blockAverages(p, g, 2);
        std::size_t n = 0;
        for (int z = 0; z < g.dims[2]; ++z)
          for (int y = 0; y < g.dims[1]; ++y)
            for (int x = 0; x < g.dims[0]; ++x, ++n)
              ASSERT_NEAR(a[n], directAverage(p, g, x, y, z), 1e-12)
                  << dims[0] << "x" << dims[1] << "x" << dims[2] << " B=" << b;
      }
  }
}

TEST(NmdEncoder, AllNaNBlockAveragesZero) {
  std::vector<float> p(8, std::numeric_limits<float>::quiet_NaN());
  const std::vector<double> a = blockAverages(p, NmdGrid::forVolume({2, 2, 2}, {4, false}));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], 0.0);
}

TEST(NmdEncoder, QuantisationAndInterpolationStayWithinHalfALevel) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const std::array<int, 3> dims{24, 20, 16};
  std::vector<float> p(std::size_t{1} * dims[0] * dims[1] * dims[2]);
  for (float& v : p) v = u(rng);
  NmdVolume exact, stored;
  exact.grid = stored.grid = NmdGrid::forVolume(dims, {8, true});
  const std::vector<double> a = blockAverages(p, exact.grid);
  stored.texels = quantiseNmd(a);
  stored.materials = {"m"};
  stored.texelChannels = 1;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(stored.texels[i] / 255.0 - a[i]));
  EXPECT_LE(worst, 0.5 / 255.0 + 1e-15);
  // Trilinear weights are a convex combination, so the bound holds between centres too.
  const NmdGrid& g = stored.grid;
  auto exactAt = [&](glm::dvec3 idx) {
    const glm::dvec3 c = glm::clamp(g.blockCoordinate(idx), glm::dvec3(0.0),
                                    glm::dvec3(g.dims[0] - 1, g.dims[1] - 1, g.dims[2] - 1));
    const glm::ivec3 i0(glm::floor(c));
    const glm::dvec3 f = c - glm::dvec3(i0);
    double v = 0.0;
    for (int n = 0; n < 8; ++n) {
      const glm::ivec3 o(n & 1, (n >> 1) & 1, (n >> 2) & 1);
      const glm::ivec3 q =
          glm::min(i0 + o, glm::ivec3(g.dims[0] - 1, g.dims[1] - 1, g.dims[2] - 1));
      const double w = (o.x ? f.x : 1 - f.x) * (o.y ? f.y : 1 - f.y) * (o.z ? f.z : 1 - f.z);
      v += w * a[(std::size_t(q.z) * g.dims[1] + q.y) * g.dims[0] + q.x];
    }
    return v;
  };
  for (int n = 0; n < 500; ++n) {
    const glm::dvec3 idx(u(rng) * 26 - 1, u(rng) * 22 - 1, u(rng) * 18 - 1);
    double got = 0.0;
    stored.sample(idx, &got);
    EXPECT_LE(std::abs(got - exactAt(idx)), 0.5 / 255.0 + 1e-12);
  }
}

TEST(NmdVolume, RangeBoundsEverySampleInItsBox) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  NmdVolume v;
  v.grid = NmdGrid::forVolume({30, 26, 20}, {6, true});
  v.materials = {"a", "b"};
  v.texelChannels = 2;
  v.texels.resize(v.grid.blockCount() * 2);
  for (auto& t : v.texels) t = std::uint8_t(u(rng) * 255.0);
  for (int n = 0; n < 200; ++n) {
    const glm::dvec3 lo(u(rng) * 34 - 2, u(rng) * 30 - 2, u(rng) * 24 - 2);
    const glm::dvec3 hi = lo + glm::dvec3(u(rng) * 6, u(rng) * 6, u(rng) * 6);
    double mn[2], mx[2], s[2];
    v.range(lo, hi, mn, mx);
    for (int k = 0; k < 20; ++k) {
      v.sample(lo + (hi - lo) * glm::dvec3(u(rng), u(rng), u(rng)), s);
      for (int c = 0; c < 2; ++c) {
        EXPECT_GE(s[c], mn[c] - 1e-12);
        EXPECT_LE(s[c], mx[c] + 1e-12);
      }
    }
  }
}

TEST(NmdVolume, MemoryAgainstLocalHistograms) {
  // The figures: a 256^3 grid of blocks, 8 bits per material, against 16^2-bin
  // histograms at the same granularity.
  NmdVolume v;
  v.grid = NmdGrid::forVolume({1024, 1024, 1024}, {8, true});
  EXPECT_EQ(v.grid.blockCount(), 256u * 256u * 256u);
  v.texelChannels = 1;
  v.texels.resize(v.grid.blockCount());
  EXPECT_EQ(v.memoryBytes(), 16u << 20);
  EXPECT_EQ(v.histogramBytes(256), std::size_t(4294967296ull));
  EXPECT_EQ(NmdVolume::texelChannelsFor(3), 4);
}

Volume airBloodBoneVolume() {
  // x < 8: air, 8..15: blood, >= 16: bone, as int16 HU.
  Volume v({24, 8, 8}, VoxelType::I16);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 24; ++i) v.setStored(i, j, k, i < 8 ? -1000 : i < 16 ? 300 : 1200);
  v.source = "air-blood-bone test volume";
  return v;
}

TEST(NmdEncoder, ClassifierResponsesOfLabelledMaterials) {
  const Volume v = airBloodBoneVolume();
  const TransferFunction tf = test::airBloodBoneTf();
  const NmdVolume nmd = computeNmd(v, tf, {"blood"}, {8, false});
  ASSERT_EQ(nmd.grid.dims[0], 3);
  EXPECT_EQ(nmd.at(0, 0, 0, 0), 0);
  EXPECT_EQ(nmd.at(0, 1, 0, 0), 255);
  EXPECT_EQ(nmd.at(0, 2, 0, 0), 0);
  EXPECT_HAS(test::errorOf([&] {
               computeNmd(v, tf, {"metal"}, {8, false});
             }),
             "no widget labelled 'metal'");
  Volume rgb({4, 4, 4}, VoxelType::U8, 3);
  rgb.source = "rgb.vti";
  EXPECT_HAS(test::errorOf([&] {
               computeNmd(rgb, tf, {"air"}, {8, false});
             }),
             "'rgb.vti' has 3 components");
}

TEST(NmdCache, RecomputesOnlyTheMaterialsWhoseClassifierChanged) {
  Volume v = airBloodBoneVolume();
  TransferFunction tf =
      test::withRules(test::airBloodBoneTf(), {"air near blood and not near bone"});
  NmdCache cache;
  auto first = cache.update(v, tf, 2);
  ASSERT_TRUE(first);
  EXPECT_EQ(cache.lastUpdate().materialsComputed, 2);
  EXPECT_EQ(first->materials, (std::vector<std::string>{"blood", "bone"}));
  EXPECT_EQ(first->texelChannels, 2);

  EXPECT_EQ(cache.update(v, tf, 2), first);  // nothing changed: the same NMD
  EXPECT_EQ(cache.lastUpdate().materialsComputed, 0);

  // Colour and peak opacity are not part of a classifier.
  std::vector<Widget> w = tf.widgets();
  w[2].colour = {0.5, 0.5, 0.5};
  w[2].opacity = 0.2;
  TransferFunction recoloured(w, tf.combineRule());
  recoloured.conditions = tf.conditions;
  cache.update(v, recoloured, 2);
  EXPECT_EQ(cache.lastUpdate().materialsComputed, 0);

  // Moving the bone ramp changes bone's classifier only (blood's is unaffected).
  w[2].p = {700, 900, 0, 0};
  TransferFunction moved(w, tf.combineRule());
  moved.conditions = tf.conditions;
  auto second = cache.update(v, moved, 2);
  EXPECT_EQ(cache.lastUpdate().materialsComputed, 1);
  EXPECT_NE(second, first);

  // Edited voxels recompute everything.
  v.setStored(0, 0, 0, 300);
  cache.update(v, moved, 2);
  EXPECT_EQ(cache.lastUpdate().materialsComputed, 2);
  // So does another block size.
  moved.conditions.nmd.blockSize = 4;
  auto third = cache.update(v, moved, 2);
  EXPECT_EQ(cache.lastUpdate().materialsComputed, 2);
  EXPECT_EQ(third->grid.options.blockSize, 4);
  // And a function without conditions has no NMD.
  EXPECT_EQ(cache.update(v, test::airBloodBoneTf(), 2), nullptr);
}

TEST(NmdEncoder, GradientClassifiersSeeTheGradientAtEachVoxel) {
  // v = 3 i HU with 1.5 mm voxels along x: 2 HU/mm inside, 1 HU/mm at the two faces (clamped
  // central differences are one-sided and halved there).
  Volume v({8, 3, 3}, VoxelType::I16);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 8; ++i) v.setStored(i, j, k, 3 * i);
  v.setGeometry({1.5, 1.0, 1.0}, {0, 0, 0}, glm::dmat3(1.0));
  const std::vector<float> g = gradientMagnitudes(v);
  EXPECT_FLOAT_EQ(g[3], 2.0f);
  EXPECT_FLOAT_EQ(g[0], 1.0f);
  EXPECT_FLOAT_EQ(g[7], 1.0f);
  Widget edge = test::makeWidget(WidgetShape::Rectangle, {-10, 100, 1.5, 2.5}, {1, 1, 1}, 0.5,
                                 WidgetAxes::ValueGradient);
  edge.label = "edge";
  const TransferFunction tf({edge}, CombineRule::MaxOpacity, "edges");
  const std::vector<float> p = materialProbabilities(v, MaterialClassifiers(tf), "edge");
  EXPECT_EQ(p[3], 1.0f);
  EXPECT_EQ(p[0], 0.0f);
  EXPECT_EQ(p[7], 0.0f);
  EXPECT_HAS(test::errorOf([&] { storedValueProbabilities(v, MaterialClassifiers(tf), "edge"); }),
             "1D classifiers only");
}

TEST(NmdCache, FloatVolumesCompareTheWidgetShapes) {
  Volume v({8, 8, 8}, VoxelType::F32);
  for (int i = 0; i < 8; ++i) v.setStored(i, 0, 0, 300.0);
  v.setStored(1, 1, 1, std::numeric_limits<double>::quiet_NaN());
  TransferFunction tf = test::withRules(test::airBloodBoneTf(), {"air near blood"});
  NmdCache cache;
  cache.update(v, tf, 2);
  EXPECT_EQ(cache.lastUpdate().materialsComputed, 1);
  cache.update(v, tf, 2);
  EXPECT_EQ(cache.lastUpdate().materialsComputed, 0);
  std::vector<Widget> w = tf.widgets();
  w[1].p = {100, 200, 400, 450};
  TransferFunction moved(w, tf.combineRule());
  moved.conditions = tf.conditions;
  cache.update(v, moved, 2);
  EXPECT_EQ(cache.lastUpdate().materialsComputed, 1);
}

}  // namespace
}  // namespace easel
