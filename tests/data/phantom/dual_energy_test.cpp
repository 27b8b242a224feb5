// The dual-energy phantom: channels, layout, the attenuation model in both channels, partial
// volume as the sub-sample mean, noise per channel, and the reason it exists (iodine and bone
// overlap in either energy alone but not in the joint plane).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "data/error.h"
#include "data/phantom/dual_energy_phantom.h"

namespace easel {
namespace {

using P = DualEnergyPhantom;

PhantomOptions grid(std::array<int, 3> dims, double noise = 0.0, std::uint64_t seed = 1) {
  PhantomOptions o;
  o.dims = dims;
  o.spacing = {1.0, 1.0, 1.0};
  o.noiseHU = noise;
  o.seed = seed;
  return o;
}

bool sameBytes(const Volume& a, const Volume& b) {
  return a.byteSize() == b.byteSize() && std::memcmp(a.data(), b.data(), a.byteSize()) == 0;
}

TEST(DualEnergyPhantom, VolumeHasThe80And140kVChannelsInOrder) {
  const PhantomOptions o = grid({48, 48, 16});
  const Volume v = makePhantom("dual-energy", o);
  EXPECT_EQ(v.type(), VoxelType::I16);
  EXPECT_EQ(v.components(), 2);
  ASSERT_EQ(v.channels.size(), 2u);
  EXPECT_EQ(v.channels[0], (Volume::Channel{"80 kV", 1.0, 0.0}));
  EXPECT_EQ(v.channels[1], (Volume::Channel{"140 kV", 1.0, 0.0}));
  EXPECT_EQ(v.channelName(0), "80 kV");
  EXPECT_EQ(v.channelName(1), "140 kV");
  EXPECT_EQ(v.rescaleSlope, 1.0);
  EXPECT_EQ(v.rescaleIntercept, 0.0);
  const P truth(o);
  EXPECT_EQ(v.voxelToWorld, truth.voxelToWorld());
  EXPECT_NE(v.source.find("dual-energy"), std::string::npos) << v.source;
  EXPECT_TRUE(sameBytes(v, truth.sampleDualEnergy()));
  EXPECT_TRUE(sameBytes(v, makeDualEnergyPhantom(o)));
  // Channel 1 really is the 140 kV image: bone at 400 mg/ml is 630 HU at 80 kV, 425 at 140 kV.
  EXPECT_EQ(v.channelRange(0).max, 630.0);
  EXPECT_EQ(v.channelRange(1).max, 425.0);
  const auto names = phantomNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "dual-energy"), names.end());
  EXPECT_EQ(makePhantomTruth("dual-energy", o)->name(), "dual-energy");
}

TEST(DualEnergyPhantom, ModelHasThePublishedStyleNumbers) {
  // Hand-computed from the header's table, not from the code under test.
  EXPECT_DOUBLE_EQ(P::modelHU(Material::Air, 0.0, 0), -1000.0);
  EXPECT_DOUBLE_EQ(P::modelHU(Material::Fat, 0.0, 1), -85.0);
  EXPECT_DOUBLE_EQ(P::modelHU(Material::SoftTissue, 0.0, 0), 50.0);
  EXPECT_DOUBLE_EQ(P::modelHU(Material::Blood, 0.0, 1), 38.0);
  EXPECT_DOUBLE_EQ(P::modelHU(Material::Iodine, 4.0, 0), 140.0);
  EXPECT_DOUBLE_EQ(P::modelHU(Material::Iodine, 4.0, 1), 90.0);
  EXPECT_DOUBLE_EQ(P::modelHU(Material::Iodine, 16.0, 1), 246.0);
  EXPECT_NEAR(P::modelHU(Material::Bone, 100.0, 0), 195.0, 1e-12);
  EXPECT_NEAR(P::modelHU(Material::Bone, 400.0, 1), 425.0, 1e-12);
  // The overlaps that make either energy alone ambiguous.
  EXPECT_NEAR(P::modelHU(Material::Iodine, 12.0, 0), P::modelHU(Material::Bone, 200.0, 0), 1e-12);
  EXPECT_NEAR(P::modelHU(Material::Iodine, 8.0, 1), P::modelHU(Material::Bone, 100.0, 1),
              2.0 + 1e-12);
  EXPECT_THROW(P::modelHU(Material::Lung, 0.0, 0), Error);
  EXPECT_THROW(P::modelHU(Material::Blood, 0.0, 2), Error);
  const P phantom(grid({16, 16, 4}));
  EXPECT_THROW(phantom.huAt({0, 0, 0}, -1), Error);
}

