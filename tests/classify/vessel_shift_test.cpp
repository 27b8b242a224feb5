// Vessel shifts: the lattice helpers, the tuning on cylinders of known contrast, coarse-to-fine
// against the exhaustive search, progress and cancel, the disk cache, the shift tables and the
// job's checks (CPU; no GL).
#include "classify/vessel_shift.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "classify/vessel_shift_cache.h"
#include "renderer/render_job.h"
#include "tests/classify/vessel_test_util.h"
#include "tf/vessel_shift_tables.h"
#include "tests/support/error_message.h"

namespace easel {
namespace {

namespace fs = std::filesystem;

// Index position of world point w in grid g.
glm::dvec3 indexOf(const ScalarGrid& g, glm::dvec3 w) {
  return glm::dvec3(glm::inverse(g.voxelToWorld) * glm::dvec4(w, 1.0));
}
double shiftAt(const ScalarGrid& g, glm::dvec3 w) { return sampleTrilinear(g, indexOf(g, w)); }

TEST(VesselShiftLattice, DownsampleAveragesBlocksAndMovesCentres) {
  ScalarGrid g = makeGrid({5, 4, 2}, glm::dmat4(1.0));
  for (std::size_t n = 0; n < g.count(); ++n) g.v[n] = float(n);
  const ScalarGrid d = downsampleGrid(g, 2);
  ASSERT_EQ(d.dims, (std::array<int, 3>{3, 2, 1}));
  // Block (0,0,0) covers voxels x 0..1, y 0..1, z 0..1: indices 0,1,5,6,20,21,25,26.
  EXPECT_FLOAT_EQ(d.at(0, 0, 0), (0 + 1 + 5 + 6 + 20 + 21 + 25 + 26) / 8.0f);
  // The partial last block along x holds x = 4 only.
  EXPECT_FLOAT_EQ(d.at(2, 0, 0), (4 + 9 + 24 + 29) / 4.0f);
  const glm::dvec3 c(d.voxelToWorld * glm::dvec4(0, 0, 0, 1));
  EXPECT_NEAR(glm::length(c - glm::dvec3(0.5)), 0.0, 1e-12);
  EXPECT_NEAR(d.spacing().x, 2.0, 1e-12);
  EXPECT_EQ(test::errorMessageOf([&] { downsampleGrid(g, 0); }), "downsampling factor 0 must be at least 1");
}

TEST(VesselShiftLattice, BlockMaximumOfNegativeValues) {
  ScalarGrid g = makeGrid({4, 2, 2}, glm::dmat4(1.0));
  for (std::size_t n = 0; n < g.count(); ++n) g.v[n] = -100.0f - float(n);
  const ScalarGrid m = blockMaximum(g, 2);
  ASSERT_EQ(m.dims, (std::array<int, 3>{2, 1, 1}));
  EXPECT_EQ(m.at(0, 0, 0), -100.0f);  // voxel 0, the largest of its block
  EXPECT_EQ(m.at(1, 0, 0), -102.0f);
}

TEST(VesselShiftLattice, MaxFilterAndTrilinearSampling) {
  ScalarGrid g = makeGrid({9, 9, 9}, glm::dmat4(1.0));
  g.at(4, 4, 4) = 1.0f;
  const ScalarGrid m = maxFilter(g, 2.0);
  EXPECT_EQ(m.at(2, 6, 2), 1.0f);  // a cube of half-width 2 voxels
  EXPECT_EQ(m.at(1, 4, 4), 0.0f);
  // Trilinear interpolation is exact for a linear function, and clamps beyond the edges.
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i < 9; ++i) g.at(i, j, k) = float(i + 2 * j - 3 * k);
  EXPECT_NEAR(sampleTrilinear(g, {1.25, 2.5, 3.75}), 1.25 + 5.0 - 11.25, 1e-5);
  EXPECT_NEAR(sampleTrilinear(g, {-3.0, 0.0, 0.0}), 0.0, 1e-6);
  EXPECT_NEAR(sampleTrilinear(g, {8.7, 8.0, 8.0}), 8.0 + 16.0 - 24.0, 1e-5);
}

// Two vessels 200 HU apart: the search and the regularisation must give the dim one 200 HU
// more shift, and leave the far background at 0.
struct TwoVessels : ::testing::Test {
  static const Volume& volume() {
    static const Volume v = test::cylinderVolume(
        {44, 36, 24}, {{{-9, 0, 0}, {0, 0, 1}, 2.5, 410.0}, {{9, 0, 0}, {0, 0, 1}, 2.5, 210.0}});
    return v;
  }
  static VesselTuning tuning() {
    VesselTuning t;
    t.maxDiameter = 6.0;
    return t;
  }
  static const VesselShiftField& tuned() {
    static const VesselShiftField f =
        tuneVesselShifts(volume(), test::narrowVesselWidget(), tuning(), "test");
    return f;
  }
};

TEST_F(TwoVessels, TheDimVesselIsShiftedByTheContrastDifference) {
  const VesselShiftField& f = tuned();
  const double bright = shiftAt(f.shift, {-9, 0, 0}), dim = shiftAt(f.shift, {9, 0, 0});
  std::cout << "[ figures  ] shift at the 410 HU vessel " << bright << " HU, at the 210 HU vessel "
            << dim << " HU, difference " << dim - bright << " (contrast difference 200)\n";
  // The tolerance: two coarse steps of the search (the optimum of a trapezoid is a plateau
  // some tens of HU wide) plus the regularisation's blending of the two.
  EXPECT_NEAR(dim - bright, 200.0, 50.0);
  // Each lumen centre is drawn at half the widget's peak or more once shifted; neither is
  // without (410 lies on the widget's falling edge, 210 below it).
  const Widget w = test::narrowVesselWidget();
  EXPECT_LT(w.shapeAt(210.0), 0.01);
  EXPECT_GE(w.shapeAt(410.0 + bright), 0.5);
  EXPECT_GE(w.shapeAt(210.0 + dim), 0.5);
  // Away from both vessels (more than the extension and smoothing reach) the shift is 0.
  EXPECT_NEAR(shiftAt(f.shift, {0, 14, 0}), 0.0, 5.0);
  EXPECT_NEAR(shiftAt(f.shift, {-20, -16, 10}), 0.0, 5.0);
  EXPECT_LE(f.stats.minShift, f.stats.maxShift);
  EXPECT_GT(f.stats.searchSigma, 0.0);
}

TEST_F(TwoVessels, CoarseToFineMatchesTheExhaustiveSearchAtTheLumens) {
  VesselTuning ex = tuning();
  ex.coarseStep = 0.0;
  const VesselShiftField e = tuneVesselShifts(volume(), test::narrowVesselWidget(), ex, "test");
  const VesselShiftField& c = tuned();
  for (glm::dvec3 p : {glm::dvec3(-9, 0, 0), glm::dvec3(9, 0, 0)})
    EXPECT_NEAR(shiftAt(c.shift, p), shiftAt(e.shift, p), 2.0 * ex.step) << p.x;
  EXPECT_EQ(e.stats.fineCandidates, 0);
  // The fine pass filters only the boxes around the vessels' coarse winners.
  const std::size_t exhaustiveWork = std::size_t(e.stats.coarseCandidates) * e.shift.count();
  const std::size_t work =
      std::size_t(c.stats.coarseCandidates) * c.shift.count() + c.stats.fineVoxels;
  std::cout << "[ figures  ] candidates: exhaustive " << e.stats.coarseCandidates
            << ", coarse-to-fine " << c.stats.coarseCandidates << " + " << c.stats.fineCandidates
            << "; voxel-candidates " << exhaustiveWork << " vs " << work << "; search "
            << e.stats.searchMilliseconds << " vs " << c.stats.searchMilliseconds << " ms\n";
  EXPECT_LT(work, exhaustiveWork);
}

TEST_F(TwoVessels, ReportsProgressAndStopsWhenCancelled) {
  std::vector<double> seen;
  Progress p;
  p.report = [&](double f, const std::string&) { seen.push_back(f); };
  VesselTuning t = tuning();
  t.shiftMin = 0.0;
  t.shiftMax = 80.0;
  tuneVesselShifts(volume(), test::narrowVesselWidget(), t, "test", p);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  std::atomic<bool> stop{true};
  p.cancel = &stop;
  EXPECT_THROW(tuneVesselShifts(volume(), test::narrowVesselWidget(), t, "test", p), Cancelled);
}

// Dark vessels (the weight's vesselness in dark mode): a -300 HU tube under a widget drawn for
// -550 HU needs -250.
TEST(VesselShiftTuning, DarkVesselsShiftDown) {
  const Volume v = test::cylinderVolume({40, 32, 20}, {{{0, 0, 0}, {0, 0, 1}, 2.5, -300.0}});
  const Widget w = test::labelled(WidgetShape::Trapezoid, {-650, -610, -490, -450}, {0, 0, 1}, 0.5,
                                  "dark");
  VesselTuning t;
  t.shiftMin = -400.0;
  t.shiftMax = 100.0;
  t.maxDiameter = 6.0;
  t.weight.polarity = VesselPolarity::Dark;
  const VesselShiftField f = tuneVesselShifts(v, w, t, "test");
  const double axis = shiftAt(f.shift, {0, 0, 0});
  EXPECT_GE(w.shapeAt(-300.0 + axis), 0.5) << axis;
  EXPECT_LT(axis, -150.0);
  EXPECT_NEAR(shiftAt(f.shift, {-18, -14, 0}), 0.0, 5.0);
}

TEST(VesselShiftTuning, RefusesBadSettingsAndWidgets) {
  const Volume v = test::cylinderVolume({8, 8, 8}, {});
  VesselTuning t;
  t.step = 0.0;
  EXPECT_EQ(test::errorMessageOf([&] { tuneVesselShifts(v, test::narrowVesselWidget(), t, "scene.json"); }),
            "scene.json: vessel shift step 0 HU must be positive");
  t = VesselTuning();
  t.shiftMin = 10.0;
  EXPECT_NE(test::errorMessageOf([&] {
              tuneVesselShifts(v, test::narrowVesselWidget(), t, "s");
            }).find("must be finite, contain 0"),
            std::string::npos);
  Widget ellipse = test::makeWidget(WidgetShape::Ellipse, {300, 10, 50, 5}, {1, 0, 0}, 0.5);
  ellipse.axes = WidgetAxes::ValueGradient;
  EXPECT_EQ(test::errorMessageOf([&] { tuneVesselShifts(v, ellipse, VesselTuning(), "s"); }),
            "s: the vessel widget must be a 1D widget over the value (it is 2D)");
}

// The cache: a hit returns the same field; other settings or voxels miss; a corrupt file is
// recomputed and replaced.
struct ShiftCache : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("easel-shift-cache-" + std::to_string(::getpid()));
  void SetUp() override {
    fs::remove_all(dir);
    ::setenv("EASEL_CACHE_DIR", dir.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("EASEL_CACHE_DIR");
    fs::remove_all(dir);
  }
  static VesselTuning quick() {
    VesselTuning t;
    t.shiftMin = -40.0;
    t.shiftMax = 80.0;
    t.step = 40.0;
    t.coarseStep = 0.0;
    t.maxDiameter = 4.0;
    t.weight.scales = 1;
    return t;
  }
};

TEST_F(ShiftCache, HitsMissesAndRecomputesCorruptFiles) {
  Volume v = test::cylinderVolume({20, 20, 12}, {{{0, 0, 0}, {0, 0, 1}, 2.0, 300.0}});
  const Widget w = test::narrowVesselWidget();
  ShiftCacheReport r;
  const ScalarGrid first = cachedVesselShifts(v, w, quick(), "t", {}, &r);
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(r.miss, "missing");
  EXPECT_EQ(r.writeError, "");
  ASSERT_TRUE(fs::exists(r.file));
  EXPECT_EQ(r.file.parent_path(), dir);
  const ScalarGrid second = cachedVesselShifts(v, w, quick(), "t", {}, &r);
  EXPECT_TRUE(r.hit);
  EXPECT_EQ(second.v, first.v);
  EXPECT_EQ(second.dims, first.dims);
  EXPECT_EQ(second.voxelToWorld, first.voxelToWorld);

  // A flipped payload byte: the checksum catches it; the field is recomputed and rewritten.
  {
    std::fstream f(r.file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-3, std::ios::end);
    f.put('\x7f');
  }
  const fs::path file = r.file;
  std::string why;
  EXPECT_FALSE(readShiftCache(file, vesselShiftKey(v, w, quick()), &why));
  EXPECT_EQ(why, "checksum mismatch");
  const ScalarGrid third = cachedVesselShifts(v, w, quick(), "t", {}, &r);
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(r.miss, "checksum mismatch");
  EXPECT_EQ(third.v, first.v);
  cachedVesselShifts(v, w, quick(), "t", {}, &r);
  EXPECT_TRUE(r.hit);

  // Truncated: recomputed.
  fs::resize_file(file, 40);
  EXPECT_FALSE(readShiftCache(file, vesselShiftKey(v, w, quick()), &why));
  EXPECT_EQ(why, "truncated header");

  // The key follows the settings, the widget and the voxels.
  const std::uint64_t key = vesselShiftKey(v, w, quick());
  VesselTuning other = quick();
  other.smooth = 2.0;
  EXPECT_NE(vesselShiftKey(v, w, other), key);
  Widget moved = w;
  moved.p[3] += 1.0;
  EXPECT_NE(vesselShiftKey(v, moved, quick()), key);
  v.setStored(3, 3, 3, 41.0);
  EXPECT_NE(vesselShiftKey(v, w, quick()), key);
}

TEST_F(ShiftCache, AnUnwritableFolderIsReportedNotFatal) {
  ::setenv("EASEL_CACHE_DIR", "/proc/easel-cannot-write-here", 1);
  const Volume v = test::cylinderVolume({12, 12, 8}, {});
  ShiftCacheReport r;
  const ScalarGrid g = cachedVesselShifts(v, test::narrowVesselWidget(), quick(), "t", {}, &r);
  EXPECT_FALSE(r.hit);
  EXPECT_NE(r.writeError.find("/proc/easel-cannot-write-here"), std::string::npos) << r.writeError;
  EXPECT_EQ(g.count(), std::size_t(6 * 6 * 4));
}

TEST(ShiftTables, PlainAtZeroShiftAndTheMovedWidgetOtherwise) {
  const TransferFunction tf = test::narrowVesselTf();
  const int vessel = vesselWidgetIndex(tf, "contrast", "t");
  EXPECT_EQ(vessel, 1);
  const TfLut lut = tf.bake(1024);
  const ShiftTables t = bakeShiftTables(tf, vessel, lut.lo, lut.hi, 1024);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> value(-200.0, 600.0), shift(-150.0, 300.0);
  const glm::dvec3 red(1, 0, 0);
  for (int n = 0; n < 500; ++n) {
    const double x = value(rng), s = shift(rng);
    // Premultiplied: where the opacity is 0 the tables' colour is undefined.
    auto pre = [](glm::dvec4 c) { return glm::dvec4(glm::dvec3(c) * c.a, c.a); };
    const glm::dvec4 plain = pre(t.sample(x, x, tf.combineRule()));
    const glm::dvec4 table = pre(lut.sample(x));
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(plain[c], table[c], 1e-5) << x;
    // The shifted sample is the function with the vessel widget moved down by s.
    std::vector<Widget> ws = tf.widgets();
    for (int e = 0; e < 4; ++e) ws[1].p[std::size_t(e)] -= s;
    const TransferFunction moved(ws, tf.combineRule());
    const glm::dvec4 exact = pre(moved.evaluate(x)),
                     got = pre(t.sample(x, x + s, tf.combineRule()));
    // Table interpolation: the trapezoid's slope (1/40 per HU) times the entry spacing.
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], exact[c], 2e-2) << x << " " << s;
    EXPECT_GE(t.maxOpacity(x - 5, x + 5, std::min(0.0, s), std::max(0.0, s), tf.combineRule()),
              got.a - 1e-6);
    const glm::dvec4 coloured = t.sample(x, x + s, tf.combineRule(), &red);
    EXPECT_DOUBLE_EQ(coloured.a, got.a);
  }
  EXPECT_EQ(shiftColour(0.0, 300.0), glm::dvec3(1.0, 0.85, 0.2));
  EXPECT_EQ(shiftColour(900.0, 300.0), glm::dvec3(0.9, 0.1, 0.1));
  EXPECT_EQ(shiftColour(-300.0, 300.0), glm::dvec3(0.2, 0.45, 1.0));
}

