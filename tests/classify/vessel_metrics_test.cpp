// Vessel visibility and lumen metrics against analytic opacity fields: cylinders with a smooth
// edge at a known radius (the apparent diameter), half-hidden centrelines, saturated rays,
// oblique branches, segment centrelines, and lumen masks with their near band (brute force).
#include "classify/vessel_metrics.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <string>
#include <vector>

#include "data/error.h"
#include "tests/support/error_message.h"

namespace easel {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double distanceToLine(glm::dvec3 p, glm::dvec3 origin, glm::dvec3 unitAxis) {
  const glm::dvec3 v = p - origin;
  return glm::length(v - glm::dot(v, unitAxis) * unitAxis);
}

// Opacity 1 on the axis falling smoothly to 0 across [edge - 0.5, edge + 0.5] mm: exactly 0.5 at
// `edge`, so the apparent lumen at threshold 0.5 has diameter 2 * edge.
OpacityAt cylinder(glm::dvec3 origin, glm::dvec3 axis, double edge) {
  const glm::dvec3 a = glm::normalize(axis);
  return [=](glm::dvec3 p) {
    return 1.0 - smoothstep(edge - 0.5, edge + 0.5, distanceToLine(p, origin, a));
  };
}

CentrelineBranch straightBranch(const std::string& name, glm::dvec3 origin, glm::dvec3 axis,
                                double radius, int points, double spacing = 0.7) {
  CentrelineBranch b;
  b.name = name;
  b.trueRadius = radius;
  const glm::dvec3 a = glm::normalize(axis);
  for (int i = 0; i < points; ++i) {
    b.points.push_back(origin + a * (spacing * i));
    b.tangents.push_back(axis * 3.0);  // any length: normalised by the measurement
  }
  return b;
}

TEST(VesselMetrics, ApparentDiameterOfASmoothCylinder) {
  const glm::dvec3 origin(10.0, -4.0, 30.0);
  for (const glm::dvec3 axis : {glm::dvec3(0, 0, 1), glm::dvec3(1, 2, 3), glm::dvec3(-1, 0.3, 0)}) {
    SCOPED_TRACE(axis.x + axis.y * 10 + axis.z * 100);
    const auto m = measureBranches({straightBranch("b", origin, axis, 2.0, 20)},
                                   cylinder(origin, axis, 1.5), 0.5);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].name, "b");
    EXPECT_EQ(m[0].points, 20);
    EXPECT_EQ(m[0].visible, 20);
    EXPECT_DOUBLE_EQ(m[0].visibleFraction, 1.0);
    EXPECT_EQ(m[0].measured, 20);
    EXPECT_EQ(m[0].rays, 20 * 16);
    EXPECT_EQ(m[0].saturatedRays, 0);
    EXPECT_DOUBLE_EQ(m[0].trueDiameter, 4.0);
    EXPECT_NEAR(m[0].apparentDiameter, 3.0, 0.02);
    EXPECT_NEAR(m[0].diameterRatio, 0.75, 0.005);
  }
}

TEST(VesselMetrics, EstimatedTangentsAndOtherThresholds) {
  const glm::dvec3 origin(0.0), axis(0.2, -1.0, 0.5);
  CentrelineBranch b = straightBranch("t", origin, axis, 1.0, 12);
  b.tangents.clear();
  const OpacityAt op = cylinder(origin, axis, 2.0);
  // Where the profile crosses 0.25, by bisection on the profile itself (about 2.17 mm).
  double lo = 1.5, hi = 2.5;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (1.0 - smoothstep(1.5, 2.5, mid) >= 0.25 ? lo : hi) = mid;
  }
  const auto m = measureBranches({b}, op, 0.25);
  EXPECT_EQ(m[0].measured, 12);
  EXPECT_NEAR(m[0].apparentDiameter, 2.0 * lo, 0.02);
  EXPECT_NEAR(m[0].diameterRatio, lo, 0.01);
}

TEST(VesselMetrics, HalfTheCentrelineHidden) {
  const glm::dvec3 origin(0.0), axis(1, 1, 0);
  const glm::dvec3 a = glm::normalize(axis);
  const OpacityAt full = cylinder(origin, axis, 1.2);
  // Hidden beyond the middle of the 30 points (at 0.7 mm spacing: 10.15 mm along the axis).
  const OpacityAt half = [&](glm::dvec3 p) {
    return glm::dot(p - origin, a) < 10.15 ? full(p) : 0.0;
  };
  const auto m = measureBranches({straightBranch("half", origin, axis, 1.0, 30)}, half, 0.5);
  EXPECT_EQ(m[0].visible, 15);
  EXPECT_DOUBLE_EQ(m[0].visibleFraction, 0.5);
  EXPECT_EQ(m[0].measured, 15);
  EXPECT_NEAR(m[0].apparentDiameter, 2.4, 0.02);
}