TEST(DualEnergyPhantom, LayoutIsBodyFatRingAndNineInserts) {
  const P p(grid({64, 48, 8}));
  const double m = 24.0;  // the smaller in-plane half extent
  EXPECT_DOUBLE_EQ(p.insertRadius(), 0.07 * 2.0 * m);
  ASSERT_EQ(p.inserts().size(), 9u);
  std::map<Material, std::vector<double>> found;
  for (const DualEnergyInsert& insert : p.inserts()) {
    const glm::dvec3 c(insert.centre, 3.0);
    EXPECT_EQ(p.material(c), insert.material);
    EXPECT_EQ(p.concentrationAt(c), insert.concentration);
    found[insert.material].push_back(insert.concentration);
    // Fully inside the soft tissue: the inner ellipse (semi-axes minus the fat) holds the
    // insert's farthest point, and no two inserts touch.
    const glm::dvec2 inner = p.bodySemiAxes() - glm::dvec2(p.fatThickness());
    const double reach = glm::length(insert.centre) + p.insertRadius();
    EXPECT_LT(reach, std::min(inner.x, inner.y));
    for (const DualEnergyInsert& other : p.inserts()) {
      if (&other != &insert) {
        EXPECT_GT(glm::length(other.centre - insert.centre), 2.0 * p.insertRadius() + 1.0);
      }
    }
  }
  EXPECT_EQ(found[Material::Blood], std::vector<double>{0.0});
  EXPECT_EQ(found[Material::Iodine], (std::vector<double>{4, 8, 12, 16}));
  EXPECT_EQ(found[Material::Bone], (std::vector<double>{100, 200, 300, 400}));
  EXPECT_EQ(p.material({31.9, 23.9, 0}), Material::Air);
  const glm::dvec2 b = p.bodySemiAxes();
  EXPECT_EQ(p.material({0, b.y - 0.5 * p.fatThickness(), 0}), Material::Fat);
  EXPECT_EQ(p.material({b.x - 0.5 * p.fatThickness(), 0, 0}), Material::Fat);
  // Between the centre insert (out to 3.36 mm) and the ring insert at +y (from 8.64 mm).
  EXPECT_EQ(p.material({0, 6.0, 0}), Material::SoftTissue);
  // The layout does not depend on z.
  EXPECT_EQ(p.huAt({3.0, -7.0, -3.5}, 1), p.huAt({3.0, -7.0, 3.5}, 1));
}

TEST(DualEnergyPhantom, InteriorVoxelsEqualTheModelExactlyInBothChannels) {
  const P p(grid({48, 48, 16}));
  const Volume v = p.sampleDualEnergy();
  const Volume interior = p.sampleInteriorMaterials();
  const Volume centres = p.sampleMaterials();
  std::map<double, int> perInsert;  // concentration -> interior voxels of its insert
  std::size_t checked = 0;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 48; ++j)
      for (int i = 0; i < 48; ++i) {
        const auto label = std::uint8_t(interior.stored(i, j, k));
        if (label == P::kMixedLabel) continue;
        const glm::dvec3 c = p.voxelCentre(i, j, k);
        const auto m = Material(label);
        ASSERT_EQ(double(label), centres.stored(i, j, k));
        for (int ch = 0; ch < 2; ++ch)
          ASSERT_EQ(v.value(i, j, k, ch), std::round(P::modelHU(m, p.concentrationAt(c), ch)))
              << i << "," << j << "," << k << " channel " << ch << " " << materialName(m);
        if (m == Material::Iodine || m == Material::Bone) ++perInsert[p.concentrationAt(c)];
        ++checked;
      }
  EXPECT_GT(checked, v.voxelCount() / 2);
  // r = 3.36 mm: about 25 pure voxels per slice in each insert.
  ASSERT_EQ(perInsert.size(), 8u);
  for (const auto& [conc, n] : perInsert) EXPECT_GE(n, 16 * 16) << conc << " mg/ml";
}

