// Vessel-shift benchmark (classify/vessel_shift.h, docs/vessels.md):
//  - "tuning" rows: tuneVesselShifts on the vessel-tree phantom (128^3 at 0.75 mm, seed 1,
//    10 HU noise, PSF 0.8 mm: tests/classify/vessel_phantom_test.cpp's volume) and on the CTA
//    aorta crop, for four searches: exhaustive at full resolution (the reference), exhaustive on
//    2^3 blocks, coarse-to-fine on 2^3 blocks (VesselTuning's default) and on 3^3 blocks. Per
//    search: the total and per-stage times, the candidates of each pass, and the final field's
//    RMS and largest |difference| from the reference's, at the full-resolution voxel centres
//    where the reference shifts by more than 10 HU (each field trilinear on its own lattice, as
//    the renderers read it).
//  - "render" rows: the frame cost of the shift lookup on the phantom, the narrow vessel function
//    plain, shifted by the default search's field (strength 1) and coloured by shift; GPU
//    raycaster (median dispatch time after warm-up) and CPU reference (median wall time, smaller
//    image), each with its ratio to the plain frame.
// One JSON object per row on stdout, tables on stderr.
//
//   easel_bench_vessel_shift [--size 256] [--ref-size 96] [--frames 5] [--volume 128]
//                            [--cases phantom,cta,render] [--smoke]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "classify/vessel_shift.h"
#include "classify/vesselness.h"
#include "data/io/load_volume.h"
#include "data/phantom/vessel_phantom.h"
#include "renderer/frame_setup.h"
#include "renderer/gl/context.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_options.h"
#include "tests/classify/vessel_test_util.h"
#include "tests/support/data_root.h"
#include "tf/vessel_shift_tables.h"
#include "data/statistics.h"
#include "tests/bench/bench_timing.h"

