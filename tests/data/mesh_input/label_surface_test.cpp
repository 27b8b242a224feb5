// labelSurface on label volumes built in memory: a voxelised sphere (closed, outward, radius and
// volume), boxes under anisotropic, rotated and left-handed frames (bounds in index and world
// space), several labels, smoothing and decimation, and the refusals.
#include "data/io/label_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <numbers>

#include "data/error.h"
#include "tests/support/error_message.h"
#include "tests/support/mesh_checks.h"

namespace easel::test {
namespace {

// Voxels within `radius` of `centre` (index space) hold `label`.
Volume sphereLabels(int size, glm::dvec3 centre, double radius, int label = 1) {
  Volume v({size, size, size}, VoxelType::U8);
  for (int k = 0; k < size; ++k)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i)
        if (glm::length(glm::dvec3(i, j, k) - centre) <= radius) v.setStored(i, j, k, label);
  v.source = "sphere";
  return v;
}

void fillBox(Volume& v, std::array<int, 3> lo, std::array<int, 3> hi, int label) {
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) v.setStored(i, j, k, label);
}

TEST(LabelSurface, VoxelisedSphere) {
  const double r = 10.0;
  const glm::dvec3 c(16.0, 16.0, 16.0);
  const Volume labels = sphereLabels(33, c, r);
  const Mesh m = labelSurface(labels, {1});
  EXPECT_EQ(m.source, "sphere");
  EXPECT_TRUE(m.polylines.empty());
  ASSERT_GT(m.triangles.size(), 1000u);
  EXPECT_EQ(edgeDefects(m), 0u) << "not closed, or not consistently wound";
  for (const glm::vec3& p : m.positions) EXPECT_NEAR(glm::length(glm::dvec3(p) - c), r, 1.0);
  const double expected = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(signedVolume(m), expected, 0.03 * expected);  // positive: wound outward
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(glm::dvec3(m.normals[i]), glm::normalize(glm::dvec3(m.positions[i]) - c)),
              0.5)
        << "normal " << i << " does not point outward";
  }
}

TEST(LabelSurface, SphereSmoothedAndDecimated) {
  const double r = 10.0;
  const glm::dvec3 c(16.0, 16.0, 16.0);
  const Volume labels = sphereLabels(33, c, r);
  const double expected = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const Mesh plain = labelSurface(labels, {1});

  LabelSurfaceOptions smooth;
  smooth.smoothingIterations = 20;
  const Mesh s = labelSurface(labels, {1}, smooth);
  EXPECT_EQ(s.triangles.size(), plain.triangles.size());
  EXPECT_EQ(edgeDefects(s), 0u);
  EXPECT_NEAR(signedVolume(s), expected, 0.05 * expected);
  double plainError = 0.0, smoothError = 0.0;
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    plainError += std::abs(glm::length(glm::dvec3(plain.positions[i]) - c) - r);
    smoothError += std::abs(glm::length(glm::dvec3(s.positions[i]) - c) - r);
  }
  EXPECT_LT(smoothError, 0.8 * plainError) << "smoothing brought vertices no nearer the sphere";

  LabelSurfaceOptions decimate;
  decimate.decimation = 0.5;
  const Mesh d = labelSurface(labels, {1}, decimate);
  EXPECT_LT(d.triangles.size(), 0.6 * double(plain.triangles.size()));
  EXPECT_GT(d.triangles.size(), 0.4 * double(plain.triangles.size()));
  EXPECT_NEAR(signedVolume(d), expected, 0.05 * expected);
  EXPECT_EQ(d.normals.size(), d.positions.size());
}

glm::dmat4 obliqueFrame(bool leftHanded) {
  glm::dmat4 m = glm::rotate(glm::dmat4(1.0), 0.5, glm::normalize(glm::dvec3(1, 2, 3)));
  m = glm::translate(glm::dmat4(1.0), glm::dvec3(-40, 12.5, 300)) * m;
  m = m * glm::scale(glm::dmat4(1.0), glm::dvec3(0.7, 1.3, leftHanded ? -2.5 : 2.5));
  return m;
}

TEST(LabelSurface, BoxUnderObliqueAnisotropicFrames) {
  for (bool leftHanded : {false, true}) {
    SCOPED_TRACE(leftHanded ? "left-handed" : "right-handed");
    Volume labels({12, 14, 9}, VoxelType::I16);
    fillBox(labels, {2, 3, 1}, {5, 8, 2}, 7);
    labels.voxelToWorld = obliqueFrame(leftHanded);
    const Mesh m = labelSurface(labels, {7});
    EXPECT_EQ(edgeDefects(m), 0u);
    // The box's faces lie halfway between its voxels and the background: index bounds exact.
    const glm::dmat4 toIndex = glm::inverse(labels.voxelToWorld);
    glm::dvec3 lo(1e9), hi(-1e9);
    for (const glm::vec3& p : m.positions) {
      const glm::dvec3 q(toIndex * glm::dvec4(glm::dvec3(p), 1.0));
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
    EXPECT_NEAR(lo.x, 1.5, 1e-4);
    EXPECT_NEAR(lo.y, 2.5, 1e-4);
    EXPECT_NEAR(lo.z, 0.5, 1e-4);
    EXPECT_NEAR(hi.x, 5.5, 1e-4);
    EXPECT_NEAR(hi.y, 8.5, 1e-4);
    EXPECT_NEAR(hi.z, 2.5, 1e-4);
    // In world mm: the extent along each grid axis is voxels x spacing, and every vertex is
    // inside the world box of the label's voxels.
    const glm::dvec3 spacing = labels.spacing();
    const glm::dvec3 counts(4, 6, 2);
    const glm::dvec3 origin(labels.voxelToWorld * glm::dvec4(0, 0, 0, 1));
    for (int a = 0; a < 3; ++a) {
      const glm::dvec3 axis = glm::normalize(glm::dvec3(labels.voxelToWorld[a]));
      double from = 1e9, to = -1e9;
      for (const glm::vec3& p : m.positions) {
        const double t = glm::dot(glm::dvec3(p) - origin, axis);
        from = std::min(from, t);
        to = std::max(to, t);
      }
      EXPECT_NEAR(to - from, counts[a] * spacing[a], 1e-3) << "axis " << a;
    }
    Volume box({4, 6, 2}, VoxelType::U8);
    box.voxelToWorld = labels.voxelToWorld * glm::translate(glm::dmat4(1.0), glm::dvec3(2, 3, 1));
    const Bounds b = box.worldBounds();
    for (const glm::vec3& p : m.positions)
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(p[a], b.min[a] - 1e-3);
        EXPECT_LE(p[a], b.max[a] + 1e-3);
      }
    EXPECT_GT(signedVolume(m), 0.0) << "wound inward";
  }
}

