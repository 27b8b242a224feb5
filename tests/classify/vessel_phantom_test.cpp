// Vessel shifts on the procedural vessel tree (data/phantom/vessel_phantom.h), whose contrast
// falls linearly along the tree from 450 HU at the root to 150 HU at the farthest leaf, with
// its centrelines and radii as ground truth: the recovered shift against the known falloff, and
// per branch the fraction of centreline points drawn and the apparent lumen diameter, with the
// narrow vessel widget alone (global) and with local shifts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "data/phantom/segment_distance.h"
#include "tests/classify/vessel_test_util.h"

namespace easel {
namespace {

// 128^3 at 0.75 mm: root radius 4.3 mm, the thinnest branches 0.6 mm. The phantom has hard
// edges; a CT's point-spread function (Gaussian, sigma 0.8 mm) and 10 HU of noise make its
// partial volume and noise realistic.
struct VesselTree : ::testing::Test {
  static const VesselPhantom& phantom() {
    static const VesselPhantom p = [] {
      PhantomOptions o;
      o.dims = {128, 128, 128};
      o.spacing = {0.75, 0.75, 0.75};
      o.seed = 1;
      o.noiseHU = 10.0;
      return VesselPhantom(o);
    }();
    return p;
  }
  static const Volume& volume() {
    static const Volume v = [] {
      Volume s = phantom().sample();
      ScalarGrid g = gaussianSmooth(physicalValues(s), 0.8);
      for (std::size_t n = 0; n < g.count(); ++n)
        s.as<std::int16_t>()[n] = std::int16_t(std::lround(g.v[n]));
      s.invalidateStatistics();
      return s;
    }();
    return v;
  }
  static VesselTuning tuning() {
    VesselTuning t;
    t.maxDiameter = 9.0;
    return t;
  }
  static const VesselShiftField& tuned() {
    static const VesselShiftField f =
        tuneVesselShifts(volume(), test::narrowVesselWidget(), tuning(), "vessel phantom");
    return f;
  }
};

// The contrast at a centreline point of segment s.
double centrelineHU(const VesselSegment& s, glm::dvec3 p) {
  return s.huStart + (s.huEnd - s.huStart) * segmentParameter(p, s.start, s.end);
}

TEST_F(VesselTree, RecoveredShiftsFollowTheContrastFalloff) {
  const VesselShiftField& f = tuned();
  const auto& segments = phantom().segments();
  const auto branches = centrelinesOfSegments(segments, 1.0);
  // s + h should be constant along the tree (the widget reads h + s): its spread, and the slope
  // of s against h (ideal -1), over the branches at least 1.5 voxels in radius.
  std::vector<double> h, s;
  for (std::size_t b = 0; b < branches.size(); ++b) {
    if (segments[b].radius < 1.5 * 0.75) continue;
    for (const glm::dvec3& p : branches[b].points) {
      h.push_back(centrelineHU(segments[b], p));
      const glm::dvec3 q(glm::inverse(f.shift.voxelToWorld) * glm::dvec4(p, 1.0));
      s.push_back(sampleTrilinear(f.shift, q));
    }
  }
  ASSERT_GT(h.size(), 50u);
  const double n = double(h.size());
  const double mh = std::accumulate(h.begin(), h.end(), 0.0) / n;
  const double ms = std::accumulate(s.begin(), s.end(), 0.0) / n;
  double shh = 0.0, shs = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    shh += (h[i] - mh) * (h[i] - mh);
    shs += (h[i] - mh) * (s[i] - ms);
  }
  const double slope = shs / shh;
  double rms = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double r = s[i] - (ms + slope * (h[i] - mh));
    rms += r * r;
  }
  rms = std::sqrt(rms / n);
  double spread = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) spread += std::pow(s[i] + h[i] - (ms + mh), 2.0);
  spread = std::sqrt(spread / n);
  std::printf(
      "[ figures  ] phantom shift vs contrast over %zu centreline points (contrast %.0f.."
      "%.0f HU): slope %.3f (ideal -1), residual rms %.1f HU, rms of s + h about its "
      "mean %.1f HU; tuning %.0f ms search, %.0f ms vesselness, %.0f ms regularisation\n",
      h.size(), *std::min_element(h.begin(), h.end()), *std::max_element(h.begin(), h.end()), slope,
      rms, spread, f.stats.searchMilliseconds, f.stats.weightMilliseconds,
      f.stats.regulariseMilliseconds);
  EXPECT_NEAR(slope, -1.0, 0.2);
  EXPECT_LT(spread, 40.0);
}

