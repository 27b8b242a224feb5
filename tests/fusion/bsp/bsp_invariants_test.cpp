// The BSP on random and degenerate scenes of 1-16 boxes: the regions tile the union exactly
// once with the right masks (by point sampling away from the box planes), containing() agrees
// with brute force, the region volumes add up to the oracle's union volume, and the traversal
// orders are front-to-back along sampled rays, perspective and orthographic.
#include "fusion/bsp/bsp_tree.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "fusion/bsp/union_volume.h"
#include "tests/fusion/bsp/bsp_test_util.h"
#include "tests/fusion/bsp/random_scenes.h"

namespace easel::fusion {
namespace {

using testing::SceneFamily;

constexpr int kMaxSceneBoxes = 16;

struct Scene {
  std::vector<OrientedBox> boxes;
  BspTree tree;
  glm::dvec3 lo{0.0}, hi{0.0};
  double size = 0.0;  // bounding diagonal
  std::vector<glm::dvec3> regionLo, regionHi;
  std::vector<Plane> planes;  // of all boxes

  // Points closer than this to a box plane are not judged: which side they fall on is the
  // tolerance's business. Well above the BSP's epsilon and the vertex error along nearly
  // parallel planes (~1e-9 of the scene), far below any feature the families create.
  double skipDistance() const { return 1e-8 * size; }
  bool nearAPlane(const glm::dvec3& p) const {
    return std::any_of(planes.begin(), planes.end(), [&](const Plane& pl) {
      return std::abs(pl.signedDistance(p)) < skipDistance();
    });
  }
  std::string describe() const {
    std::ostringstream s;
    s << boxes.size() << " boxes, " << tree.regions().size() << " regions";
    return s.str();
  }
};

Scene sceneOf(std::vector<OrientedBox> boxes) {
  Scene s;
  s.boxes = std::move(boxes);
  s.tree = BspTree::build(s.boxes);
  s.lo = glm::dvec3(INFINITY);
  s.hi = -s.lo;
  for (const auto& b : s.boxes) {
    for (const auto& c : b.corners()) {
      s.lo = glm::min(s.lo, c);
      s.hi = glm::max(s.hi, c);
    }
    for (const auto& p : b.planes()) s.planes.push_back(p);
  }
  s.size = glm::length(s.hi - s.lo);
  for (const Region& r : s.tree.regions()) {
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const auto& v : r.cell.vertices) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    s.regionLo.push_back(lo);
    s.regionHi.push_back(hi);
  }
  return s;
}

// Scene `seed` of a family, with 1 + seed % maxBoxes boxes.
Scene makeScene(std::uint64_t seed, SceneFamily family, int maxBoxes = kMaxSceneBoxes) {
  std::mt19937_64 rng(seed * 7919 + std::uint64_t(family));
  return sceneOf(testing::randomScene(rng, 1 + int(seed % maxBoxes), family));
}

double uniform(std::mt19937_64& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}
glm::dvec3 randomDirection(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
}
glm::dvec3 pointIn(std::mt19937_64& rng, const glm::dvec3& lo, const glm::dvec3& hi) {
  return {uniform(rng, lo.x, hi.x), uniform(rng, lo.y, hi.y), uniform(rng, lo.z, hi.z)};
}

// Half uniform over the (slightly grown) bounds, half close to a random box corner (offsets
// log-uniform in 1e-7..1e-1 of the scene), where thin, touching and nearly parallel features
// live.
std::vector<glm::dvec3> samplePoints(const Scene& s, std::mt19937_64& rng, int n) {
  std::vector<glm::dvec3> pts;
  const glm::dvec3 grow = 0.05 * (s.hi - s.lo);
  for (int i = 0; i < n; ++i) {
    if (i % 2 == 0) {
      pts.push_back(pointIn(rng, s.lo - grow, s.hi + grow));
    } else {
      const auto& b =
          s.boxes[std::uniform_int_distribution<std::size_t>(0, s.boxes.size() - 1)(rng)];
      const glm::dvec3 corner = b.corners()[std::uniform_int_distribution<int>(0, 7)(rng)];
      pts.push_back(corner + randomDirection(rng) * s.size * std::pow(10.0, uniform(rng, -7, -1)));
    }
  }
  return pts;
}

std::vector<int> regionsContaining(const Scene& s, const glm::dvec3& p) {
  std::vector<int> found;
  const auto& regions = s.tree.regions();
  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (glm::any(glm::lessThan(p, s.regionLo[r])) || glm::any(glm::greaterThan(p, s.regionHi[r])))
      continue;
    if (regions[r].cell.contains(p)) found.push_back(int(r));
  }
  return found;
}

