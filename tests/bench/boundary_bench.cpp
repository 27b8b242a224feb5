// Boundary-aware reconstruction benchmark (docs/boundary-aware.md, docs/benchmarks.md): the
// frame-time cost of boundary-aware reconstruction against standard post-classified trilinear
// at the same step, for 1, 2 and 4 features, with the error figures beside each, on the sinus
// phantom (an air core inside a bone shell: the air-bone border trilinear paints as soft tissue).
// Per feature count and reconstruction, one row:
//  - gpu_median_ms: median GPU dispatch time (renderer/quality/quality_ladder.h, timeFrames);
//  - band_soft_tissue_opacity: the soft-tissue feature's opacity integrated over the air-bone
//    band |r - R1| <= 3 mm per mm^2 of the sinus surface (renderer/reference/feature_opacity.h):
//    the optical thickness of the false shell, 0 in the truth; and its reduction vs standard;
//  - rmse/max_error: the GPU image against the ground-truth render (truth_render.h);
//  - preprocess_ms: computeBoundaryAware's time (features' support and probabilities).
// One JSON document on stdout (rows, then boundary-aware over standard per feature count), a
// table on stderr.
//
//   easel_bench_boundary [--size 256] [--volume 128] [--frames 5] [--cases noise0,noise10]
//                        [--smoke]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "data/phantom/sinus_phantom.h"
#include "renderer/frame_setup.h"
#include "renderer/gl/context.h"
#include "renderer/quality/quality_ladder.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/feature_opacity.h"
#include "renderer/reference/truth_render.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_options.h"

namespace easel::bench {
namespace {

constexpr double kBandHalfWidth = 3.0;  // mm either side of R1
constexpr double kBandSpacing = 0.5;    // mm between the band's sample points

Widget trapezoid(std::array<double, 4> p, glm::dvec3 colour, double opacity,
                 const std::string& label, WidgetRole role = WidgetRole::Visual) {
  Widget w;
  w.shape = WidgetShape::Trapezoid;
  w.p = p;
  w.colour = colour;
  w.opacity = opacity;
  w.label = label;
  w.role = role;
  return w;
}

// Features are labels with drawn widgets (classify/boundary_features.h). The soft-tissue,
// bone and air trapezoids are scenes/tf/soft-tissue-shell.json's; air and bone stay classifiers
// where they are not features, so that P(feature | value) is normalised against the same labels
// in every function. The fourth feature, blood (contrast, 150..450 HU), is absent from the
// phantom, but its interval lies on the soft tissue-bone and air-bone blur ramps: it costs what
// a real feature costs and shows up only where reconstruction mixes materials.
TransferFunction functionWith(int features) {
  const std::array<double, 4> air{-2000, -1900, -500, -300}, soft{-150, -50, 100, 200},
      bone{300, 500, 2000, 2100}, blood{150, 200, 400, 450};
  const glm::dvec3 airColour{0.3, 0.6, 1.0}, softColour{0.95, 0.7, 0.55};
  const glm::dvec3 boneColour{1.0, 1.0, 0.9};
  std::vector<Widget> w;
  w.push_back(trapezoid(soft, softColour, 0.05, "soft-tissue"));
  w.push_back(trapezoid(bone, boneColour, 0.02, "bone",
                        features >= 2 ? WidgetRole::Visual : WidgetRole::Classifier));
  // Drawn air is faint: it fills the box around the phantom.
  w.push_back(trapezoid(air, airColour, features >= 4 ? 0.002 : 1.0, "air",
                        features >= 4 ? WidgetRole::Visual : WidgetRole::Classifier));
  if (features >= 4) w.push_back(trapezoid(blood, {0.9, 0.15, 0.1}, 0.1, "blood"));
  return TransferFunction(std::move(w), CombineRule::MaxOpacity,
                          "boundary-bench-" + std::to_string(features));
}

// World points on a regular grid (kBandSpacing) within kBandHalfWidth of the sinus surface.
std::vector<glm::dvec3> bandPoints(double r1) {
  std::vector<glm::dvec3> points;
  const double outer = r1 + kBandHalfWidth;
  const int n = int(std::ceil(outer / kBandSpacing));
  for (int k = -n; k <= n; ++k)
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i) {
        // Cell centres, so the grid is symmetric about the sinus centre.
        const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) * kBandSpacing;
        if (std::abs(glm::length(p) - r1) <= kBandHalfWidth) points.push_back(p);
      }
  return points;
}

struct Case {
  std::string name;
  double noiseHU;
};

