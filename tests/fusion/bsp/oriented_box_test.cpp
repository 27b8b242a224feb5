// OrientedBox: corners in the documented order, outward unit face planes (reflections too),
// containment.
#include "fusion/bsp/oriented_box.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tests/fusion/bsp/bsp_test_util.h"

namespace easel::fusion {
namespace {

using testing::boxWith;

glm::dmat4 obliqueMatrix() {
  glm::dmat4 m = glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(1, 2, 3));
  m = glm::scale(m, glm::dvec3(0.8, 1.5, 2.5));
  m[1] += 0.3 * m[0];  // shear
  m[3] = glm::dvec4(10, -4, 7, 1);
  return m;
}

TEST(BspOrientedBox, CornersFollowTheBitOrderOfTheIndexAxes) {
  const OrientedBox b = testing::aabb({1, 2, 3}, {4, 6, 8});
  const auto c = b.corners();
  EXPECT_EQ(c[0], glm::dvec3(1, 2, 3));
  EXPECT_EQ(c[1], glm::dvec3(4, 2, 3));
  EXPECT_EQ(c[2], glm::dvec3(1, 6, 3));
  EXPECT_EQ(c[4], glm::dvec3(1, 2, 8));
  EXPECT_EQ(c[7], glm::dvec3(4, 6, 8));
}

TEST(BspOrientedBox, AxisAlignedPlanesAreExact) {
  const auto p = testing::aabb({1, 2, 3}, {4, 6, 8}).planes();
  EXPECT_EQ(p[0].normal, glm::dvec3(-1, 0, 0));
  EXPECT_EQ(p[0].offset, -1.0);
  EXPECT_EQ(p[1].normal, glm::dvec3(1, 0, 0));
  EXPECT_EQ(p[1].offset, 4.0);
  EXPECT_EQ(p[5].normal, glm::dvec3(0, 0, 1));
  EXPECT_EQ(p[5].offset, 8.0);
}

// Every corner lies on three planes and behind the other three; the centre is behind all six.
void expectOutwardPlanes(const OrientedBox& b) {
  const auto planes = b.planes();
  const auto corners = b.corners();
  const glm::dvec3 centre = glm::dvec3(b.indexToWorld * glm::dvec4(0.5 * (b.lo + b.hi), 1.0));
  for (int f = 0; f < 6; ++f) {
    EXPECT_NEAR(glm::length(planes[f].normal), 1.0, 1e-15);
    EXPECT_LT(planes[f].signedDistance(centre), -0.1) << f;
    const int axis = f / 2;
    const bool hiFace = f % 2 == 1;
    for (int c = 0; c < 8; ++c) {
      const bool onFace = bool(c & (1 << axis)) == hiFace;
      const double d = planes[f].signedDistance(corners[c]);
      if (onFace) {
        EXPECT_NEAR(d, 0.0, 1e-12) << f << " " << c;
      } else {
        EXPECT_LT(d, -0.1) << f << " " << c;
      }
    }
  }
}

TEST(BspOrientedBox, ObliqueShearedPlanesPointOutwards) {
  expectOutwardPlanes(boxWith(obliqueMatrix(), {-0.5, -0.5, -0.5}, {9.5, 4.5, 2.5}));
}

TEST(BspOrientedBox, ReflectingMatrixPlanesStillPointOutwards) {
  glm::dmat4 m = obliqueMatrix();
  m[1] = -m[1];
  ASSERT_LT(glm::determinant(glm::dmat3(m)), 0.0);
  expectOutwardPlanes(boxWith(m, {-0.5, -0.5, -0.5}, {9.5, 4.5, 2.5}));
}

TEST(BspOrientedBox, ContainsMatchesTheIndexRange) {
  const glm::dmat4 m = obliqueMatrix();
  const OrientedBox b = boxWith(m, {0, 0, 0}, {2, 3, 4});
  auto world = [&](glm::dvec3 i) { return glm::dvec3(m * glm::dvec4(i, 1.0)); };
  EXPECT_TRUE(b.contains(world({1, 1, 1})));
  EXPECT_TRUE(b.contains(world({1.999, 2.999, 3.999})));
  EXPECT_FALSE(b.contains(world({2.001, 1, 1})));
  EXPECT_FALSE(b.contains(world({1, -0.001, 1})));
}

}  // namespace
}  // namespace easel::fusion