TEST(VesselMetrics, SaturatedRaysAreCappedAndCounted) {
  const CentrelineBranch b = straightBranch("wide", glm::dvec3(0.0), glm::dvec3(0, 1, 0), 2.0, 5);
  const OpacityAt everywhere = [](glm::dvec3) { return 1.0; };
  auto m = measureBranches({b}, everywhere, 0.5);
  EXPECT_EQ(m[0].saturatedRays, 5 * 16);
  EXPECT_NEAR(m[0].apparentDiameter, 2.0 * (3.0 * 2.0 + 5.0), 1e-12);

  // Opaque on one side only: half of each point's rays saturate.
  const OpacityAt oneSide = [](glm::dvec3 p) {
    return p.x >= 0.0 || p.x * p.x + p.z * p.z < 1.0 ? 1.0 : 0.0;
  };
  LumenOptions o;
  o.directions = 8;
  o.capFactor = 0.0;
  o.capOffset = 4.0;
  m = measureBranches({b}, oneSide, 0.5, o);
  EXPECT_GE(m[0].saturatedRays, 5 * 3);
  EXPECT_LE(m[0].saturatedRays, 5 * 5);
  EXPECT_EQ(m[0].rays, 5 * 8);
}

TEST(VesselMetrics, NaNOpacityIsNotVisible) {
  const glm::dvec3 origin(0.0), axis(0, 0, 1);
  const OpacityAt edge = cylinder(origin, axis, 1.5);
  // NaN wherever the profile would be below 0.5: rays stop at the same radius.
  const OpacityAt nanOutside = [&](glm::dvec3 p) {
    const double v = edge(p);
    return v >= 0.5 ? v : kNaN;
  };
  const CentrelineBranch b = straightBranch("n", origin, axis, 2.0, 6);
  auto m = measureBranches({b}, nanOutside, 0.5);
  EXPECT_EQ(m[0].visible, 6);
  EXPECT_NEAR(m[0].apparentDiameter, 3.0, 0.02);

  m = measureBranches(
      {b}, [](glm::dvec3) { return kNaN; }, 0.5);
  EXPECT_EQ(m[0].visible, 0);
  EXPECT_EQ(m[0].measured, 0);
  EXPECT_DOUBLE_EQ(m[0].visibleFraction, 0.0);
  EXPECT_TRUE(std::isnan(m[0].apparentDiameter));
  EXPECT_TRUE(std::isnan(m[0].diameterRatio));
}

TEST(VesselMetrics, LocalShiftsPerBranchAndSummary) {
  // Two branches shown at different widths (as a local TF shift would), one invisible.
  const glm::dvec3 o1(0, 0, 0), o2(20, 0, 0), o3(-20, 0, 0), axis(0, 0, 1);
  const OpacityAt c1 = cylinder(o1, axis, 2.5), c2 = cylinder(o2, axis, 1.0);
  const OpacityAt field = [&](glm::dvec3 p) { return std::max(c1(p), c2(p)); };
  const std::vector<CentrelineBranch> branches = {straightBranch("wide", o1, axis, 2.0, 10),
                                                  straightBranch("thin", o2, axis, 2.0, 10),
                                                  straightBranch("gone", o3, axis, 1.0, 20)};
  const auto m = measureBranches(branches, field, 0.5);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_NEAR(m[0].diameterRatio, 1.25, 0.005);
  EXPECT_NEAR(m[1].diameterRatio, 0.5, 0.005);
  EXPECT_EQ(m[2].visible, 0);
  const VesselMetricsSummary s = summarizeBranches(m);
  EXPECT_EQ(s.branches, 3);
  EXPECT_EQ(s.points, 40);
  EXPECT_EQ(s.visible, 20);
  EXPECT_DOUBLE_EQ(s.visibleFraction, 0.5);
  EXPECT_EQ(s.measuredBranches, 2);
  EXPECT_NEAR(s.meanAbsDiameterError, (1.0 + 2.0) / 2.0, 0.02);
  EXPECT_NEAR(s.meanDiameterRatio, (1.25 + 0.5) / 2.0, 0.005);
}

