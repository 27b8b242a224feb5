#include "data/phantom/vessel_phantom.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "data/phantom/random.h"

namespace easel {
namespace {

using V = VesselPhantom;

PhantomOptions cube(std::uint64_t seed = 1, int n = 48, double spacing = 1.0) {
  PhantomOptions o;
  o.dims = {n, n, n};
  o.spacing = {spacing, spacing, spacing};
  o.seed = seed;
  return o;
}

double distanceToSegment(glm::dvec3 p, const VesselSegment& s) {
  const glm::dvec3 ab = s.end - s.start;
  const double t = std::clamp(glm::dot(p - s.start, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (s.start + t * ab));
}

TEST(VesselPhantom, TreeIsConnectedAndTapers) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const V v(cube(seed));
    const auto& segs = v.segments();
    ASSERT_GE(segs.size(), 7u) << "seed " << seed;
    EXPECT_EQ(segs[0].parent, -1);
    EXPECT_EQ(segs[0].depth, 0);
    std::vector<std::vector<int>> children(segs.size());
    for (std::size_t s = 1; s < segs.size(); ++s) {
      const VesselSegment& c = segs[s];
      ASSERT_GE(c.parent, 0);
      ASSERT_LT(c.parent, int(s));  // parents precede children
      const VesselSegment& p = segs[std::size_t(c.parent)];
      EXPECT_EQ(c.depth, p.depth + 1);
      EXPECT_LT(c.depth, V::kMaxDepth);
      EXPECT_EQ(c.start, p.end);
      EXPECT_LT(c.radius, p.radius);
      EXPECT_NEAR(c.huStart, p.huEnd, 1e-9);
      children[std::size_t(c.parent)].push_back(int(s));
    }
    for (std::size_t s = 0; s < segs.size(); ++s) {
      ASSERT_LE(children[s].size(), 2u);
      if (children[s].size() == 2) {  // Murray's law at a full bifurcation
        const double r = segs[s].radius, r1 = segs[std::size_t(children[s][0])].radius,
                     r2 = segs[std::size_t(children[s][1])].radius;
        EXPECT_NEAR(r1 * r1 * r1 + r2 * r2 * r2, r * r * r, 1e-9 * r * r * r);
      }
    }
  }
}

TEST(VesselPhantom, ContrastFallsFromRootToFarthestLeaf) {
  const V v(cube(3));
  const auto& segs = v.segments();
  EXPECT_DOUBLE_EQ(segs[0].huStart, V::kRootHU);
  double lowest = V::kRootHU;
  for (const auto& s : segs) {
    EXPECT_LT(s.huEnd, s.huStart);
    EXPECT_GE(s.huEnd, V::kLeafHU - 1e-9);
    lowest = std::min(lowest, s.huEnd);
  }
  EXPECT_NEAR(lowest, V::kLeafHU, 1e-9);
  // On the root's axis, away from its children, HU interpolates the root's end values.
  const glm::dvec3 mid = 0.5 * (segs[0].start + segs[0].end);
  EXPECT_NEAR(v.hu(mid), 0.5 * (segs[0].huStart + segs[0].huEnd), 1e-9);
  EXPECT_EQ(v.material(mid), Material::Vessel);
}

TEST(VesselPhantom, VesselsStayInsideTheBox) {
  PhantomOptions o = cube(5);
  o.dims = {60, 40, 30};
  const V v(o);
  const glm::dvec3 h = v.halfExtent();
  for (const auto& s : v.segments())
    for (const glm::dvec3& p : {s.start, s.end})
      for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(p[a]) + s.radius, h[a] + 1e-9);
}

TEST(VesselPhantom, MaterialMatchesCapsulesByBruteForce) {
  const V v(cube(2));
  const glm::dvec3 h = v.halfExtent();
  PhantomRandom rng(123, 0);
  int inside = 0;
  for (int n = 0; n < 3000; ++n) {
    // Half the points near a random centreline, so both outcomes are exercised.
    glm::dvec3 p;
    if (n % 2) {
      const auto& s = v.segments()[std::size_t(rng.uniform() * double(v.segments().size()))];
      p = s.start + rng.uniform() * (s.end - s.start) +
          glm::dvec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)) * s.radius;
    } else {
      p = glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) * h;
    }
    int owner = -1;
    for (std::size_t s = 0; s < v.segments().size() && owner < 0; ++s)
      if (distanceToSegment(p, v.segments()[s]) <= v.segments()[s].radius) owner = int(s);
    ASSERT_EQ(v.segmentAt(p), owner);
    if (owner < 0) {
      ASSERT_EQ(v.material(p), Material::SoftTissue);
      ASSERT_EQ(v.hu(p), V::kSoftTissueHU);
    } else {
      ++inside;
      ASSERT_EQ(v.material(p), Material::Vessel);
      const auto& s = v.segments()[std::size_t(owner)];
      ASSERT_GE(v.hu(p), s.huEnd - 1e-9);
      ASSERT_LE(v.hu(p), s.huStart + 1e-9);
    }
  }
  EXPECT_GT(inside, 300);
}

TEST(VesselPhantom, DifferentSeedsGiveDifferentTrees) {
  const V a(cube(1)), b(cube(2));
  const bool sameShape =
      a.segments().size() == b.segments().size() && a.segments()[1].end == b.segments()[1].end;
  EXPECT_FALSE(sameShape);
  const Volume va = a.sample(), vb = b.sample();
  EXPECT_NE(std::memcmp(va.data(), vb.data(), va.byteSize()), 0);
}

TEST(VesselPhantom, OneSeedGivesOneShapeAtAnyScale) {
  const V coarse(cube(4, 32, 2.0)), fine(cube(4, 80, 0.5));
  ASSERT_EQ(coarse.segments().size(), fine.segments().size());
  const double ratio = 40.0 / 64.0;  // box edges 40 mm vs 64 mm
  for (std::size_t s = 0; s < fine.segments().size(); ++s) {
    EXPECT_NEAR(glm::length(fine.segments()[s].end - coarse.segments()[s].end * ratio), 0.0, 1e-9);
    EXPECT_NEAR(fine.segments()[s].radius, coarse.segments()[s].radius * ratio, 1e-12);
  }
}

TEST(VesselPhantom, VoxelsShowVesselsAtPlausibleFraction) {
  const V v(cube(1, 64));
  const Volume vol = v.sample();
  const Volume labels = v.sampleMaterials();
  std::size_t vessel = 0;
  for (std::size_t i = 0; i < vol.voxelCount(); ++i) {
    const double hu = vol.as<std::int16_t>()[i];
    if (labels.as<std::uint8_t>()[i] == std::uint8_t(Material::Vessel)) {
      ++vessel;
      ASSERT_GE(hu, V::kLeafHU);
      ASSERT_LE(hu, V::kRootHU);
    } else {
      ASSERT_EQ(hu, V::kSoftTissueHU);
    }
  }
  const double fraction = double(vessel) / double(vol.voxelCount());
  EXPECT_GT(fraction, 0.002);
  EXPECT_LT(fraction, 0.2);
  EXPECT_EQ(vol.valueRange().min, V::kSoftTissueHU);
}

}  // namespace
}  // namespace easel
