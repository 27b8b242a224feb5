// Raycasting benchmark: ms per frame of Easel's GPU raycaster and of VTK 9.1's
// vtkGPUVolumeRayCastMapper on the same volume, TF, camera and step, in the same run, with each
// image's error against the CPU reference (unshaded: VTK's and Easel's shading models differ).
// Prints one JSON object per case on stdout and a summary table on stderr.
//
//   easel_bench_raycast [--size 512] [--frames 5] [--smoke] [--no-peer] [--cases bonsai,cta]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "data/error.h"
#include "data/phantom/phantom.h"
#include "data/statistics.h"
#include "renderer/frame_setup.h"
#include "renderer/gl/context.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_options.h"
#include "tests/bench/peer_vtk.h"
#include "tests/support/data_root.h"

namespace easel::bench {
namespace {

struct Case {
  std::string name;
  std::string file;    // under the data root; empty for a phantom
  std::string phantom;
  std::string preset;
};

const std::vector<Case>& allCases() {
  static const std::vector<Case> cases = {
      {"bonsai", "vr-bonsai-opensci/bonsai.nii.gz", "", "ramp"},
      {"cta", "cta-aorta-chest-totalseg/aorta_crop/ct_cropped.nii.gz", "", "ct-vessels"},
      {"phantom", "", "torso", "ct-soft-tissue"},
  };
  return cases;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Easel raycasting benchmark against VTK 9.1"};
  BenchOptions o;
  addBenchOptions(app, o, "bonsai,cta", "bonsai, cta, phantom", "easel-bench");
  bool noSkip = false;
  app.add_flag("--no-skip", noSkip, "Time Easel without empty-space skipping");
  CLI11_PARSE(app, argc, argv);
  applySmoke(o);
  const int size = o.size, frames = o.frames, warmup = o.warmup;
  const bool smoke = o.smoke, noPeer = o.noPeer;
  const std::string& workDir = o.workDir;
  const std::string& casesArg = o.cases;

  auto ctx = gl::createHeadlessContext();
  GpuRaycaster gpu;
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::fprintf(stderr, "device: %s, LP_NUM_THREADS=%s\n", ctx->description().c_str(),
               threads ? threads : "(unset)");
  std::fprintf(stderr, "%-8s %-7s %10s %10s %7s %11s %11s %9s\n", "case", "shading", "easel ms",
               "vtk ms", "ratio", "easel rmse", "vtk rmse", "skip x");

  std::stringstream list(casesArg);
  std::string caseName;
  int failures = 0;
  while (std::getline(list, caseName, ',')) {
    auto it = std::find_if(allCases().begin(), allCases().end(),
                           [&](const Case& c) { return c.name == caseName; });
    if (it == allCases().end()) throw Error("unknown benchmark case '" + caseName + "'");
    Scene scene;
    VolumeEntry e;
    if (!it->phantom.empty()) {
      e.phantom = it->phantom;
      if (smoke) e.phantomOptions.dims = {48, 48, 48};
    } else {
      e.file = (test::dataRoot() / it->file).string();
      if (!std::filesystem::exists(e.file)) {
        std::fprintf(stderr, "%-8s skipped: %s not found (set EASEL_DATA_DIR)\n",
                     it->name.c_str(), e.file.c_str());
        if (test::runningInCi()) ++failures;
        continue;
      }
    }
    e.transferFunction = it->preset;
    scene.volumes.push_back(e);
    scene.render.width = scene.render.height = size;
    scene.render.step = 0.5;
    scene.render.emptySpaceSkipping = !noSkip;
    Frame frame = prepareFrame(scene);

    for (bool shading : {false, true}) {
      RenderJob job = frame.job;
      job.settings.shading = shading;
      RaycastStats stats;
      for (int i = 0; i < warmup; ++i) gpu.render(job, &stats);
      std::vector<double> ms, dispatchMs;
      Image ours;
      for (int i = 0; i < frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        ours = gpu.render(job, &stats);
        ms.push_back(std::chrono::duration<double, std::milli>(
                         std::chrono::steady_clock::now() - t0).count());
        dispatchMs.push_back(stats.dispatchMilliseconds);
      }
      RenderJob unskipped = job;
      unskipped.settings.emptySpaceSkipping = false;
      RaycastStats full;
      gpu.render(unskipped, &full);

      nlohmann::json row = {{"case", it->name},
                            {"volume", frame.volume->source},
                            {"size", {size, size}},
                            {"step_voxels", job.settings.step},
                            {"shading", shading},
                            {"easel_median_ms", median(ms)},
                            {"easel_frame_ms", ms},
                            {"easel_dispatch_median_ms", median(dispatchMs)},
                            {"easel_samples", stats.samples},
                            {"occupied_brick_fraction", stats.occupiedBrickFraction},
                            {"easel_samples_without_skipping", full.samples},
                            {"device", ctx->description()},
                            {"lp_num_threads", threads ? threads : ""}};
      // Errors are measured unshaded only, against the reference in VTK's optical model:
      // same TF, opacity unit distance, world step, trilinear, early termination 1 - 1/255.
      Image reference;
      if (!shading) {
        reference = renderReference(job);
        const ImageError err = compareImages(ours, reference);
        row["easel_rmse"] = err.rmse;
        row["easel_max_error"] = err.maxError;
        row["easel_fraction_over_1_255"] = err.fractionOver1of255;
      }
      double vtkMs = 0.0, vtkRmse = -1.0;
      if (!noPeer) {
        const PeerResult peer =
            runVtkPeer(job, workDir,
                       it->name + (shading ? "-shaded" : ""), frames, std::max(warmup, 1));
        if (!peer.ran) {
          row["vtk_error"] = peer.error;
          std::fprintf(stderr, "%s\n", peer.error.c_str());
          ++failures;
        } else {
          vtkMs = peer.medianMs;
          row["vtk_median_ms"] = peer.medianMs;
          row["vtk_renderer"] = peer.renderer;
          row["ratio_vtk_over_easel"] = peer.medianMs / median(ms);
          if (!shading) {
            const ImageError err = compareImages(peer.image, reference);
            vtkRmse = err.rmse;
            row["vtk_rmse"] = err.rmse;
            row["vtk_max_error"] = err.maxError;
            row["vtk_fraction_over_1_255"] = err.fractionOver1of255;
          }
        }
      }
      std::printf("%s\n", row.dump().c_str());
      std::fflush(stdout);
      std::fprintf(stderr, "%-8s %-7s %10.1f %10.1f %7.2f %11.2e %11.2e %9.2f\n",
                   it->name.c_str(), shading ? "on" : "off", median(ms), vtkMs,
                   vtkMs > 0 ? vtkMs / median(ms) : 0.0,
                   shading ? -1.0 : row["easel_rmse"].get<double>(), vtkRmse,
                   double(full.samples) / double(std::max<std::uint64_t>(stats.samples, 1)));
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_raycast", easel::bench::run, argc, argv);
}
