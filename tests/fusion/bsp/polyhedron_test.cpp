// ConvexPolyhedron and split(): volumes, orientation, ray clipping and cuts with known answers.
#include "fusion/bsp/convex_polyhedron.h"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "fusion/bsp/polyhedron_split.h"
#include "tests/fusion/bsp/bsp_test_util.h"

namespace easel::fusion {
namespace {

using testing::aabb;
using testing::boxWith;

const ConvexPolyhedron kCube = ConvexPolyhedron::fromBox(aabb({0, 0, 0}, {1, 1, 1}));

Plane plane(glm::dvec3 n, double offset) {
  const double len = glm::length(n);
  return Plane{n / len, offset / len};
}

// Every face loop's Newell normal agrees with its plane, and every vertex is on or behind every
// plane: a closed convex cell with consistent orientation.
void expectWellFormed(const ConvexPolyhedron& p, double tol = 1e-12) {
  ASSERT_EQ(p.faces.size(), p.planes.size());
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    ASSERT_GE(p.faces[f].size(), 3u);
    glm::dvec3 n{0.0};
    const glm::dvec3 c = p.vertices[p.faces[f][0]];
    for (std::size_t i = 1; i + 1 < p.faces[f].size(); ++i) {
      n += glm::cross(p.vertices[p.faces[f][i]] - c, p.vertices[p.faces[f][i + 1]] - c);
    }
    EXPECT_GT(glm::dot(n, p.planes[f].normal), 0.0) << "face " << f;
    for (int v : p.faces[f]) EXPECT_NEAR(p.planes[f].signedDistance(p.vertices[v]), 0.0, tol);
  }
  for (const auto& v : p.vertices) EXPECT_TRUE(p.contains(v, tol));
}

TEST(BspConvexPolyhedron, UnitCubeHasVolumeOneAndCentroidHalf) {
  expectWellFormed(kCube);
  EXPECT_NEAR(kCube.volume(), 1.0, 1e-15);
  EXPECT_EQ(kCube.centroid(), glm::dvec3(0.5));
  EXPECT_TRUE(kCube.contains({0.5, 0.5, 0.5}));
  EXPECT_TRUE(kCube.contains({1, 1, 1}));
  EXPECT_FALSE(kCube.contains({1.001, 0.5, 0.5}));
  EXPECT_TRUE(kCube.contains({1.001, 0.5, 0.5}, 0.01));
}

// |det| times the index volume, for a rotated, sheared, reflecting matrix.
TEST(BspConvexPolyhedron, ObliqueBoxVolumeIsDeterminantTimesIndexVolume) {
  glm::dmat4 m = glm::rotate(glm::dmat4(1.0), 1.1, glm::dvec3(-2, 1, 0.5));
  m = glm::scale(m, glm::dvec3(0.7, 1.9, 3.1));
  m[2] += 0.4 * m[0] - 0.2 * m[1];
  m[3] = glm::dvec4(-30, 12, 5, 1);
  for (bool reflect : {false, true}) {
    glm::dmat4 mm = m;
    if (reflect) mm[0] = -mm[0];
    const ConvexPolyhedron p = ConvexPolyhedron::fromBox(boxWith(mm, {-0.5, 1, 2}, {4.5, 3, 9}));
    expectWellFormed(p, 1e-11);
    const double expected = std::abs(glm::determinant(glm::dmat3(mm))) * 5 * 2 * 7;
    EXPECT_NEAR(p.volume(), expected, 1e-12 * expected) << reflect;
  }
}

TEST(BspPolyhedronSplit, AxisPlaneCutsTheCubeIntoTwoSlabs) {
  const PolyhedronSplit s = split(kCube, plane({0, 0, 1}, 0.3), 1e-12);
  ASSERT_TRUE(s.back && s.front);
  expectWellFormed(*s.back);
  expectWellFormed(*s.front);
  EXPECT_NEAR(s.back->volume(), 0.3, 1e-15);
  EXPECT_NEAR(s.front->volume(), 0.7, 1e-15);
  EXPECT_EQ(s.back->faces.size(), 6u);
  EXPECT_TRUE(s.back->contains({0.5, 0.5, 0.1}));
  EXPECT_FALSE(s.back->contains({0.5, 0.5, 0.4}));
  EXPECT_TRUE(s.front->contains({0.5, 0.5, 0.4}));
}

TEST(BspPolyhedronSplit, DiagonalPlaneThroughEdgesHalvesTheCube) {
  // x = y passes through two cube edges: on-plane vertices, no crossing on those edges.
  const PolyhedronSplit s = split(kCube, plane({1, -1, 0}, 0.0), 1e-12);
  ASSERT_TRUE(s.back && s.front);
  expectWellFormed(*s.back);
  expectWellFormed(*s.front);
  EXPECT_NEAR(s.back->volume(), 0.5, 1e-15);
  EXPECT_NEAR(s.front->volume(), 0.5, 1e-15);
  EXPECT_EQ(s.back->vertices.size(), 6u);  // a triangular prism
  EXPECT_EQ(s.back->faces.size(), 5u);
}

TEST(BspPolyhedronSplit, CornerCutGivesATetrahedronOfOneSixth) {
  // x + y + z = 1 cuts off the corner at the origin: the tetrahedron of volume 1/6, its cap the
  // triangle through three cube vertices.
  const PolyhedronSplit s = split(kCube, plane({1, 1, 1}, 1.0), 1e-12);
  ASSERT_TRUE(s.back && s.front);
  expectWellFormed(*s.back);
  expectWellFormed(*s.front);
  EXPECT_NEAR(s.back->volume(), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(s.front->volume(), 5.0 / 6.0, 1e-15);
  EXPECT_EQ(s.back->vertices.size(), 4u);
  EXPECT_EQ(s.back->faces.size(), 4u);
}

TEST(BspPolyhedronSplit, HexagonalSectionThroughTheCentre) {
  const PolyhedronSplit s = split(kCube, plane({1, 1, 1}, 1.5), 1e-12);
  ASSERT_TRUE(s.back && s.front);
  EXPECT_NEAR(s.back->volume(), 0.5, 1e-15);
  EXPECT_EQ(s.back->faces.back().size(), 6u);  // the cap
}

TEST(BspPolyhedronSplit, PlanesThatOnlyTouchLeaveTheCellWhole) {
  for (const Plane& p : {plane({0, 0, 1}, 1.0), plane({0, 0, -1}, 0.0), plane({1, 1, 0}, 2.0),
                         plane({0, 0, 1}, 1.0 + 1e-13), plane({0, 0, 1}, 1.0 - 1e-13)}) {
    const PolyhedronSplit s = split(kCube, p, 1e-12);
    EXPECT_TRUE(s.back.has_value());
    EXPECT_FALSE(s.front.has_value());
  }
  const PolyhedronSplit s = split(kCube, plane({0, 0, 1}, 0.0), 1e-12);
  EXPECT_TRUE(s.front && !s.back);
  EXPECT_NEAR(s.front->volume(), 1.0, 1e-15);
}

// Random cuts of a random box, repeatedly: the halves always add up to the whole.
TEST(BspPolyhedronSplit, HalvesOfRandomCutsAddUpToTheWhole) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  glm::dmat4 m = glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(1, 1, 0));
  m[2] += 0.3 * m[1];
  ConvexPolyhedron cell = ConvexPolyhedron::fromBox(boxWith(m, {0, 0, 0}, {3, 2, 1}));
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
    const Plane p{n, glm::dot(n, cell.centroid()) + 0.2 * g(rng)};
    const PolyhedronSplit s = split(cell, p, 1e-12);
    const double whole = cell.volume();
    if (!s.back || !s.front) continue;
    expectWellFormed(*s.back, 1e-10);
    expectWellFormed(*s.front, 1e-10);
    EXPECT_NEAR(s.back->volume() + s.front->volume(), whole, 1e-13 * whole);
    cell = s.back->volume() > s.front->volume() ? *s.back : *s.front;
  }
}