TEST(DualEnergyPhantom, VoxelValueIsTheMeanOfItsSubSamples) {
  const P p(grid({40, 36, 3}));
  const Volume v = p.sampleDualEnergy();
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 36; ++j)
      for (int i = 0; i < 40; ++i)
        for (int ch = 0; ch < 2; ++ch)
          ASSERT_LE(std::abs(v.value(i, j, k, ch) - p.voxelMeanHU(i, j, k, ch)), 0.5 + 1e-9)
              << i << "," << j << "," << k << " channel " << ch;
  // The sub-sample lattice is inside the voxel, symmetric about its centre.
  const glm::dvec3 lo = p.subSample(5, 6, 1, 0, 0, 0), hi = p.subSample(5, 6, 1, 3, 3, 3);
  const glm::dvec3 c = p.voxelCentre(5, 6, 1);
  EXPECT_NEAR(glm::length(lo - (c - 0.375)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(hi - (c + 0.375)), 0.0, 1e-12);
}

TEST(DualEnergyPhantom, PartialVolumeVoxelsLieBetweenTheirTwoMaterials) {
  const P p(grid({48, 48, 2}));
  const Volume v = p.sampleDualEnergy();
  const Volume interior = p.sampleInteriorMaterials();
  int mixedPairs = 0, strictlyBetween = 0;
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 48; ++i) {
      if (interior.stored(i, j, 0) != P::kMixedLabel) continue;
      // The distinct (material, concentration) of the 64 sub-samples and how many of each.
      std::map<std::pair<int, double>, int> parts;
      for (int sz = 0; sz < 4; ++sz)
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx) {
            const glm::dvec3 q = p.subSample(i, j, 0, sx, sy, sz);
            ++parts[{int(p.material(q)), p.concentrationAt(q)}];
          }
      ASSERT_GE(parts.size(), 2u) << i << "," << j;
      if (parts.size() != 2) continue;  // three materials meet: checked by the mean test
      ++mixedPairs;
      const auto a = parts.begin()->first, b = parts.rbegin()->first;
      const double f = parts.begin()->second / 64.0;  // volume fraction of a
      bool between = true;
      for (int ch = 0; ch < 2; ++ch) {
        const double va = P::modelHU(Material(a.first), a.second, ch);
        const double vb = P::modelHU(Material(b.first), b.second, ch);
        const double x = v.value(i, j, 0, ch);
        ASSERT_GE(x, std::min(va, vb) - 0.5) << i << "," << j << " channel " << ch;
        ASSERT_LE(x, std::max(va, vb) + 0.5) << i << "," << j << " channel " << ch;
        // The same volume fraction mixes both channels.
        ASSERT_NEAR(x, f * va + (1.0 - f) * vb, 0.5 + 1e-9) << i << "," << j << " channel " << ch;
        between = between && x > std::min(va, vb) && x < std::max(va, vb);
      }
      strictlyBetween += between ? 1 : 0;
    }
  // Every insert's rim, the fat ring's two edges and the body's surface.
  EXPECT_GT(mixedPairs, 300);
  EXPECT_GT(strictlyBetween, mixedPairs * 9 / 10);
}

TEST(DualEnergyPhantom, SameSeedGivesIdenticalBytes) {
  const Volume a = P(grid({32, 32, 4}, 10.0, 42)).sampleDualEnergy();
  const Volume b = P(grid({32, 32, 4}, 10.0, 42)).sampleDualEnergy();
  EXPECT_TRUE(sameBytes(a, b));
  EXPECT_FALSE(sameBytes(a, P(grid({32, 32, 4}, 10.0, 43)).sampleDualEnergy()));
  EXPECT_FALSE(sameBytes(a, P(grid({32, 32, 4}, 0.0, 42)).sampleDualEnergy()));
}