// Mean diameter ratio and visible fraction of the branches whose radius lies in [lo, hi) mm.
struct ClassFigures {
  double visible = 0.0, ratio = 0.0;
  int branches = 0, measured = 0;
};
ClassFigures byRadius(const std::vector<BranchMetrics>& m, const std::vector<VesselSegment>& seg,
                      double lo, double hi) {
  ClassFigures c;
  int points = 0, visible = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i].points == 0 || seg[i].radius < lo || seg[i].radius >= hi) continue;
    ++c.branches;
    points += m[i].points;
    visible += m[i].visible;
    if (m[i].measured > 0) {
      c.ratio += m[i].diameterRatio;
      ++c.measured;
    }
  }
  c.visible = points ? double(visible) / points : 0.0;
  c.ratio = c.measured ? c.ratio / c.measured : std::nan("");
  return c;
}

TEST_F(VesselTree, LocalShiftsShowMoreOfTheTreeAtItsTrueWidth) {
  const Widget narrow = test::narrowVesselWidget();
  // The ct-vessels preset's contrast widget: wide enough to show the whole tree globally.
  const Widget preset = test::labelled(WidgetShape::Trapezoid, {100, 200, 450, 600},
                                       {0.9, 0.2, 0.15}, 0.4, "contrast");
  const auto& segments = phantom().segments();
  const auto branches = centrelinesOfSegments(segments, 1.0);
  // Visible, and inside the apparent lumen: the vessel widget at half its peak or more.
  const auto wide = measureBranches(branches, test::vesselOpacity(volume(), preset),
                                    visibilityThreshold(preset.opacity));
  const double threshold = visibilityThreshold(narrow.opacity);
  const auto plain = measureBranches(branches, test::vesselOpacity(volume(), narrow), threshold);
  const auto shifted =
      measureBranches(branches, test::vesselOpacity(volume(), narrow, &tuned().shift), threshold);
  std::printf(
      "[ figures  ] phantom, %zu branches: visible centreline fraction / mean apparent-to-"
      "true diameter by branch radius\n",
      branches.size());
  std::printf("[ figures  ] %-28s %-17s %-17s %-17s %-17s\n", "transfer function", "all",
              "r >= 2 mm", "1 <= r < 2 mm", "r < 1 mm");
  const std::pair<const char*, const std::vector<BranchMetrics>*> rows[] = {
      {"ct-vessels preset (global)", &wide},
      {"narrow widget (global)", &plain},
      {"narrow widget + shifts", &shifted}};
  ClassFigures figures[3][4];
  for (int r = 0; r < 3; ++r) {
    const double bounds[4][2] = {{0, 1e9}, {2, 1e9}, {1, 2}, {0, 1}};
    std::printf("[ figures  ] %-28s", rows[r].first);
    for (int c = 0; c < 4; ++c) {
      figures[r][c] = byRadius(*rows[r].second, segments, bounds[c][0], bounds[c][1]);
      std::printf(" %5.1f%% / %5.2f   ", 100.0 * figures[r][c].visible, figures[r][c].ratio);
    }
    std::printf("\n");
  }
  // Shifts show the tree that the narrow widget alone loses, and more of it than the wide preset
  // (which loses the dim thin branches) ...
  EXPECT_LT(figures[1][0].visible, 0.2);
  EXPECT_GT(figures[2][0].visible, 0.85);
  EXPECT_GT(figures[2][0].visible, figures[0][0].visible + 0.15);
  // ... at their true width where the grid resolves them (r >= 2 mm, 2.7 voxels). Thinner ones
  // come out wider than they are (1.3-1.8x): at 0.75 mm voxels and a 0.8 mm PSF their blurred
  // profile is wider than the lumen, and a shift that draws their dim centre draws the blur.
  EXPECT_NEAR(figures[2][1].ratio, 1.0, 0.1);
}

}  // namespace
}  // namespace easel