namespace easel::bench {
namespace {

namespace fs = std::filesystem;

constexpr double kCompareAboveHU = 10.0;
constexpr const char* kCtaFile = "cta-aorta-chest-totalseg/aorta_crop/ct_cropped.nii.gz";

// The PSF and noise make the phantom's partial volume and noise what a CT's are; the smoothing
// is the test's, so the figures here and its accuracy figures describe the same volume.
Volume vesselPhantom(int edge, double spacing) {
  PhantomOptions o;
  o.dims = {edge, edge, edge};
  o.spacing = {spacing, spacing, spacing};
  o.seed = 1;
  o.noiseHU = 10.0;
  Volume s = VesselPhantom(o).sample();
  const ScalarGrid g = gaussianSmooth(physicalValues(s), 0.8);
  for (std::size_t n = 0; n < g.count(); ++n)
    s.as<std::int16_t>()[n] = std::int16_t(std::lround(g.v[n]));
  s.invalidateStatistics();
  return s;
}

struct Search {
  const char* name;
  double coarseStep;  // 0: exhaustive
  int downsample;
};
// The first is the reference the others are measured against.
constexpr Search kSearches[] = {{"exhaustive-ds1", 0.0, 1},
                                {"exhaustive-ds2", 0.0, 2},
                                {"coarse-fine-ds2", 40.0, 2},
                                {"coarse-fine-ds3", 40.0, 3}};

struct Difference {
  double rms = 0.0, max = 0.0;
  std::size_t points = 0;
};

// At the reference's voxel centres (the full-resolution lattice) where it shifts by more than
// kCompareAboveHU: elsewhere both fields are ~0 and would dilute the RMS.
Difference compareFields(const ScalarGrid& reference, const ScalarGrid& field) {
  Difference d;
  const glm::dmat4 toField = glm::inverse(field.voxelToWorld);
  double sum = 0.0;
  for (int k = 0; k < reference.dims[2]; ++k)
    for (int j = 0; j < reference.dims[1]; ++j)
      for (int i = 0; i < reference.dims[0]; ++i) {
        const double r = reference.at(i, j, k);
        if (std::abs(r) <= kCompareAboveHU) continue;
        const glm::dvec4 world = reference.voxelToWorld * glm::dvec4(i, j, k, 1.0);
        const double e = sampleTrilinear(field, glm::dvec3(toField * world)) - r;
        sum += e * e;
        d.max = std::max(d.max, std::abs(e));
        ++d.points;
      }
  d.rms = d.points ? std::sqrt(sum / double(d.points)) : 0.0;
  return d;
}

// Returns the default search's field, for the render rows.
std::shared_ptr<const ScalarGrid> benchTuning(const std::string& name, const Volume& volume,
                                              const Widget& widget, double maxDiameter) {
  std::shared_ptr<const ScalarGrid> defaultField;
  ScalarGrid reference;
  double referenceMs = 0.0;
  for (const Search& s : kSearches) {
    VesselTuning t;
    t.maxDiameter = maxDiameter;
    t.coarseStep = s.coarseStep;
    t.downsample = s.downsample;
    const auto t0 = Clock::now();
    VesselShiftField f = tuneVesselShifts(volume, widget, t, "easel_bench_vessel_shift");
    const double ms = msSince(t0);
    const VesselShiftStats& st = f.stats;
    if (reference.v.empty()) {
      reference = f.shift;
      referenceMs = ms;
    }
    const Difference d = compareFields(reference, f.shift);
    const nlohmann::json row = {{"bench", "tuning"},
                                {"case", name},
                                {"dims", volume.dims()},
                                {"spacing_mm", volume.minSpacing()},
                                {"search", s.name},
                                {"coarse_step_hu", s.coarseStep},
                                {"step_hu", t.step},
                                {"downsample", s.downsample},
                                {"max_diameter_mm", maxDiameter},
                                {"field_dims", f.shift.dims},
                                {"total_ms", ms},
                                {"search_ms", st.searchMilliseconds},
                                {"weight_ms", st.weightMilliseconds},
                                {"regularise_ms", st.regulariseMilliseconds},
                                {"speedup_vs_reference", referenceMs / ms},
                                {"coarse_candidates", st.coarseCandidates},
                                {"fine_candidates", st.fineCandidates},
                                {"fine_voxels", st.fineVoxels},
                                {"search_sigma_mm", st.searchSigma},
                                {"min_shift_hu", st.minShift},
                                {"max_shift_hu", st.maxShift},
                                {"compared_points", d.points},
                                {"rms_difference_hu", d.rms},
                                {"max_difference_hu", d.max}};
    std::printf("%s\n", row.dump().c_str());
    std::fflush(stdout);
    std::fprintf(
        stderr,
        "%-16s %-16s %3d/%-3d %10.0f %9.0f %9.0f %8.0f %7.2f %8.1f %8.1f %9zu %6.0f..%.0f\n",
        name.c_str(), s.name, st.coarseCandidates, st.fineCandidates, ms, st.searchMilliseconds,
        st.weightMilliseconds, st.regulariseMilliseconds, referenceMs / ms, d.rms, d.max, d.points,
        st.minShift, st.maxShift);
    if (s.coarseStep == VesselTuning{}.coarseStep && s.downsample == VesselTuning{}.downsample)
      defaultField = std::make_shared<const ScalarGrid>(std::move(f.shift));
  }
  return defaultField;
}

struct Mode {
  const char* name;
  bool shifted, colour;
};
constexpr Mode kModes[] = {
    {"plain", false, false}, {"shifted", true, false}, {"colour", true, true}};

RenderJob renderJob(const Volume& volume, std::shared_ptr<const ScalarGrid> field, const Mode& m,
                    int size) {
  RenderJob job;
  job.volume = &volume;
  setTransferFunction(job, test::narrowVesselTf());
  job.opacityUnitDistance = job.tf.opacityUnitDistance;
  job.camera = defaultCamera(volume);
  job.settings.width = job.settings.height = size;
  job.settings.step = 0.5;
  if (m.shifted) {
    job.vesselShift.field = std::move(field);
    job.vesselShift.widget = vesselWidgetIndex(job.tf, "contrast", "easel_bench_vessel_shift");
    job.vesselShift.strength = 1.0;
    job.vesselShift.colourByShift = m.colour;
  }
  job.checkSupported();
  return job;
}

void benchRender(const BenchOptions& o, int refSize, int refFrames, const Volume& volume,
                 const std::shared_ptr<const ScalarGrid>& field) {
  auto ctx = gl::createHeadlessContext();
  const std::string device = ctx->description();
  GpuRaycaster gpu;
  std::fprintf(stderr, "\n%-9s %5s %-8s %10s %8s %10s %8s  %s\n", "renderer", "size", "mode",
               "median ms", "ratio", "samples", "bricks", "variant");
  auto report = [&](const char* renderer, int size, const Mode& m, double ms, double plainMs,
                    std::uint64_t samples, double bricks, const std::string& variant,
                    const std::string& dev) {
    nlohmann::json row = {{"bench", "render"},    {"case", "vessel-phantom"},
                          {"renderer", renderer}, {"size", size},
                          {"step", 0.5},          {"mode", m.name},
                          {"median_ms", ms},      {"over_plain", ms / plainMs},
                          {"samples", samples},   {"device", dev}};
    if (!variant.empty()) {
      row["variant"] = variant;
      row["occupied_brick_fraction"] = bricks;
    }
    std::printf("%s\n", row.dump().c_str());
    std::fflush(stdout);
    // The reference has no skip grid: no brick fraction to show.
    const std::string brickText = variant.empty() ? "-" : std::to_string(bricks).substr(0, 5);
    std::fprintf(stderr, "%-9s %5d %-8s %10.2f %8.3f %10llu %8s  %s\n", renderer, size, m.name, ms,
                 ms / plainMs, static_cast<unsigned long long>(samples), brickText.c_str(),
                 variant.c_str());
  };

  double plainMs = 0.0;
  for (const Mode& m : kModes) {
    const RenderJob job = renderJob(volume, field, m, o.size);
    RaycastStats stats;
    for (int i = 0; i < std::max(1, o.warmup); ++i) gpu.render(job, &stats);
    std::vector<double> ms;
    for (int i = 0; i < std::max(1, o.frames); ++i) {
      gpu.render(job, &stats);
      ms.push_back(stats.dispatchMilliseconds);
    }
    const double t = median(ms);
    if (!m.shifted) plainMs = t;
    report("gpu", o.size, m, t, plainMs, stats.samples, stats.occupiedBrickFraction,
           stats.key.name(), device);
  }
  plainMs = 0.0;
  for (const Mode& m : kModes) {
    const RenderJob job = renderJob(volume, field, m, refSize);
    ReferenceStats stats;
    std::vector<double> ms;
    for (int i = 0; i < std::max(1, refFrames); ++i) {
      stats = ReferenceStats();
      const auto t0 = Clock::now();
      (void)renderReference(job, &stats);
      ms.push_back(msSince(t0));
    }
    const double t = median(ms);
    if (!m.shifted) plainMs = t;
    report("reference", refSize, m, t, plainMs, stats.samples, -1.0, "", "cpu");
  }
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Easel vessel shifts: tuning speed against accuracy, and the frame cost"};
  BenchOptions o;
  o.size = 256;
  int volumeEdge = 128, refSize = 96, refFrames = 3;
  double spacing = 0.75;
  addBenchOptions(app, o, "phantom,cta,render", "phantom, cta, render", "easel-bench-vessel-shift");
  app.add_option("--volume", volumeEdge, "Phantom edge length in voxels");
  app.add_option("--spacing", spacing, "Phantom voxel spacing in mm");
  app.add_option("--ref-size", refSize, "CPU reference image width and height");
  app.add_option("--ref-frames", refFrames, "Timed CPU reference frames per mode");
  CLI11_PARSE(app, argc, argv);
  applySmoke(o);
  if (o.smoke) {
    volumeEdge = 48;
    spacing = 1.5;
    refSize = 24;
    refFrames = 1;
  }
  auto wanted = [&](const std::string& n) {
    return ("," + o.cases + ",").find("," + n + ",") != std::string::npos;
  };
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::fprintf(stderr, "LP_NUM_THREADS=%s, %u hardware threads\n", threads ? threads : "",
               std::thread::hardware_concurrency());
  std::fprintf(stderr,
               "differences: final field vs %s at full-resolution voxel centres where it shifts "
               "by > %.0f HU\n",
               kSearches[0].name, kCompareAboveHU);
  std::fprintf(stderr, "%-16s %-16s %7s %10s %9s %9s %8s %7s %8s %8s %9s %s\n", "case", "search",
               "cand", "total ms", "search", "weight", "regul", "speedup", "rms HU", "max HU",
               "points", "shift HU");

  int failures = 0;
  const Volume phantom = vesselPhantom(volumeEdge, spacing);
  // The phantom's largest lumen is 8.6 mm across: vessel_phantom_test.cpp's maxDiameter.
  constexpr double kPhantomMaxDiameter = 9.0;
  std::shared_ptr<const ScalarGrid> field;
  if (wanted("phantom")) {
    field = benchTuning("vessel-phantom", phantom, test::narrowVesselWidget(), kPhantomMaxDiameter);
  } else if (wanted("render")) {
    VesselTuning t;
    t.maxDiameter = kPhantomMaxDiameter;
    field = std::make_shared<const ScalarGrid>(
        tuneVesselShifts(phantom, test::narrowVesselWidget(), t, "easel_bench_vessel_shift").shift);
  }
  // The whole-resolution exhaustive search on the crop takes minutes: not for CI's smoke run.
  if (!o.smoke && wanted("cta")) {
    const fs::path file = test::dataRoot() / kCtaFile;
    if (fs::exists(file)) {
      const Volume cta = loadVolume(file);
      // Its aorta is ~350 HU: the phantom's widget (400 HU) would ask for shifts everywhere.
      benchTuning("cta-aorta-crop", cta,
                  test::labelled(WidgetShape::Trapezoid, {250, 300, 450, 550}, {0.9, 0.15, 0.1},
                                 0.5, "contrast"),
                  12.0);
    } else {
      std::fprintf(stderr, "cta skipped: %s not found (set EASEL_DATA_DIR)\n",
                   file.string().c_str());
      if (test::runningInCi()) ++failures;
    }
  }
  if (wanted("render")) benchRender(o, refSize, refFrames, phantom, field);
  return failures == 0 ? 0 : 1;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_vessel_shift", easel::bench::run, argc, argv);
}