::testing::AssertionResult partitionHolds(const Scene& s, std::mt19937_64& rng) {
  for (const Region& r : s.tree.regions()) {
    if (r.mask == 0) return ::testing::AssertionFailure() << "a region with mask 0";
    if (r.mask >> s.boxes.size() != 0) return ::testing::AssertionFailure() << "mask beyond boxes";
  }
  for (const glm::dvec3& p : samplePoints(s, rng, 160)) {
    if (s.nearAPlane(p)) continue;
    const VolumeMask truth = boxesContaining(s.boxes, p);
    const std::vector<int> in = regionsContaining(s, p);
    if (truth == 0 && !in.empty()) {
      return ::testing::AssertionFailure() << "point outside every box lies in region " << in[0]
                                           << " (mask " << s.tree.regions()[in[0]].mask << ")";
    }
    if (truth != 0 && in.size() != 1) {
      return ::testing::AssertionFailure()
             << "point in boxes " << truth << " lies in " << in.size() << " regions";
    }
    if (truth != 0 && s.tree.regions()[in[0]].mask != truth) {
      return ::testing::AssertionFailure()
             << "point in boxes " << truth << " lies in a region of mask "
             << s.tree.regions()[in[0]].mask;
    }
    const VolumeMask viaTree = s.tree.containing(p);
    if (viaTree != truth) {
      return ::testing::AssertionFailure()
             << "containing() gives " << viaTree << ", the boxes " << truth;
    }
  }
  return ::testing::AssertionSuccess();
}

// Where a ray o + t d (t >= tMin) passes through each region: entry, for the regions it crosses
// over a length above minLength.
std::vector<std::pair<int, double>> crossings(const Scene& s, const glm::dvec3& o,
                                              const glm::dvec3& d, double tMin) {
  std::vector<std::pair<int, double>> out;
  const double minLength = 1e-5 * s.size;
  for (std::size_t r = 0; r < s.tree.regions().size(); ++r) {
    const auto t = s.tree.regions()[r].cell.clipRay(o, d);
    if (!t) continue;
    const double entry = std::max(t->first, tMin);
    if (t->second - entry > minLength) out.push_back({int(r), entry});
  }
  return out;
}

