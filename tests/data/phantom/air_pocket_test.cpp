// The air-pocket phantom (data/phantom/air_pocket_phantom.h): HU and materials at named points,
// pockets inside the blood with a margin of blood, the tissue air far from any blood, the air
// kinds and their voxel counts against the analytic volumes, determinism and the name.
#include "data/phantom/air_pocket_phantom.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "data/phantom/segment_distance.h"

namespace easel {
namespace {

using P = AirPocketPhantom;

PhantomOptions grid(std::array<int, 3> dims = {128, 128, 128}, glm::dvec3 spacing = {1, 1, 1}) {
  PhantomOptions o;
  o.dims = dims;
  o.spacing = spacing;
  return o;
}

// Near-uniform directions (Fibonacci sphere).
std::vector<glm::dvec3> directions(int n) {
  std::vector<glm::dvec3> d;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
    d.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  return d;
}

double sphereVolume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

TEST(AirPocketPhantom, NamedPointsHaveTheirValues) {
  const P p(grid());
  EXPECT_EQ(p.material(p.bloodCentre()), Material::Blood);
  EXPECT_EQ(p.hu(p.bloodCentre()), P::kBloodHU);
  EXPECT_EQ(p.material(p.softTissuePoint()), Material::SoftTissue);
  EXPECT_EQ(p.hu(p.softTissuePoint()), P::kSoftTissueHU);
  EXPECT_EQ(p.material(p.fatPoint()), Material::Fat);
  EXPECT_EQ(p.hu(p.fatPoint()), P::kFatHU);
  EXPECT_EQ(p.material(p.outsidePoint()), Material::Air);
  EXPECT_EQ(p.hu(p.outsidePoint()), P::kAirHU);
  for (const auto& s : p.bloodPockets()) {
    EXPECT_EQ(p.material(s.centre), Material::Air);
    EXPECT_EQ(p.hu(s.centre), P::kAirHU);
  }
  EXPECT_EQ(p.hu(0.5 * (p.airway().a + p.airway().b)), P::kAirHU);
  for (const auto& s : p.tissuePockets()) EXPECT_EQ(p.hu(s.centre), P::kAirHU);
}

TEST(AirPocketPhantom, EveryPointsHuFitsItsMaterial) {
  const P p(grid({64, 64, 64}, {2, 2, 2}));
  const glm::dvec3 h = p.halfExtent();
  std::map<Material, int> seen;
  const int n = 41;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const glm::dvec3 q = h * (glm::dvec3(i, j, k) / double(n - 1) * 2.0 - 1.0);
        const Material m = p.material(q);
        const double expected = m == Material::Air          ? P::kAirHU
                                : m == Material::Fat        ? P::kFatHU
                                : m == Material::SoftTissue ? P::kSoftTissueHU
                                : m == Material::Blood      ? P::kBloodHU
                                                            : 1e9;
        ASSERT_EQ(p.hu(q), expected) << materialName(m);
        ASSERT_EQ(p.airKind(q) != AirKind::None, m == Material::Air);
        ++seen[m];
      }
  EXPECT_EQ(seen.size(), 4u);
  for (Material m : {Material::Air, Material::Fat, Material::SoftTissue, Material::Blood})
    EXPECT_GT(seen[m], 0) << materialName(m);
}

TEST(AirPocketPhantom, PocketSizesSpanTheRequestedRange) {
  const P p(grid());
  const double h = 64.0;
  ASSERT_GE(p.bloodPockets().size(), 5u);
  ASSERT_LE(p.bloodPockets().size(), 8u);
  double smallest = 1.0, largest = 0.0;
  for (const auto& s : p.bloodPockets()) {
    smallest = std::min(smallest, s.radius / h);
    largest = std::max(largest, s.radius / h);
  }
  EXPECT_GE(smallest, 0.03);
  EXPECT_LE(largest, 0.12);
  EXPECT_GT(largest / smallest, 3.0);
}

// Every point within the margin around a pocket, outside the pocket, is blood: sampled on
// shells and checked on every voxel centre.
void expectBloodAround(const P& p, double margin) {
  const auto dirs = directions(4000);
  for (std::size_t n = 0; n < p.bloodPockets().size(); ++n) {
    const auto& s = p.bloodPockets()[n];
    for (double f : {1e-6, 0.25, 0.5, 0.75, 1.0})
      for (const glm::dvec3& d : dirs)
        ASSERT_EQ(p.material(s.centre + d * (s.radius * (1 + 1e-9) + f * margin)), Material::Blood)
            << "pocket " << n << " shell " << f;
  }
}

TEST(AirPocketPhantom, PocketsHaveTwoVoxelsOfBloodAround) {
  const P p(grid());
  expectBloodAround(p, 2.0);
  const auto d = p.options().dims;
  for (const auto& s : p.bloodPockets()) {
    const double reach = s.radius + 2.0;
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i) {
          const glm::dvec3 q = p.voxelCentre(i, j, k);
          const double r = glm::length(q - s.centre);
          if (r > s.radius && r <= reach) {
            ASSERT_EQ(p.material(q), Material::Blood) << i << "," << j << "," << k;
          }
        }
  }
}