void benchCase(const BenchOptions& o, int volumeSize, const Case& c, GpuRaycaster& gpu,
               const std::string& device, nlohmann::json& rows, nlohmann::json& ratios) {
  PhantomOptions po;
  po.dims = {volumeSize, volumeSize, volumeSize};
  po.psfSigma = 1.0;
  po.noiseHU = c.noiseHU;
  const SinusPhantom phantom(po);
  const Volume volume = phantom.sample();
  const std::vector<glm::dvec3> band = bandPoints(phantom.r1());
  const double pointVolume = std::pow(kBandSpacing, 3);
  const double area = 4.0 * std::numbers::pi * phantom.r1() * phantom.r1();
  const auto trueValue = [&](const glm::dvec3& p) {
    return SinusPhantom::nominalHU(phantom.material(p));
  };

  for (int features : {1, 2, 4}) {
    RenderJob job;
    job.volume = &volume;
    setTransferFunction(job, functionWith(features));
    job.opacityUnitDistance = job.tf.opacityUnitDistance;
    job.camera = defaultCamera(volume);
    job.settings.width = job.settings.height = o.size;
    job.settings.step = 0.5;
    job.settings.kernel = Kernel::Trilinear;
    job.settings.classification = Classification::Post;
    // The truth does not depend on the reconstruction: one per function.
    const Image truth = renderTruth(job, trueValue);
    double standardMs = 0.0, standardBand = 0.0;
    struct Variant {
      Reconstruction r;
      int footprint;
      const char* name;
    };
    for (const auto& [r, footprint, name] :
         {Variant{Reconstruction::Standard, 3, "standard"},
          Variant{Reconstruction::BoundaryAware, 3, "boundary-aware"},
          Variant{Reconstruction::BoundaryAware, 4, "boundary-aware-4"}}) {
      job.settings.reconstruction = r;
      job.settings.boundaryAware.footprint = footprint;
      job.boundary.reset();
      if (r == Reconstruction::BoundaryAware)
        job.boundary =
            computeBoundaryAware(volume, job.tf, job.settings.tfTableSize, "easel_bench_boundary");
      const TimedFrame t = timeFrames(gpu, job, o.frames);
      const ImageError e = compareImages(t.image, truth);
      const double bandOpacity = integratedOpacity(job, "soft-tissue", band, pointVolume, area);
      const double preprocessMs = job.boundary ? job.boundary->milliseconds : 0.0;
      nlohmann::json row = {{"bench", "boundary"},
                            {"case", c.name},
                            {"volume", volume.dims()},
                            {"noise_hu", c.noiseHU},
                            {"psf_sigma_mm", po.psfSigma},
                            {"size", o.size},
                            {"step", job.settings.step},
                            {"features", features},
                            {"reconstruction", reconstructionName(r)},
                            {"wide_footprint", footprint},
                            {"gpu_median_ms", t.milliseconds},
                            {"preprocess_ms", preprocessMs},
                            {"band_soft_tissue_opacity", bandOpacity},
                            {"band_points", band.size()},
                            {"rmse", e.rmse},
                            {"max_error", e.maxError},
                            {"fraction_over_1_255", e.fractionOver1of255},
                            {"variant", t.variant},
                            {"device", device}};
      if (r == Reconstruction::Standard) {
        standardMs = t.milliseconds;
        standardBand = bandOpacity;
      } else {
        const double reduction = standardBand > 0.0 ? 1.0 - bandOpacity / standardBand : 0.0;
        row["band_reduction_vs_standard"] = reduction;
        ratios.push_back({{"case", c.name},
                          {"features", features},
                          {"wide_footprint", footprint},
                          {"boundary_over_standard_ms", t.milliseconds / standardMs},
                          {"band_reduction_vs_standard", reduction}});
      }
      rows.push_back(row);
      std::fprintf(stderr, "%-8s %3d %-15s %10.1f %10.1f %8.2f %12.4f %9.4f %9.4f\n",
                   c.name.c_str(), features, name, t.milliseconds, preprocessMs,
                   t.milliseconds / standardMs, bandOpacity, e.rmse, e.maxError);
    }
  }
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Easel boundary-aware reconstruction: frame cost against accuracy"};
  BenchOptions o;
  o.size = 256;
  int volumeSize = 128;
  addBenchOptions(app, o, "noise0,noise10", "noise0 (noise-free), noise10 (10 HU noise)",
                  "easel-bench-boundary");
  app.add_option("--volume", volumeSize, "Phantom edge length in voxels (1 mm)");
  CLI11_PARSE(app, argc, argv);
  applySmoke(o);
  if (o.smoke) {
    o.size = 64;
    volumeSize = 48;
  }
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::fprintf(stderr, "LP_NUM_THREADS=%s, %u hardware threads\n", threads ? threads : "",
               std::thread::hardware_concurrency());
  auto ctx = gl::createHeadlessContext();
  const std::string device = ctx->description();
  GpuRaycaster gpu;
  std::fprintf(stderr, "%-8s %3s %-15s %10s %10s %8s %12s %9s %9s\n", "case", "ft",
               "reconstruction", "gpu ms", "prep ms", "ratio", "band opacity", "rmse", "max err");
  nlohmann::json rows = nlohmann::json::array(), ratios = nlohmann::json::array();
  auto wanted = [&](const std::string& n) {
    return ("," + o.cases + ",").find("," + n + ",") != std::string::npos;
  };
  for (const Case& c : {Case{"noise0", 0.0}, Case{"noise10", 10.0}})
    if (wanted(c.name)) benchCase(o, volumeSize, c, gpu, device, rows, ratios);
  const nlohmann::json doc = {{"bench", "boundary"},
                              {"device", device},
                              {"lp_num_threads", threads ? threads : ""},
                              {"frames", o.frames},
                              {"band_half_width_mm", kBandHalfWidth},
                              {"band_spacing_mm", kBandSpacing},
                              {"rows", rows},
                              {"ratios", ratios}};
  std::printf("%s\n", doc.dump(2).c_str());
  return 0;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_boundary", easel::bench::run, argc, argv);
}