TEST(VesselMetrics, ThreadCountDoesNotChangeTheResult) {
  const glm::dvec3 origin(1, 2, 3), axis(0.3, 0.4, -1);
  const std::vector<CentrelineBranch> b = {straightBranch("a", origin, axis, 1.5, 40)};
  LumenOptions one, many;
  one.threads = 1;
  many.threads = 4;
  const OpacityAt op = cylinder(origin, axis, 1.7);
  const auto m1 = measureBranches(b, op, 0.5, one);
  const auto m4 = measureBranches(b, op, 0.5, many);
  EXPECT_EQ(m1[0].apparentDiameter, m4[0].apparentDiameter);
  EXPECT_EQ(m1[0].visible, m4[0].visible);
}

TEST(VesselMetrics, EmptyInputsAndErrors) {
  const OpacityAt op = [](glm::dvec3) { return 1.0; };
  EXPECT_TRUE(measureBranches({}, op, 0.5).empty());
  const VesselMetricsSummary none = summarizeBranches({});
  EXPECT_EQ(none.points, 0);
  EXPECT_TRUE(std::isnan(none.visibleFraction));
  EXPECT_TRUE(std::isnan(none.meanDiameterRatio));

  CentrelineBranch empty;
  empty.name = "empty";
  empty.trueRadius = 1.0;
  const auto m = measureBranches({empty}, op, 0.5);
  EXPECT_EQ(m[0].points, 0);
  EXPECT_TRUE(std::isnan(m[0].visibleFraction));
  EXPECT_TRUE(std::isnan(m[0].apparentDiameter));

  const CentrelineBranch b = straightBranch("b", glm::dvec3(0.0), glm::dvec3(0, 0, 1), 1.0, 3);
  for (double t : {0.0, -0.1, 1.01, kNaN})
    EXPECT_NE(test::errorMessageOf([&] { measureBranches({b}, op, t); }).find("outside (0, 1]"),
              std::string::npos)
        << t;
  EXPECT_NO_THROW(measureBranches({b}, op, 1.0));
  for (double step : {0.0, -0.1, kNaN}) {
    LumenOptions o;
    o.step = step;
    EXPECT_NE(test::errorMessageOf([&] { measureBranches({b}, op, 0.5, o); }).find("ray step"),
              std::string::npos);
  }
  CentrelineBranch bad = b;
  bad.tangents.pop_back();
  EXPECT_NE(
      test::errorMessageOf([&] { measureBranches({bad}, op, 0.5); }).find("'b': 2 tangents for 3 points"),
      std::string::npos);
  bad = b;
  bad.trueRadius = 0.0;
  EXPECT_NE(test::errorMessageOf([&] { measureBranches({bad}, op, 0.5); }).find("true radius"),
            std::string::npos);
  EXPECT_NE(test::errorMessageOf([&] { visibilityThreshold(0.0); }).find("outside (0, 1]"), std::string::npos);
  EXPECT_DOUBLE_EQ(visibilityThreshold(0.8), 0.4);

  // An exception from the opacity function reaches the caller from any thread.
  LumenOptions threaded;
  threaded.threads = 3;
  const OpacityAt throws = [](glm::dvec3) -> double { throw Error("sampler failed"); };
  EXPECT_EQ(test::errorMessageOf([&] { measureBranches({b}, throws, 0.5, threaded); }), "sampler failed");
}

