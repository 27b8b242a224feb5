// tubesFromPolylines: a straight line is an untwisted cylinder (radius, counts, area, closure
// with caps, outward winding), a helix has no frame flips, degenerate input follows the stated
// rules, bad options are refused with a message.
#include "data/geometry/tube_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>

#include "data/error.h"
#include "tests/support/error_message.h"
#include "tests/support/mesh_checks.h"

namespace easel::test {
namespace {

Mesh polylines(const std::vector<std::vector<glm::vec3>>& lines) {
  Mesh m;
  m.source = "lines.trx";
  for (const auto& line : lines) {
    std::vector<std::uint32_t>& ids = m.polylines.emplace_back();
    for (const glm::vec3& p : line) {
      ids.push_back(std::uint32_t(m.positions.size()));
      m.positions.push_back(p);
    }
  }
  return m;
}

// Distance of p from the line through a with unit direction d.
double fromAxis(glm::dvec3 p, glm::dvec3 a, glm::dvec3 d) {
  const glm::dvec3 v = p - a;
  return glm::length(v - glm::dot(v, d) * d);
}

// Every triangle's face normal agrees with its vertices' normals.
void expectOutwardWinding(const Mesh& m) {
  for (const auto& t : m.triangles) {
    const glm::dvec3 a(m.positions[t[0]]), b(m.positions[t[1]]), c(m.positions[t[2]]);
    const glm::dvec3 face = glm::cross(b - a, c - a);
    for (std::uint32_t v : t) ASSERT_GT(glm::dot(face, glm::dvec3(m.normals[v])), 0.0);
  }
}

const glm::dvec3 kAxis = glm::normalize(glm::dvec3(1.0, -2.0, 0.5));
const glm::dvec3 kStart(10.0, 20.0, -5.0);
const std::vector<double> kStations{0.0, 1.5, 2.0, 7.25, 9.0};  // 4 segments, uneven

Mesh straightLine() {
  std::vector<glm::vec3> line;
  for (double s : kStations) line.emplace_back(kStart + s * kAxis);
  return polylines({line});
}

TEST(TubeMesh, StraightLineIsAnUntwistedCylinder) {
  TubeOptions o;
  o.radius = 0.75;
  o.sides = 12;
  const Mesh m = tubesFromPolylines(straightLine(), o);
  const std::size_t segments = kStations.size() - 1;
  EXPECT_EQ(m.source, "lines.trx");
  EXPECT_TRUE(m.polylines.empty());
  ASSERT_EQ(m.positions.size(), kStations.size() * 12);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  EXPECT_EQ(m.triangles.size(), 2 * 12 * segments);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const glm::dvec3 p(m.positions[i]);
    EXPECT_NEAR(fromAxis(p, kStart, kAxis), o.radius, 2e-5) << "vertex " << i;
    EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-6f);
    // Vertex k of every ring points the same way: no twist along a straight line.
    const std::size_t ring = i / 12, k = i % 12;
    const glm::dvec3 radial = p - glm::dvec3(kStart + kStations[ring] * kAxis);
    const glm::dvec3 first = glm::dvec3(m.positions[k]) - kStart;
    EXPECT_LT(glm::length(radial - first), 2e-5) << "ring " << ring << " vertex " << k;
    EXPECT_LT(glm::length(glm::dvec3(m.normals[i]) - radial / o.radius), 1e-4);
  }
  expectOutwardWinding(m);
  EXPECT_EQ(edgeDefects(m), 2u * 12u);  // the two open ends
  const double length = kStations.back();
  const double polygon = 12 * 2 * o.radius * std::sin(std::numbers::pi / 12) * length;
  EXPECT_NEAR(surfaceArea(m), polygon, 1e-5 * polygon);
  const double cylinder = 2 * std::numbers::pi * o.radius * length;
  EXPECT_NEAR(surfaceArea(m), cylinder, 0.012 * cylinder);  // sin(pi/12)/(pi/12) = 0.9886
}

TEST(TubeMesh, CapsCloseTheTube) {
  TubeOptions o;
  o.radius = 0.5;
  o.sides = 7;
  o.caps = true;
  const Mesh m = tubesFromPolylines(straightLine(), o);
  const std::size_t segments = kStations.size() - 1;
  EXPECT_EQ(m.triangles.size(), 2 * 7 * segments + 2 * 7);
  EXPECT_EQ(m.positions.size(), kStations.size() * 7 + 2 * 8);
  EXPECT_EQ(edgeDefects(m, /*weld=*/true), 0u) << "not closed, or not consistently wound";
  expectOutwardWinding(m);
  const double prism =
      0.5 * 7 * o.radius * o.radius * std::sin(2 * std::numbers::pi / 7) * kStations.back();
  EXPECT_NEAR(signedVolume(m), prism, 1e-4 * prism);
  const std::size_t startCentre = kStations.size() * 7;
  EXPECT_LT(glm::length(glm::dvec3(m.normals[startCentre]) + kAxis), 1e-6);
  EXPECT_LT(glm::length(glm::dvec3(m.normals[startCentre + 8]) - kAxis), 1e-6);
}

std::vector<glm::vec3> helix(int points, double turns, double a, double c) {
  std::vector<glm::vec3> line;
  for (int i = 0; i < points; ++i) {
    const double t = 2 * std::numbers::pi * turns * i / (points - 1);
    line.emplace_back(a * std::cos(t), a * std::sin(t), c * t);
  }
  return line;
}