TEST(AirPocketPhantom, PocketsStayInsideTheBloodInAnyBox) {
  for (const auto& o : {grid({96, 80, 40}, {1.0, 1.2, 2.0}), grid({50, 40, 12}, {0.8, 1.0, 3.0}),
                        grid({40, 128, 64}, {1, 1, 1})}) {
    const P p(o);
    expectBloodAround(p, 1e-3 * std::min({p.halfExtent().x, p.halfExtent().y, p.halfExtent().z}));
    EXPECT_EQ(p.material(p.bloodCentre()), Material::Blood);
    EXPECT_EQ(p.material(p.softTissuePoint()), Material::SoftTissue);
    EXPECT_EQ(p.material(p.fatPoint()), Material::Fat);
  }
}

// The tissue air is "internal but not near blood": no NMD block of up to 16 voxels (16 voxel
// centres a side) that holds some of it holds blood, i.e. no blood voxel is within 15 voxels of
// a tissue-air voxel along every axis. Counted with a summed-volume table of the blood mask.
TEST(AirPocketPhantom, TissueAirIsFarFromBlood) {
  const P p(grid());
  const Volume materials = p.sampleMaterials(), kinds = p.sampleAirKinds();
  const auto d = p.options().dims;
  const auto at = [&](int i, int j, int k) {
    return (std::size_t(k) * (d[1] + 1) + std::size_t(j)) * (d[0] + 1) + std::size_t(i);
  };
  std::vector<int> sum(std::size_t(d[0] + 1) * (d[1] + 1) * (d[2] + 1), 0);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        sum[at(i + 1, j + 1, k + 1)] =
            (materials.stored(i, j, k) == double(Material::Blood) ? 1 : 0) +
            sum[at(i, j + 1, k + 1)] + sum[at(i + 1, j, k + 1)] + sum[at(i + 1, j + 1, k)] -
            sum[at(i, j, k + 1)] - sum[at(i, j + 1, k)] - sum[at(i + 1, j, k)] + sum[at(i, j, k)];
  auto bloodIn = [&](int i0, int j0, int k0, int i1, int j1, int k1) {  // [i0, i1) ...
    return sum[at(i1, j1, k1)] - sum[at(i0, j1, k1)] - sum[at(i1, j0, k1)] - sum[at(i1, j1, k0)] +
           sum[at(i0, j0, k1)] + sum[at(i0, j1, k0)] + sum[at(i1, j0, k0)] - sum[at(i0, j0, k0)];
  };
  ASSERT_GT(bloodIn(0, 0, 0, d[0], d[1], d[2]), 0);
  int tissueAir = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        if (kinds.stored(i, j, k) != double(AirKind::PocketInTissue)) continue;
        ++tissueAir;
        const int r = 15;
        ASSERT_EQ(bloodIn(std::max(i - r, 0), std::max(j - r, 0), std::max(k - r, 0),
                          std::min(i + r + 1, d[0]), std::min(j + r + 1, d[1]),
                          std::min(k + r + 1, d[2])),
                  0)
            << "blood within 15 voxels of tissue air at " << i << "," << j << "," << k;
      }
  EXPECT_GT(tissueAir, 1000);
  // Two voxels of soft tissue surround it, so it is internal air.
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const glm::dvec3 q = p.voxelCentre(i, j, k);
        const double ra = std::sqrt(segmentDistanceSquared(q, p.airway().a, p.airway().b));
        bool shell = ra > p.airway().radius && ra <= p.airway().radius + 2.0;
        for (const auto& s : p.tissuePockets()) {
          const double rs = glm::length(q - s.centre);
          shell = shell || (rs > s.radius && rs <= s.radius + 2.0);
        }
        if (shell) {
          ASSERT_EQ(p.material(q), Material::SoftTissue) << i << "," << j << "," << k;
        }
      }
}

TEST(AirPocketPhantom, AirKindsAtKnownPoints) {
  const P p(grid());
  for (const auto& s : p.bloodPockets()) EXPECT_EQ(p.airKind(s.centre), AirKind::PocketInBlood);
  EXPECT_EQ(p.airKind(p.outsidePoint()), AirKind::Outside);
  EXPECT_EQ(p.airKind(0.5 * (p.airway().a + p.airway().b)), AirKind::PocketInTissue);
  EXPECT_EQ(p.airKind(p.airway().a), AirKind::PocketInTissue);
  for (const auto& s : p.tissuePockets()) EXPECT_EQ(p.airKind(s.centre), AirKind::PocketInTissue);
  EXPECT_EQ(p.airKind(p.bloodCentre()), AirKind::None);
  EXPECT_EQ(p.airKind(p.softTissuePoint()), AirKind::None);
  EXPECT_EQ(p.airKind(p.fatPoint()), AirKind::None);
  EXPECT_STREQ(airKindName(AirKind::PocketInBlood), "pocket-in-blood");
  EXPECT_STREQ(airKindName(AirKind::PocketInTissue), "pocket-in-tissue");
}