TEST(VesselMetrics, CentrelinesOfSegmentsSkipTheJoints) {
  VesselSegment s{};
  s.start = glm::dvec3(1, 2, 3);
  s.end = glm::dvec3(1, 2, 23);  // 20 mm
  s.radius = 2.0;
  VesselSegment shortOne = s;
  shortOne.end = glm::dvec3(1, 2, 6);  // 3 mm < 2 radii
  VesselSegment oblique = s;
  oblique.end = s.start + 10.0 * glm::normalize(glm::dvec3(1, -1, 2));
  oblique.radius = 1.0;
  const auto c = centrelinesOfSegments({s, shortOne, oblique}, 1.0);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].name, "segment 0");
  ASSERT_EQ(c[0].points.size(), 17u);  // 2, 3, ..., 18 mm from the start
  EXPECT_NEAR(c[0].points.front().z, 5.0, 1e-12);
  EXPECT_NEAR(c[0].points.back().z, 21.0, 1e-12);
  EXPECT_EQ(c[0].tangents.size(), 17u);
  EXPECT_NEAR(glm::length(c[0].tangents[3] - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(c[0].trueRadius, 2.0);
  EXPECT_TRUE(c[1].points.empty());
  ASSERT_EQ(c[2].points.size(), 9u);  // 1 .. 9 mm
  EXPECT_NEAR(glm::length(c[2].points.back() - s.start), 9.0, 1e-12);

  // Measured as the lumen of that capsule shown at its true size.
  const OpacityAt op = cylinder(oblique.start, oblique.end - oblique.start, oblique.radius);
  const auto m = measureBranches({c[2]}, op, 0.5);
  EXPECT_NEAR(m[0].diameterRatio, 1.0, 0.01);

  EXPECT_NE(test::errorMessageOf([&] { centrelinesOfSegments({s}, 0.0); }).find("spacing"), std::string::npos);
  EXPECT_TRUE(centrelinesOfSegments({}, 1.0).empty());
}

// ---- masks ----

Volume gridOf(std::array<int, 3> dims, glm::dvec3 spacing, const glm::dmat3& direction,
              glm::dvec3 origin) {
  Volume v(dims, VoxelType::U8);
  v.setGeometry(spacing, origin, direction);
  return v;
}

glm::dvec3 centreOf(const Volume& v, int i, int j, int k) {
  return glm::dvec3(v.voxelToWorld * glm::dvec4(i, j, k, 1.0));
}

// Voxelised cylinder along `axis` through `c` with radius r.
void fillCylinder(Volume& mask, glm::dvec3 c, glm::dvec3 axis, double r) {
  const glm::dvec3 a = glm::normalize(axis);
  const auto& d = mask.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        mask.setStored(i, j, k, distanceToLine(centreOf(mask, i, j, k), c, a) <= r ? 1.0 : 0.0);
}

TEST(VesselMetricsMask, EquivalentDiameterOfAWiderCylinder) {
  const glm::dmat3 rotated(glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(glm::dvec3(1, 1, 0))));
  struct Case {
    const char* name;
    Volume grid;
    glm::dvec3 axis;
    double tolerance;
  };
  // Axis-aligned: the count of voxel centres in a disk of 16 voxels' radius differs from its
  // area by well under 1% (sqrt(1154 / 806) = 1.1966 here). Rotated grid, oblique axis: the
  // cross-sections are no longer lattice-aligned, and the tube's ends are cut obliquely; 2%.
  std::vector<Case> cases;
  cases.push_back(
      {"axis-aligned",
       gridOf({56, 56, 6}, {0.25, 0.25, 0.6}, glm::dmat3(1.0), {-7.0 + 0.1, -7.0 + 0.07, 0.0}),
       {0, 0, 1},
       0.01});
  cases.push_back({"rotated",
                   gridOf({64, 64, 64}, {0.25, 0.25, 0.25}, rotated, {-8.0, -8.0, -8.0}),
                   {0.3, 0.2, 1.0},
                   0.02});
  for (Case& c : cases) {
    SCOPED_TRACE(c.name);
    const glm::dvec3 centre = c.grid.worldBounds().centre() + glm::dvec3(0.1, 0.07, 0.0);
    Volume mask = c.grid;
    fillCylinder(mask, centre, c.axis, 4.0);
    const glm::dvec3 a = glm::normalize(c.axis);
    const OpacityAt wider = [&](glm::dvec3 p) {
      return distanceToLine(p, centre, a) <= 4.8 ? 1.0 : 0.0;
    };
    const MaskMetrics m = measureMask(c.grid, mask, wider, 0.5, "cyl");
    EXPECT_EQ(m.name, "cyl");
    EXPECT_GT(m.maskVoxels, 0u);
    EXPECT_EQ(m.visibleInMask, m.maskVoxels);
    EXPECT_DOUBLE_EQ(m.visibleFraction, 1.0);
    EXPECT_NEAR(m.equivalentDiameterRatio, 1.2, c.tolerance);

    // Shown narrower: 0.8 R.
    const OpacityAt narrower = [&](glm::dvec3 p) {
      return distanceToLine(p, centre, a) <= 3.2 ? 1.0 : 0.0;
    };
    const MaskMetrics n = measureMask(c.grid, mask, narrower, 0.5);
    EXPECT_EQ(n.visibleNear, 0u);
    EXPECT_NEAR(n.visibleFraction, 0.64, 2.0 * c.tolerance);
    EXPECT_NEAR(n.equivalentDiameterRatio, 0.8, c.tolerance);
  }
}