TEST(ShiftTables, TheVesselWidgetMustBeOneDrawn1DWidget) {
  const TransferFunction tf = test::narrowVesselTf();
  EXPECT_EQ(test::errorMessageOf([&] { vesselWidgetIndex(tf, "blood", "scene.json:4"); }),
            "scene.json:4: the transfer function has no drawn widget labelled 'blood' to shift "
            "(labels: contrast, soft-tissue)");
  const TransferFunction twice({test::narrowVesselWidget(), test::narrowVesselWidget()},
                               CombineRule::MaxOpacity);
  EXPECT_NE(test::errorMessageOf([&] {
              vesselWidgetIndex(twice, "contrast", "s");
            }).find("several drawn widgets are labelled 'contrast'"),
            std::string::npos);
}

TEST(VesselShiftJob, ChecksWhatFramesCannotCombine) {
  const Volume v = test::cylinderVolume({8, 8, 8}, {});
  RenderJob job;
  job.volume = &v;
  setTransferFunction(job, test::narrowVesselTf());
  job.vesselShift.field = std::make_shared<ScalarGrid>(makeGrid({4, 4, 4}, v.voxelToWorld));
  job.vesselShift.widget = 1;
  EXPECT_TRUE(job.shifted());
  EXPECT_TRUE(job.correctsPerSample());
  EXPECT_NO_THROW(job.checkSupported());
  job.settings.classification = Classification::Pre;
  EXPECT_NE(test::errorMessageOf([&] { job.checkSupported(); }).find("use classification \"post\""),
            std::string::npos);
  job.settings.classification = Classification::Post;
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  EXPECT_NE(test::errorMessageOf([&] { job.checkSupported(); }).find("use tf_evaluation \"table\""),
            std::string::npos);
  job.settings.tfEvaluation = TfEvaluation::Table;
  job.vesselShift.widget = 5;
  EXPECT_NE(test::errorMessageOf([&] { job.checkSupported(); }).find("not a drawn 1D widget"),
            std::string::npos);
  // Strength 0 without colour coding is the plain function: the plain path draws it.
  job.vesselShift.widget = 1;
  job.vesselShift.strength = 0.0;
  EXPECT_FALSE(job.shifted());
  job.vesselShift.colourByShift = true;
  EXPECT_TRUE(job.shifted());
}

}  // namespace
}  // namespace easel
