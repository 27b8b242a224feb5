// rotationMinimisingFrames: perpendicular unit frames; on a helix the frame turns against the
// Frenet frame at the torsion's rate (the defining property of a rotation-minimising frame),
// with no flips; straight runs do not turn it; vertexNormals of simple meshes.
#include "data/geometry/curve_frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "data/error.h"
#include "data/geometry/vertex_normals.h"

namespace easel::test {
namespace {

TEST(CurveFrames, HelixTurnsAtTheTorsionRate) {
  const double a = 5.0, c = 1.0, turns = 2.0;
  const int n = 2001;
  std::vector<glm::dvec3> points;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * turns * i / (n - 1);
    points.emplace_back(a * std::cos(t), a * std::sin(t), c * t);
  }
  const std::vector<CurveFrame> frames = rotationMinimisingFrames(points);
  ASSERT_EQ(frames.size(), points.size());
  const double speed = std::sqrt(a * a + c * c);  // ds/dt
  const double torsion = c / (a * a + c * c);
  double previous = 0.0, unwrapped = 0.0;
  for (int i = 0; i < n; ++i) {
    const CurveFrame& f = frames[std::size_t(i)];
    EXPECT_NEAR(glm::length(f.tangent), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(f.normal), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(f.tangent, f.normal), 0.0, 1e-12);
    if (i > 0) {
      const double turn =
          std::acos(std::clamp(glm::dot(f.normal, frames[std::size_t(i - 1)].normal), -1.0, 1.0));
      const double bend =
          std::acos(std::clamp(glm::dot(f.tangent, frames[std::size_t(i - 1)].tangent), -1.0, 1.0));
      EXPECT_LE(turn, bend + 1e-9) << "point " << i;
    }
    // Angle of the frame's normal in the Frenet frame (N points to the axis).
    const double t = 2 * std::numbers::pi * turns * i / (n - 1);
    const glm::dvec3 frenetN(-std::cos(t), -std::sin(t), 0.0);
    const glm::dvec3 frenetB =
        glm::cross(glm::normalize(glm::dvec3(-a * std::sin(t), a * std::cos(t), c)), frenetN);
    const double angle = std::atan2(glm::dot(f.normal, frenetB), glm::dot(f.normal, frenetN));
    if (i > 0) {
      double step = angle - previous;
      step -= 2 * std::numbers::pi * std::round(step / (2 * std::numbers::pi));
      unwrapped += step;
    }
    previous = angle;
  }
  const double length = speed * 2 * std::numbers::pi * turns;
  EXPECT_NEAR(std::abs(unwrapped), torsion * length, 0.01 * torsion * length);
}

TEST(CurveFrames, StraightRunsDoNotTurn) {
  const std::vector<CurveFrame> f =
      rotationMinimisingFrames({{0, 0, 0}, {0, 0, 1}, {0, 0, 3}, {0, 2, 3}, {0, 2, 4}, {0, 2, 9}});
  EXPECT_EQ(f[0].normal, f[1].normal);
  EXPECT_LT(glm::length(f[4].normal - f[5].normal), 1e-12);
  for (const CurveFrame& frame : f) EXPECT_NEAR(glm::dot(frame.normal, frame.tangent), 0.0, 1e-12);
}

TEST(CurveFrames, ReversalAndRefusals) {
  const std::vector<CurveFrame> f = rotationMinimisingFrames({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}});
  EXPECT_EQ(f[1].tangent, glm::dvec3(1, 0, 0));  // the incoming direction at a reversal
  EXPECT_EQ(f[2].tangent, glm::dvec3(-1, 0, 0));
  for (const CurveFrame& frame : f) {
    EXPECT_NEAR(glm::length(frame.normal), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(frame.normal, frame.tangent), 0.0, 1e-12);
  }
  EXPECT_THROW(rotationMinimisingFrames({{0, 0, 0}}), Error);
  EXPECT_THROW(rotationMinimisingFrames({{0, 0, 0}, {0, 0, 0}}), Error);
}

TEST(CurveFrames, VertexNormals) {
  Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 5}, {9, 9, 9}};
  m.triangles = {{0, 1, 2}, {0, 3, 1}};
  const std::vector<glm::vec3> n = vertexNormals(m);
  ASSERT_EQ(n.size(), 5u);
  EXPECT_EQ(n[2], glm::vec3(0, 0, 1));
  EXPECT_EQ(n[3], glm::vec3(0, 1, 0));
  // Vertex 0: area 1 facing +z and area 5 facing +y.
  EXPECT_LT(glm::length(n[0] - glm::normalize(glm::vec3(0, 5, 1))), 1e-6f);
  EXPECT_EQ(n[4], glm::vec3(0.0f));
}

}  // namespace
}  // namespace easel::test