TEST(LabelSurface, RegionsTouchingTheGridAreClosed) {
  Volume labels({5, 4, 3}, VoxelType::F32);
  fillBox(labels, {0, 0, 0}, {4, 3, 2}, 3);  // the whole grid
  const Mesh m = labelSurface(labels, {3});
  EXPECT_EQ(edgeDefects(m), 0u);
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const glm::vec3& p : m.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  EXPECT_EQ(lo, glm::vec3(-0.5f));
  EXPECT_EQ(hi, glm::vec3(4.5f, 3.5f, 2.5f));
}

TEST(LabelSurface, SeveralLabels) {
  Volume labels({16, 10, 10}, VoxelType::U16);
  fillBox(labels, {2, 2, 2}, {6, 7, 7}, 1);
  fillBox(labels, {7, 2, 2}, {11, 7, 7}, 2);   // touches label 1
  fillBox(labels, {13, 2, 2}, {14, 3, 3}, 5);  // not asked for
  const Mesh one = labelSurface(labels, {1});
  const Mesh two = labelSurface(labels, {2});
  const Mesh both = labelSurface(labels, {2, 1, 2});  // order and repeats do not matter
  EXPECT_EQ(both.triangles.size(), one.triangles.size() + two.triangles.size());
  EXPECT_EQ(both.positions.size(), one.positions.size() + two.positions.size());
  EXPECT_EQ(edgeDefects(both), 0u);
  EXPECT_NEAR(signedVolume(both), signedVolume(one) + signedVolume(two), 1e-3);
  for (const glm::vec3& p : both.positions) EXPECT_LT(p.x, 12.0f) << "label 5 was meshed";
}

TEST(LabelSurface, Refusals) {
  Volume labels({6, 6, 6}, VoxelType::U8);
  fillBox(labels, {1, 1, 1}, {2, 2, 2}, 1);
  fillBox(labels, {4, 4, 4}, {4, 4, 4}, 3);
  labels.source = "mask.nii.gz";
  EXPECT_EQ(inputErrorMessageOf([&] { labelSurface(labels, {2}); }),
            "mask.nii.gz: label 2 is not in the volume (it holds 0, 1, 3)");
  EXPECT_EQ(inputErrorMessageOf([&] {
              labelSurface(labels, {1, 4, 9});
            }),
            "mask.nii.gz: labels 4, 9 are not in the volume (it holds 0, 1, 3)");
  EXPECT_EQ(inputErrorMessageOf([&] { labelSurface(labels, {}); }),
            "mask.nii.gz: no labels requested for a surface");

  Volume fractional({4, 4, 4}, VoxelType::F32);
  fractional.setStored(1, 2, 3, 0.5);
  EXPECT_EQ(inputErrorMessageOf([&] { labelSurface(fractional, {1}); }),
            "label volume: voxel (1, 2, 3) holds 0.5; a label volume holds whole numbers in "
            "int range");
  Volume scaled({4, 4, 4}, VoxelType::U8);
  scaled.setStored(0, 0, 0, 1);
  scaled.rescaleSlope = 0.5;  // physical values are what is checked
  EXPECT_NE(inputErrorMessageOf([&] { labelSurface(scaled, {1}); }).find("whole numbers"),
            std::string::npos);
  Volume nan({4, 4, 4}, VoxelType::F32);
  nan.setStored(3, 3, 3, std::nan(""));
  EXPECT_NE(inputErrorMessageOf([&] { labelSurface(nan, {0}); }).find("voxel (3, 3, 3)"),
            std::string::npos);
  Volume pair({4, 4, 4}, VoxelType::U8, 2);
  EXPECT_EQ(inputErrorMessageOf([&] { labelSurface(pair, {0}); }),
            "label volume: has 2 channels; a label volume has one");

  LabelSurfaceOptions bad;
  bad.smoothingIterations = -1;
  EXPECT_EQ(errorMessageOf([&] { labelSurface(labels, {1}, bad); }),
            "label surface smoothing iterations must be in [0, 1000], got -1");
  bad = {};
  bad.smoothingPassBand = 0.0;
  EXPECT_NE(errorMessageOf([&] { labelSurface(labels, {1}, bad); }).find("pass band"),
            std::string::npos);
  bad = {};
  bad.decimation = 1.0;
  EXPECT_NE(errorMessageOf([&] { labelSurface(labels, {1}, bad); }).find("decimation"),
            std::string::npos);
  bad.decimation = std::nan("");
  EXPECT_NE(errorMessageOf([&] { labelSurface(labels, {1}, bad); }).find("decimation"),
            std::string::npos);
}

}  // namespace
}  // namespace easel::test