// The emitted order, restricted to the regions the ray crosses, has non-decreasing entries:
// a region emitted before one the ray reaches earlier would show a step back of at least the
// latter's length.
::testing::AssertionResult orderHolds(const Scene& s, const std::vector<int>& order,
                                      const glm::dvec3& o, const glm::dvec3& d, double tMin) {
  std::vector<int> rank(s.tree.regions().size(), -1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (order[i] < 0 || order[i] >= int(rank.size()) || rank[order[i]] >= 0) {
      return ::testing::AssertionFailure() << "the order is not a permutation of the regions";
    }
    rank[order[i]] = int(i);
  }
  if (std::count(rank.begin(), rank.end(), -1) != 0) {
    return ::testing::AssertionFailure() << "the order misses regions";
  }
  auto hits = crossings(s, o, d, tMin);
  std::sort(hits.begin(), hits.end(),
            [&](const auto& a, const auto& b) { return rank[a.first] < rank[b.first]; });
  const double tol = 1e-7 * s.size;
  for (std::size_t i = 1; i < hits.size(); ++i) {
    if (hits[i].second < hits[i - 1].second - tol) {
      return ::testing::AssertionFailure() << "region " << hits[i - 1].first << " (entry "
                                           << hits[i - 1].second << ") is emitted before region "
                                           << hits[i].first << " (entry " << hits[i].second << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult perspectiveOrderHolds(const Scene& s, std::mt19937_64& rng) {
  const glm::dvec3 mid = 0.5 * (s.lo + s.hi);
  for (int e = 0; e < 4; ++e) {
    // Eyes inside the bounds (often inside boxes) and outside at 0.6-2 diagonals.
    const glm::dvec3 eye = e % 2 == 0
                               ? pointIn(rng, s.lo, s.hi)
                               : mid + randomDirection(rng) * s.size * uniform(rng, 0.6, 2.0);
    const std::vector<int> order = s.tree.frontToBack(eye);
    for (int r = 0; r < 6; ++r) {
      const glm::dvec3 d =
          r % 2 == 0 ? glm::normalize(pointIn(rng, s.lo, s.hi) - eye) : randomDirection(rng);
      auto ok = orderHolds(s, order, eye, d, 0.0);
      if (!ok) return ok << " (eye " << e << ", ray " << r << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult orthographicOrderHolds(const Scene& s, std::mt19937_64& rng) {
  for (int v = 0; v < 4; ++v) {
    // Now and then along an axis: parallel to many planes at once.
    glm::dvec3 dir = randomDirection(rng);
    if (v == 3) dir = glm::dvec3(0, 0, 1);
    const std::vector<int> order = s.tree.frontToBackOrthographic(dir);
    for (int r = 0; r < 6; ++r) {
      const glm::dvec3 o = pointIn(rng, s.lo, s.hi) - 2.0 * s.size * dir;
      auto ok = orderHolds(s, order, o, dir, -INFINITY);
      if (!ok) return ok << " (view " << v << ", ray " << r << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

// Each cell is a closed, consistently oriented surface whose face planes fit its vertices and
// confine it to their hull: the planes (what contains() and clipRay() use) and the vertices
// (what a rasteriser draws) describe the same cell.
::testing::AssertionResult cellsAreWellFormed(const Scene& s, std::mt19937_64& rng) {
  const double tol = 1e-8 * s.size;
  const auto& regions = s.tree.regions();
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const ConvexPolyhedron& c = regions[r].cell;
    auto fail = [&] { return ::testing::AssertionFailure() << "region " << r << ": "; };
    if (c.faces.size() < 4 || c.faces.size() != c.planes.size()) return fail() << "bad face count";
    std::vector<std::pair<int, int>> edges;
    for (std::size_t f = 0; f < c.faces.size(); ++f) {
      const auto& loop = c.faces[f];
      if (loop.size() < 3) return fail() << "face " << f << " has " << loop.size() << " vertices";
      for (std::size_t k = 0; k < loop.size(); ++k) {
        edges.push_back({loop[k], loop[(k + 1) % loop.size()]});
        if (std::abs(c.planes[f].signedDistance(c.vertices[loop[k]])) > tol)
          return fail() << "a vertex off its face " << f;
      }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t e = 0; e < edges.size(); ++e) {
      if (e > 0 && edges[e] == edges[e - 1]) return fail() << "an edge used twice the same way";
      if (!std::binary_search(edges.begin(), edges.end(),
                              std::pair{edges[e].second, edges[e].first}))
        return fail() << "an open edge";
    }
    for (const auto& v : c.vertices) {
      if (!c.contains(v, tol)) return fail() << "a vertex in front of a face plane";
    }
    if (!(c.volume() > 0.0)) return fail() << "volume " << c.volume();
    const glm::dvec3 mid = c.centroid();
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 d = randomDirection(rng);
      const auto t = c.clipRay(mid, d);
      if (!t) return fail() << "a line through the centroid misses the planes";
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& v : c.vertices) {
        lo = std::min(lo, glm::dot(v - mid, d));
        hi = std::max(hi, glm::dot(v - mid, d));
      }
      if (t->first < lo - tol || t->second > hi + tol)
        return fail() << "the planes reach [" << t->first << ", " << t->second
                      << "] along a line, the vertices only [" << lo << ", " << hi << "]";
    }
  }
  return ::testing::AssertionSuccess();
}

class BspInvariants : public ::testing::TestWithParam<SceneFamily> {};

TEST_P(BspInvariants, RegionsTileTheUnionOnceWithTheRightMasks) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Scene s = makeScene(seed, GetParam());
    std::mt19937_64 rng(seed);
    ASSERT_TRUE(partitionHolds(s, rng)) << "seed " << seed << ": " << s.describe();
  }
}

TEST_P(BspInvariants, CellsAreClosedAndTheirPlanesFitTheirVertices) {
  for (std::uint64_t seed = 3000; seed < 3060; ++seed) {
    const Scene s = makeScene(seed, GetParam());
    std::mt19937_64 rng(seed + 3);
    ASSERT_TRUE(cellsAreWellFormed(s, rng)) << "seed " << seed << ": " << s.describe();
  }
}

TEST_P(BspInvariants, RegionVolumesSumToTheUnionVolume) {
  // Inclusion-exclusion is exponential in the number of mutually overlapping boxes: families
  // that stack boxes on one another stop at 10 boxes, the others go to 16.
  const SceneFamily f = GetParam();
  const bool stacked = f == SceneFamily::Duplicates || f == SceneFamily::Nested ||
                       f == SceneFamily::NearlyParallel || f == SceneFamily::Mixed;
  for (std::uint64_t seed = 0; seed < 48; ++seed) {
    const Scene s = makeScene(seed, f, stacked ? 10 : kMaxSceneBoxes);
    double sum = 0;
    for (const Region& r : s.tree.regions()) sum += r.cell.volume();
    const double expected = unionVolume(s.boxes);
    ASSERT_NEAR(sum, expected, 1e-9 * expected) << "seed " << seed << ": " << s.describe();
  }
}

TEST_P(BspInvariants, PerspectiveOrderIsFrontToBackAlongRays) {
  for (std::uint64_t seed = 5000; seed < 5080; ++seed) {
    const Scene s = makeScene(seed, GetParam());
    std::mt19937_64 rng(seed + 1);
    ASSERT_TRUE(perspectiveOrderHolds(s, rng)) << "seed " << seed << ": " << s.describe();
  }
}

TEST_P(BspInvariants, OrthographicOrderIsFrontToBackAlongRays) {
  for (std::uint64_t seed = 6000; seed < 6080; ++seed) {
    const Scene s = makeScene(seed, GetParam());
    std::mt19937_64 rng(seed + 2);
    ASSERT_TRUE(orthographicOrderHolds(s, rng)) << "seed " << seed << ": " << s.describe();
  }
}

TEST_P(BspInvariants, StatsAreConsistent) {
  for (std::uint64_t seed = 7000; seed < 7048; ++seed) {
    const Scene s = makeScene(seed, GetParam());
    const BspStats& st = s.tree.stats();
    ASSERT_EQ(st.regions, int(s.tree.regions().size()));
    ASSERT_GE(st.nodes, st.regions);
    ASSERT_LE(st.depth, 6 * int(s.boxes.size()))
        << "seed " << seed;  // each plane cuts once per path
    ASSERT_NEAR(st.epsilon, 1e-11 * s.size, 1e-13 * s.size);
  }
}

// Scanner-like coordinates: a scene ~25 units across placed ~5000 units from the origin, where
// rounding is some 200 times coarser relative to the scene than near the origin (eps follows).
TEST(BspFarFromOrigin, InvariantsHoldForTranslatedScenes) {
  for (std::uint64_t seed = 0; seed < 24; ++seed) {
    std::mt19937_64 rng(seed * 31 + 5);
    auto boxes = testing::randomScene(rng, 1 + int(seed % 8), testing::kAllFamilies[seed % 8]);
    for (auto& b : boxes) b.indexToWorld[3] += glm::dvec4(4000.0, -2500.0, 1500.0, 0.0);
    const Scene s = sceneOf(std::move(boxes));
    ASSERT_TRUE(partitionHolds(s, rng)) << "seed " << seed << ": " << s.describe();
    ASSERT_TRUE(cellsAreWellFormed(s, rng)) << "seed " << seed << ": " << s.describe();
    double sum = 0;
    for (const Region& r : s.tree.regions()) sum += r.cell.volume();
    const double expected = unionVolume(s.boxes);
    ASSERT_NEAR(sum, expected, 1e-9 * expected) << "seed " << seed << ": " << s.describe();
  }
}

INSTANTIATE_TEST_SUITE_P(Families, BspInvariants, ::testing::ValuesIn(testing::kAllFamilies),
                         [](const ::testing::TestParamInfo<SceneFamily>& param) {
                           return testing::familyName(param.param);
                         });

// Small scenes with known partitions.
using testing::aabb;

TEST(BspKnownScenes, OneBoxIsOneRegionAndNothingOutside) {
  const std::vector<OrientedBox> boxes{aabb({0, 0, 0}, {2, 3, 4})};
  const BspTree t = BspTree::build(boxes);
  ASSERT_EQ(t.regions().size(), 1u);
  EXPECT_EQ(t.regions()[0].mask, 1u);
  EXPECT_NEAR(t.regions()[0].cell.volume(), 24.0, 1e-12);
  EXPECT_EQ(t.containing({1, 1, 1}), 1u);
  EXPECT_EQ(t.containing({5, 1, 1}), 0u);
  EXPECT_EQ(t.stats().depth, 0);
}

TEST(BspKnownScenes, IdenticalBoxesAreOneRegionWithBothBits) {
  const std::vector<OrientedBox> boxes{aabb({0, 0, 0}, {2, 3, 4}), aabb({0, 0, 0}, {2, 3, 4})};
  const BspTree t = BspTree::build(boxes);
  ASSERT_EQ(t.regions().size(), 1u);
  EXPECT_EQ(t.regions()[0].mask, 3u);
}

TEST(BspKnownScenes, TwoOverlappingBoxesGiveEachMaskItsVolume) {
  const std::vector<OrientedBox> boxes{aabb({0, 0, 0}, {2, 2, 2}), aabb({1, 1, 1}, {4, 4, 4})};
  const BspTree t = BspTree::build(boxes);
  double byMask[4] = {0, 0, 0, 0};
  for (const Region& r : t.regions()) byMask[r.mask] += r.cell.volume();
  EXPECT_NEAR(byMask[1], 7.0, 1e-12);
  EXPECT_NEAR(byMask[2], 26.0, 1e-12);
  EXPECT_NEAR(byMask[3], 1.0, 1e-12);
  EXPECT_EQ(t.containing({1.5, 1.5, 1.5}), 3u);
  EXPECT_EQ(t.containing({0.5, 3, 0.5}), 0u);  // inside the bounds, outside both boxes
}

TEST(BspKnownScenes, TouchingBoxesShareAFaceWithoutOverlap) {
  const std::vector<OrientedBox> boxes{aabb({0, 0, 0}, {1, 1, 1}), aabb({1, 0, 0}, {2, 1, 1})};
  const BspTree t = BspTree::build(boxes);
  ASSERT_EQ(t.regions().size(), 2u);
  EXPECT_EQ(t.regions()[0].mask | t.regions()[1].mask, 3u);
  EXPECT_NEAR(t.regions()[0].cell.volume() + t.regions()[1].cell.volume(), 2.0, 1e-12);
  // From the left the left box first; looking from the right, the right one.
  auto maskOf = [&](int r) { return t.regions()[r].mask; };
  EXPECT_EQ(maskOf(t.frontToBack({-5, 0.5, 0.5})[0]), 1u);
  EXPECT_EQ(maskOf(t.frontToBack({7, 0.5, 0.5})[0]), 2u);
  EXPECT_EQ(maskOf(t.frontToBackOrthographic({1, 0, 0})[0]), 1u);
  EXPECT_EQ(maskOf(t.frontToBackOrthographic({-1, 0, 0})[0]), 2u);
}

}  // namespace
}  // namespace easel::fusion