TEST(TubeMesh, HelixFramesDoNotFlip) {
  TubeOptions o;
  o.radius = 0.2;
  o.sides = 8;
  const std::vector<glm::vec3> line = helix(400, 3.0, 5.0, 1.0);
  const Mesh m = tubesFromPolylines(polylines({line}), o);
  ASSERT_EQ(m.positions.size(), line.size() * 8);
  expectOutwardWinding(m);
  EXPECT_EQ(edgeDefects(m), 2u * 8u);
  for (std::size_t j = 0; j + 1 < line.size(); ++j) {
    // Ring j's vertex 0 direction against ring j+1's: turned no more than the curve turned.
    const glm::dvec3 r0 = glm::normalize(glm::dvec3(m.positions[j * 8]) - glm::dvec3(line[j]));
    const glm::dvec3 r1 =
        glm::normalize(glm::dvec3(m.positions[(j + 1) * 8]) - glm::dvec3(line[j + 1]));
    const double turn = std::acos(std::clamp(glm::dot(r0, r1), -1.0, 1.0));
    EXPECT_LT(turn, 0.05) << "ring " << j;  // the helix turns 0.046 rad per segment
    for (std::size_t k = 0; k < 8; ++k)
      EXPECT_NEAR(glm::length(glm::dvec3(m.positions[j * 8 + k]) - glm::dvec3(line[j])), o.radius,
                  1e-5);
  }
}

TEST(TubeMesh, SharpTurnsStayFinite) {
  TubeOptions o;
  o.radius = 0.3;
  o.sides = 5;
  o.caps = true;
  const Mesh m = tubesFromPolylines(
      polylines({{{0, 0, 0}, {4, 0, 0}, {0, 0, 0}, {0, 0, 4}},    // 180 then 90 degrees
                 {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}),  // a zig-zag of right angles
      o);
  EXPECT_EQ(m.triangles.size(), 2 * (2 * 5 * 3 + 2 * 5));
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    for (int a = 0; a < 3; ++a) ASSERT_TRUE(std::isfinite(m.positions[i][a])) << i;
    EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-5f) << i;
  }
  for (const auto& t : m.triangles)
    for (std::uint32_t v : t) ASSERT_LT(v, m.positions.size());
}

TEST(TubeMesh, RepeatedPointsAreDropped) {
  TubeOptions o;
  o.sides = 6;
  const Mesh clean = tubesFromPolylines(polylines({{{0, 0, 0}, {1, 1, 0}, {2, 1, 3}}}), o);
  const Mesh repeated = tubesFromPolylines(
      polylines({{{0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {1, 1, 0}, {1, 1, 0.0001f}, {2, 1, 3}}}), o);
  EXPECT_EQ(repeated.positions, clean.positions);
  EXPECT_EQ(repeated.triangles, clean.triangles);
}

TEST(TubeMesh, DegeneratePolylines) {
  TubeOptions o;
  o.sides = 4;
  // Single points and polylines of one repeated point are skipped; the others are kept.
  const Mesh m = tubesFromPolylines(
      polylines({{{1, 2, 3}}, {}, {{5, 5, 5}, {5, 5, 5}}, {{0, 0, 0}, {0, 0, 1}}}), o);
  EXPECT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 8u);
  EXPECT_EQ(errorMessageOf([&] {
              tubesFromPolylines(polylines({{{1, 2, 3}}, {{4, 4, 4}}}), o);
            }),
            "tubes from lines.trx: none of its 2 polylines has two distinct points");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(errorMessageOf([&] {
              tubesFromPolylines(polylines({{{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {nan, 0, 0}}}), o);
            }),
            "tubes from lines.trx: polyline 1 point 1 (vertex 3) has a non-finite coordinate");
  Mesh broken = polylines({{{0, 0, 0}, {1, 0, 0}}});
  broken.polylines[0].push_back(9);
  EXPECT_EQ(errorMessageOf([&] { tubesFromPolylines(broken, o); }),
            "tubes from lines.trx: polyline 0 point 2 uses vertex 9 of 2");
}

TEST(TubeMesh, BadOptions) {
  const Mesh line = straightLine();
  for (double r : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    TubeOptions o;
    o.radius = r;
    EXPECT_NE(errorMessageOf([&] {
                tubesFromPolylines(line, o);
              }).find("tube radius must be a positive finite number of mm"),
              std::string::npos)
        << r;
  }
  for (int sides : {2, 0, -3, kMaxTubeSides + 1, 1 << 30}) {
    TubeOptions o;
    o.sides = sides;
    EXPECT_EQ(errorMessageOf([&] { tubesFromPolylines(line, o); }),
              "tube sides must be in [3, 256], got " + std::to_string(sides));
  }
  TubeOptions o;
  o.sides = 3;
  EXPECT_EQ(tubesFromPolylines(line, o).triangles.size(), 2u * 3u * 4u);
}

TEST(TubeMesh, SeveralTubesIndexTheirOwnVertices) {
  TubeOptions o;
  o.sides = 5;
  o.caps = true;
  const Mesh m =
      tubesFromPolylines(polylines({{{0, 0, 0}, {0, 0, 2}}, {{5, 0, 0}, {5, 1, 0}, {5, 2, 1}}}), o);
  EXPECT_EQ(m.positions.size(), 2 * 5 + 12 + 3 * 5 + 12u);
  EXPECT_EQ(m.triangles.size(), (2 * 5 + 10) + (4 * 5 + 10u));
  EXPECT_EQ(edgeDefects(m, true), 0u);
  EXPECT_GT(signedVolume(m), 0.0);
  for (std::size_t t = 0; t < 20; ++t)
    for (std::uint32_t v : m.triangles[t]) EXPECT_LT(v, 22u);
  for (std::size_t t = 20; t < m.triangles.size(); ++t)
    for (std::uint32_t v : m.triangles[t]) EXPECT_GE(v, 22u);
}

}  // namespace
}  // namespace easel::test