TEST(BspConvexPolyhedron, ClipRayKnownAnswers) {
  // Through the cube along x from x = -1: enters at t = 1, leaves at t = 2.
  auto r = kCube.clipRay({-1, 0.5, 0.5}, {1, 0, 0});
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->first, 1.0);
  EXPECT_DOUBLE_EQ(r->second, 2.0);
  // Diagonal from the origin corner: the whole diagonal, t in [0, 1].
  r = kCube.clipRay({0, 0, 0}, {1, 1, 1});
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->first, 0.0, 1e-15);
  EXPECT_NEAR(r->second, 1.0, 1e-15);
  // From inside: entry behind the origin (negative t).
  r = kCube.clipRay({0.5, 0.5, 0.5}, {0, 0, 2});
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->first, -0.25);
  EXPECT_DOUBLE_EQ(r->second, 0.25);
  // Misses: parallel outside, and skew past a corner.
  EXPECT_FALSE(kCube.clipRay({-1, 2, 0.5}, {1, 0, 0}));
  EXPECT_FALSE(kCube.clipRay({-1, 1.2, 0.5}, {1, 1, 0}));
  // The corner-cut tetrahedron: along z through (0.25, 0.25) it spans z in [0, 0.5].
  const PolyhedronSplit s = split(kCube, plane({1, 1, 1}, 1.0), 1e-12);
  r = s.back->clipRay({0.25, 0.25, -3}, {0, 0, 1});
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->first, 3.0, 1e-15);
  EXPECT_NEAR(r->second, 3.5, 1e-15);
}

}  // namespace
}  // namespace easel::fusion