// The near band against a brute-force nearest-mask-voxel distance, on an orthogonal grid (the
// surface voxels seed the band) and a sheared one (every mask voxel does).
TEST(VesselMetricsMask, NearBandMatchesBruteForce) {
  glm::dmat3 shear(1.0);
  shear[2] = glm::normalize(glm::dvec3(0.0, 0.6, 1.0));
  for (const glm::dmat3& direction : {glm::dmat3(1.0), shear}) {
    Volume mask = gridOf({14, 13, 12}, {0.5, 0.6, 0.8}, direction, {0, 0, 0});
    const auto& d = mask.dims();
    std::vector<glm::dvec3> inside;
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i) {
          // An L-shaped blob touching one face of the grid.
          const bool in = (i >= 3 && i <= 6 && j >= 4 && j <= 8 && k <= 5) ||
                          (i >= 3 && i <= 9 && j == 4 && k == 5);
          mask.setStored(i, j, k, in ? 1.0 : 0.0);
          if (in) inside.push_back(centreOf(mask, i, j, k));
        }
    const double margin = 1.3;
    std::size_t expectedNear = 0;
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i) {
          if (mask.stored(i, j, k) != 0.0) continue;
          const glm::dvec3 p = centreOf(mask, i, j, k);
          for (const glm::dvec3& q : inside)
            if (glm::length(p - q) <= margin) {
              ++expectedNear;
              break;
            }
        }
    MaskMetricsOptions o;
    o.margin = margin;
    std::atomic<int> calls{0};
    const OpacityAt all = [&](glm::dvec3) {
      ++calls;
      return 1.0;
    };
    const MaskMetrics m = measureMask(mask, mask, all, 1.0, "blob", o);
    EXPECT_EQ(m.maskVoxels, inside.size());
    EXPECT_EQ(m.visibleNear, expectedNear);
    EXPECT_EQ(std::size_t(calls.load()), inside.size() + expectedNear);  // nothing farther away
    EXPECT_NEAR(m.equivalentDiameterRatio,
                std::sqrt(double(inside.size() + expectedNear) / double(inside.size())), 1e-12);
    o.margin = 0.0;
    EXPECT_EQ(measureMask(mask, mask, all, 1.0, "blob", o).visibleNear, 0u);
  }
}

TEST(VesselMetricsMask, NaNEmptyAndErrors) {
  Volume grid = gridOf({8, 8, 4}, {1, 1, 1}, glm::dmat3(1.0), {0, 0, 0});
  Volume mask = grid;
  mask.setStored(3, 3, 2, 1.0);
  mask.setStored(4, 3, 2, 1.0);
  // NaN counts as not visible.
  const MaskMetrics n = measureMask(
      grid, mask, [](glm::dvec3) { return kNaN; }, 0.5);
  EXPECT_EQ(n.maskVoxels, 2u);
  EXPECT_EQ(n.visibleInMask, 0u);
  EXPECT_EQ(n.visibleNear, 0u);
  EXPECT_DOUBLE_EQ(n.equivalentDiameterRatio, 0.0);

  const OpacityAt one = [](glm::dvec3) { return 1.0; };
  const MaskMetrics empty = measureMask(grid, grid, one, 0.5, "none");
  EXPECT_EQ(empty.maskVoxels, 0u);
  EXPECT_EQ(empty.visibleNear, 0u);
  EXPECT_TRUE(std::isnan(empty.visibleFraction));
  EXPECT_TRUE(std::isnan(empty.equivalentDiameterRatio));
  const MaskMetrics nothing = measureMask(Volume(), Volume(), one, 0.5);
  EXPECT_TRUE(std::isnan(nothing.equivalentDiameterRatio));

  const Volume other = gridOf({8, 8, 5}, {1, 1, 1}, glm::dmat3(1.0), {0, 0, 0});
  const std::string dims = test::errorMessageOf([&] { measureMask(other, mask, one, 0.5, "lumen"); });
  EXPECT_NE(dims.find("'lumen' is 8x8x4"), std::string::npos) << dims;
  EXPECT_NE(dims.find("8x8x5"), std::string::npos) << dims;
  Volume moved = grid;
  moved.voxelToWorld[3].x += 0.5;
  EXPECT_NE(test::errorMessageOf([&] { measureMask(moved, mask, one, 0.5); }).find("voxelToWorld"),
            std::string::npos);
  const Volume wide({8, 8, 4}, VoxelType::I16);
  EXPECT_NE(test::errorMessageOf([&] { measureMask(grid, wide, one, 0.5); }).find("uint8"), std::string::npos);
  for (double t : {0.0, 2.0, kNaN})
    EXPECT_NE(test::errorMessageOf([&] { measureMask(grid, mask, one, t); }).find("outside (0, 1]"),
              std::string::npos);
  MaskMetricsOptions o;
  o.margin = -1.0;
  EXPECT_NE(test::errorMessageOf([&] { measureMask(grid, mask, one, 0.5, "m", o); }).find("margin"),
            std::string::npos);
}

}  // namespace
}  // namespace easel
