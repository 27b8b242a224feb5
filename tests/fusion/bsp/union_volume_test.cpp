// The union-volume oracle against closed forms: single boxes of any matrix, overlapping,
// nested, identical, touching and disjoint boxes, and random axis-aligned scenes measured
// independently by coordinate compression.
#include "fusion/bsp/union_volume.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tests/fusion/bsp/bsp_test_util.h"

namespace easel::fusion {
namespace {

using testing::aabb;
using testing::boxWith;

double unionOf(std::initializer_list<OrientedBox> boxes) {
  const std::vector<OrientedBox> v(boxes);
  return unionVolume(v);
}

TEST(BspUnionVolume, EmptySceneIsZero) { EXPECT_EQ(unionVolume({}), 0.0); }

TEST(BspUnionVolume, SingleAxisAlignedBox) {
  EXPECT_NEAR(unionOf({aabb({1, 2, 3}, {4, 6, 8})}), 60.0, 1e-12);
}

TEST(BspUnionVolume, SingleRotatedShearedReflectedBox) {
  glm::dmat4 m = glm::rotate(glm::dmat4(1.0), 2.0, glm::dvec3(0.3, -1, 2));
  m = glm::scale(m, glm::dvec3(0.5, 1.25, 3.0));
  m[1] += 0.5 * m[0];
  m[2] -= 0.25 * m[1];
  m[3] = glm::dvec4(100, -40, 3, 1);
  for (bool reflect : {false, true}) {
    glm::dmat4 mm = m;
    if (reflect) mm[2] = -mm[2];
    const double expected = std::abs(glm::determinant(glm::dmat3(mm))) * 10 * 4 * 3;
    EXPECT_NEAR(unionOf({boxWith(mm, {-0.5, -0.5, -0.5}, {9.5, 3.5, 2.5})}), expected,
                1e-12 * expected);
  }
}

TEST(BspUnionVolume, TwoOverlappingAxisAlignedBoxes) {
  // 2*2*2 + 3*3*3 - overlap [1,2]^3 = 8 + 27 - 1.
  EXPECT_NEAR(unionOf({aabb({0, 0, 0}, {2, 2, 2}), aabb({1, 1, 1}, {4, 4, 4})}), 34.0, 1e-12);
  // Overlap along one axis only in part: [0,4]x[0,2]x[0,1] and [3,5]x[1,3]x[0,1]
  // -> 8 + 4 - 1*1*1.
  EXPECT_NEAR(unionOf({aabb({0, 0, 0}, {4, 2, 1}), aabb({3, 1, 0}, {5, 3, 1})}), 11.0, 1e-12);
}

TEST(BspUnionVolume, NestedIdenticalTouchingDisjoint) {
  const OrientedBox big = aabb({0, 0, 0}, {4, 4, 4});
  EXPECT_NEAR(unionOf({big, aabb({1, 1, 1}, {2, 3, 4})}), 64.0, 1e-12);   // nested, a shared face
  EXPECT_NEAR(unionOf({big, big, big}), 64.0, 1e-12);                       // identical
  EXPECT_NEAR(unionOf({big, aabb({4, 0, 0}, {5, 4, 4})}), 80.0, 1e-12);    // touching
  EXPECT_NEAR(unionOf({big, aabb({4, 4, 4}, {5, 5, 5})}), 65.0, 1e-12);    // touching at a corner
  EXPECT_NEAR(unionOf({big, aabb({10, 0, 0}, {11, 1, 1})}), 65.0, 1e-12);  // disjoint
}

TEST(BspUnionVolume, RotatedCopiesOfOneBoxCountOnce) {
  // The same box written three ways: matrix, reflected axis, and translated index range.
  const glm::dmat4 m = glm::rotate(glm::dmat4(1.0), 0.9, glm::dvec3(1, 1, 1));
  glm::dmat4 reflected = m;
  reflected[0] = -reflected[0];
  glm::dmat4 shifted = m;
  shifted[3] += 2.0 * m[1];
  const OrientedBox a = boxWith(m, {0, 0, 0}, {3, 4, 5});
  const OrientedBox b = boxWith(reflected, {-3, 0, 0}, {0, 4, 5});
  const OrientedBox c = boxWith(shifted, {0, -2, 0}, {3, 2, 5});
  EXPECT_NEAR(unionOf({a, b, c}), 60.0, 1e-11);
}

TEST(BspUnionVolume, RotatedBoxInsideAxisAlignedBox) {
  // A cube of side 1 rotated 45 degrees about z, centred in a 4-cube: the union is the 4-cube;
  // half inside, poking out, it adds its outside part.
  const glm::dmat4 r = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(2, 2, 2)),
                                   glm::radians(45.0), glm::dvec3(0, 0, 1));
  const OrientedBox cube = boxWith(r, glm::dvec3(-0.5), glm::dvec3(0.5));
  EXPECT_NEAR(unionOf({aabb({0, 0, 0}, {4, 4, 4}), cube}), 64.0, 1e-12);
  // Cut at x = 2 (through its centre): the half outside adds 1/2.
  EXPECT_NEAR(unionOf({aabb({0, 0, 0}, {2, 4, 4}), cube}), 32.5, 1e-12);
}

// Exact union of axis-aligned boxes on a compressed grid: every cell between consecutive
// distinct coordinates is either inside some box or not.
double compressedGridUnion(const std::vector<OrientedBox>& boxes) {
  std::set<double> axes[3];
  for (const auto& b : boxes) {
    for (int a = 0; a < 3; ++a) {
      axes[a].insert(b.lo[a]);
      axes[a].insert(b.hi[a]);
    }
  }
  const std::vector<double> x(axes[0].begin(), axes[0].end()), y(axes[1].begin(), axes[1].end()),
      z(axes[2].begin(), axes[2].end());
  double v = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    for (std::size_t j = 0; j + 1 < y.size(); ++j)
      for (std::size_t k = 0; k + 1 < z.size(); ++k) {
        const glm::dvec3 c{0.5 * (x[i] + x[i + 1]), 0.5 * (y[j] + y[j + 1]),
                           0.5 * (z[k] + z[k + 1])};
        const bool in = std::any_of(boxes.begin(), boxes.end(), [&](const OrientedBox& b) {
          return glm::all(glm::greaterThan(c, b.lo)) && glm::all(glm::lessThan(c, b.hi));
        });
        if (in) v += (x[i + 1] - x[i]) * (y[j + 1] - y[j]) * (z[k + 1] - z[k]);
      }
  return v;
}

TEST(BspUnionVolume, RandomIntegerAxisAlignedScenesMatchCompressedGrid) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> coord(0, 8), len(1, 5), count(1, 9);
  for (int s = 0; s < 200; ++s) {
    std::vector<OrientedBox> boxes(count(rng));
    for (auto& b : boxes) {
      for (int a = 0; a < 3; ++a) {
        b.lo[a] = coord(rng);
        b.hi[a] = b.lo[a] + len(rng);
      }
    }
    const double expected = compressedGridUnion(boxes);
    EXPECT_NEAR(unionVolume(boxes), expected, 1e-12 * expected) << "seed " << s;
  }
}

}  // namespace
}  // namespace easel::fusion