TEST(AirPocketPhantom, AirKindCountsMatchTheAnalyticVolumes) {
  const P p(grid());
  const Volume kinds = p.sampleAirKinds();
  const Volume materials = p.sampleMaterials();
  ASSERT_EQ(kinds.type(), VoxelType::U8);
  ASSERT_EQ(kinds.dims(), materials.dims());
  EXPECT_EQ(kinds.voxelToWorld, materials.voxelToWorld);
  std::map<AirKind, double> count;
  const auto* k = kinds.as<std::uint8_t>();
  const auto* m = materials.as<std::uint8_t>();
  for (std::size_t n = 0; n < kinds.voxelCount(); ++n) {
    ASSERT_LE(k[n], std::uint8_t(AirKind::PocketInTissue));
    ASSERT_EQ(k[n] != std::uint8_t(AirKind::None), m[n] == std::uint8_t(Material::Air));
    ++count[AirKind(k[n])];
  }
  double blood = 0.0;
  for (const auto& s : p.bloodPockets()) blood += sphereVolume(s.radius);
  const auto& a = p.airway();
  double tissue = M_PI * a.radius * a.radius * glm::length(a.b - a.a) + sphereVolume(a.radius);
  for (const auto& s : p.tissuePockets()) tissue += sphereVolume(s.radius);
  const glm::dvec3 h = p.halfExtent();
  const double outside = 8.0 * h.x * h.y * h.z - M_PI * 0.90 * h.x * 0.62 * h.y * 2.0 * h.z;
  EXPECT_NEAR(count[AirKind::PocketInBlood] / blood, 1.0, 0.03) << count[AirKind::PocketInBlood];
  EXPECT_NEAR(count[AirKind::PocketInTissue] / tissue, 1.0, 0.03) << count[AirKind::PocketInTissue];
  EXPECT_NEAR(count[AirKind::Outside] / outside, 1.0, 0.01) << count[AirKind::Outside];
  // The larger pockets one by one (pockets are more than a voxel apart, so the pocket voxels
  // within a voxel of a sphere are that sphere's).
  const auto d = kinds.dims();
  for (const auto& s : p.bloodPockets()) {
    if (s.radius < 4.0) continue;
    int n = 0;
    for (int z = 0; z < d[2]; ++z)
      for (int y = 0; y < d[1]; ++y)
        for (int x = 0; x < d[0]; ++x)
          if (kinds.stored(x, y, z) == double(AirKind::PocketInBlood) &&
              glm::length(p.voxelCentre(x, y, z) - s.centre) <= s.radius + 1.0)
            ++n;
    EXPECT_NEAR(n / sphereVolume(s.radius), 1.0, 0.05) << s.radius;
  }
}

TEST(AirPocketPhantom, SeedOnlyDrivesNoise) {
  PhantomOptions a = grid({32, 32, 32}), b = a;
  b.seed = 99;
  const Volume va = P(a).sample(), vb = P(b).sample();
  EXPECT_EQ(std::memcmp(va.data(), vb.data(), va.byteSize()), 0);
  const Volume ka = P(a).sampleAirKinds(), kb = P(b).sampleAirKinds();
  EXPECT_EQ(std::memcmp(ka.data(), kb.data(), ka.byteSize()), 0);
  a.noiseHU = b.noiseHU = 10.0;
  b.seed = a.seed;
  const Volume na = P(a).sample(), nb = P(b).sample();
  EXPECT_EQ(std::memcmp(na.data(), nb.data(), na.byteSize()), 0);
  EXPECT_NE(std::memcmp(na.data(), va.data(), na.byteSize()), 0);
}

TEST(AirPocketPhantom, NameIsRegistered) {
  const auto names = phantomNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "air-pockets"), names.end());
  const PhantomOptions o = grid({24, 20, 16});
  EXPECT_EQ(makePhantomTruth("air-pockets", o)->name(), "air-pockets");
  const Volume v = makePhantom("air-pockets", o), w = makeAirPocketPhantom(o);
  EXPECT_EQ(std::memcmp(v.data(), w.data(), v.byteSize()), 0);
  EXPECT_NE(v.source.find("air-pockets"), std::string::npos);
  EXPECT_NE(P(o).sampleAirKinds().source.find("air-pockets"), std::string::npos);
}

}  // namespace
}  // namespace easel