TEST(DualEnergyPhantom, NoiseSigmaIsNoiseHUAt80kVAnd60PercentOfItAt140kV) {
  const double noise = 20.0;
  const P p(grid({64, 64, 16}, noise, 7));
  const Volume v = p.sampleDualEnergy();
  const Volume interior = p.sampleInteriorMaterials();
  // A uniform region: the interior soft tissue (50 / 45 HU).
  double sum[2] = {0, 0}, sum2[2] = {0, 0}, cross = 0.0;
  std::size_t n = 0;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i) {
        if (interior.stored(i, j, k) != double(Material::SoftTissue)) continue;
        const double e0 = v.value(i, j, k, 0) - 50.0, e1 = v.value(i, j, k, 1) - 45.0;
        sum[0] += e0;
        sum[1] += e1;
        sum2[0] += e0 * e0;
        sum2[1] += e1 * e1;
        cross += e0 * e1;
        ++n;
      }
  ASSERT_GT(n, 10000u);
  const double mean0 = sum[0] / n, mean1 = sum[1] / n;
  const double sd0 = std::sqrt(sum2[0] / n - mean0 * mean0);
  const double sd1 = std::sqrt(sum2[1] / n - mean1 * mean1);
  std::cout << "noise " << noise << " HU over " << n << " soft-tissue voxels: 80 kV sigma " << sd0
            << ", 140 kV sigma " << sd1 << "\n";
  EXPECT_NEAR(sd0, noise, 0.1 * noise);
  EXPECT_NEAR(sd1, 0.6 * noise, 0.1 * 0.6 * noise);
  EXPECT_NEAR(mean0, 0.0, 0.5);
  EXPECT_NEAR(mean1, 0.0, 0.5);
  // Independent channels: no correlation.
  const double corr = (cross / n - mean0 * mean1) / (sd0 * sd1);
  EXPECT_LT(std::abs(corr), 0.03) << corr;
}

// The lowest error fraction of any single threshold "a below t, b above" (either way round).
double bestSingleThresholdError(std::vector<std::pair<double, bool>> samples) {
  std::sort(samples.begin(), samples.end());
  const std::size_t n = samples.size();
  std::size_t totalB = 0;
  for (const auto& s : samples) totalB += s.second ? 1 : 0;
  // Threshold below everything: all called "b" (errors: every a) or all "a" (every b).
  std::size_t aBelow = 0, bBelow = 0;
  std::size_t best = std::min(n - totalB, totalB);
  for (std::size_t i = 0; i < n; ++i) {
    (samples[i].second ? bBelow : aBelow) += 1;
    if (i + 1 < n && samples[i + 1].first == samples[i].first) continue;  // cut between values
    const std::size_t aAbove = (n - totalB) - aBelow, bAbove = totalB - bBelow;
    best = std::min({best, bBelow + aAbove, aBelow + bAbove});
  }
  return double(best) / double(n);
}

TEST(DualEnergyPhantom, NoSingleThresholdSeparatesIodineFromBoneButTheRatioDoes) {
  const P p(grid({64, 64, 8}));
  const Volume v = p.sampleDualEnergy();
  const Volume interior = p.sampleInteriorMaterials();
  std::vector<std::pair<double, bool>> at80, at140, ratio;  // (value, is bone)
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i) {
        const auto m = Material(std::uint8_t(interior.stored(i, j, k)));
        if (m != Material::Iodine && m != Material::Bone) continue;
        const bool bone = m == Material::Bone;
        const double a = v.value(i, j, k, 0), b = v.value(i, j, k, 1);
        at80.push_back({a, bone});
        at140.push_back({b, bone});
        ratio.push_back({a / b, bone});
      }
  ASSERT_GT(at80.size(), 2000u);
  const double e80 = bestSingleThresholdError(at80), e140 = bestSingleThresholdError(at140);
  const double eRatio = bestSingleThresholdError(ratio);
  std::cout << "best single threshold, iodine vs bone (" << at80.size()
            << " interior voxels, noise free): 80 kV " << e80 << ", 140 kV " << e140
            << ", 80/140 ratio " << eRatio << "\n";
  // With inserts of equal size both are 1/4: iodine (140..440 HU) below t = 460 HU at 80 kV and
  // (90..246 HU) below t = 290 HU at 140 kV, each with bone 100 and 200 mg/ml wrongly below.
  EXPECT_GT(e80, 0.2);
  EXPECT_GT(e140, 0.2);
  EXPECT_EQ(eRatio, 0.0);
}

}  // namespace
}  // namespace easel
