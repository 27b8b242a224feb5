// Fused multi-volume benchmark: ms per frame of the BSP raycaster, of our brute-force
// all-volumes shader (every box tested at every sample), of image-level intermixing, and of
// VTK 9.1's multi-input vtkGPUVolumeRayCastMapper (vtkMultiVolume) on the same 2, 3 and 4
// volumes in the same run, each image's error against the brute-force CPU reference (same
// step, same rule), and the ratios. One JSON object per case on stdout, a table on stderr.
//
//   easel_bench_fusion [--size 512] [--frames 5] [--smoke] [--no-peer] [--cases phantoms,stroke]
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "data/phantom/phantom.h"
#include "data/statistics.h"
#include "fusion/render/fused_frame.h"
#include "fusion/render/fused_raycaster.h"
#include "fusion/render/fused_reference.h"
#include "fusion/render/image_intermix.h"
#include "renderer/gl/context.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_options.h"
#include "tests/bench/peer_vtk.h"
#include "tests/support/data_root.h"

namespace easel::bench {
namespace {

using Clock = std::chrono::steady_clock;

glm::dmat4 rigid(double degrees, glm::dvec3 axis, glm::dvec3 shift) {
  return glm::translate(glm::dmat4(1.0), shift) *
         glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis));
}

struct BenchScene {
  std::vector<std::unique_ptr<Volume>> volumes;
  std::vector<TransferFunction> tfs;
  std::string description;
};

// Four volumes; the benchmark fuses the first 2, 3 and 4.
BenchScene phantoms(bool smoke) {
  BenchScene s;
  s.description = "torso phantom, high-resolution vessel phantom inside it, partial-volume "
                  "phantom and a second vessel phantom, each rotated";
  const int big = smoke ? 40 : 128, small = smoke ? 32 : 96;
  auto add = [&](const std::string& name, int dims, double spacing, const glm::dmat4& m,
                 TransferFunction tf) {
    PhantomOptions o;
    o.dims = {dims, dims, dims};
    o.spacing = glm::dvec3(spacing);
    o.noiseHU = 0.0;
    Volume v = makePhantom(name, o);
    v.voxelToWorld = m * v.voxelToWorld;
    s.volumes.push_back(std::make_unique<Volume>(std::move(v)));
    s.tfs.push_back(std::move(tf));
  };
  const TransferFunction vesselTf({{100.0, {0.8, 0.1, 0.1, 0.0}},
                                   {200.0, {0.9, 0.2, 0.15, 0.3}},
                                   {450.0, {1.0, 0.9, 0.8, 0.9}}});
  add("torso", big, 256.0 / big, glm::dmat4(1.0),
      TransferFunction({{-200.0, {0.8, 0.5, 0.4, 0.0}},
                        {0.0, {0.9, 0.6, 0.5, 0.01}},
                        {300.0, {1.0, 0.95, 0.85, 0.6}}}));
  add("vessels", small, 48.0 / small, rigid(25.0, {0.1, 0.2, 1.0}, {10.0, -15.0, 5.0}), vesselTf);
  add("partial-volume", small, 64.0 / small, rigid(-15.0, {1.0, 0.0, 0.3}, {-40.0, 10.0, -30.0}),
      TransferFunction({{0.0, {0.2, 0.5, 1.0, 0.0}}, {600.0, {0.3, 0.7, 1.0, 0.2}}}));
  add("vessels", small, 40.0 / small, rigid(70.0, {0.0, 1.0, 0.2}, {-20.0, 20.0, 40.0}), vesselTf);
  return s;
}

// The stroke study: T1, T2, FLAIR with artificial rigid transforms, and a fourth volume (T2
// again, as a later session moved 30 mm up and tilted).
BenchScene stroke(const std::filesystem::path& dir) {
  BenchScene s;
  s.description = "stroke T1, T2, FLAIR (rigidly moved) and T2 of a 'later session'";
  auto add = [&](const char* file, const glm::dmat4& m, TransferFunction tf) {
    Volume v = loadVolume(dir / file);
    v.voxelToWorld = m * v.voxelToWorld;
    s.volumes.push_back(std::make_unique<Volume>(std::move(v)));
    s.tfs.push_back(std::move(tf));
  };
  add("T1.nii.gz", glm::dmat4(1.0),
      TransferFunction({{60.0, {0.8, 0.8, 0.8, 0.0}}, {200.0, {1.0, 1.0, 1.0, 0.05}}}));
  add("T2.nii.gz", rigid(4.0, {0, 0, 1}, {3, -2, 1}),
      TransferFunction({{120.0, {0.1, 0.3, 1.0, 0.0}}, {230.0, {0.3, 0.6, 1.0, 0.12}}}));
  add("FLAIR.nii.gz", rigid(-6.0, {1, 0.2, 0}, {-2, 4, 2.5}),
      TransferFunction({{140.0, {1.0, 0.2, 0.1, 0.0}}, {230.0, {1.0, 0.5, 0.2, 0.3}}}));
  add("T2.nii.gz", rigid(12.0, {0.3, 1, 0}, {0, 10, 30}),
      TransferFunction({{150.0, {0.2, 1.0, 0.4, 0.0}}, {230.0, {0.4, 1.0, 0.5, 0.1}}}));
  return s;
}

FusedJob jobFor(const BenchScene& s, int count, int size) {
  FusedJob job;
  job.settings.width = job.settings.height = size;
  job.settings.step = 0.5;
  for (int i = 0; i < count; ++i) {
    FusedVolume v;
    v.volume = s.volumes[std::size_t(i)].get();
    v.name = "volume " + std::to_string(i);
    job.volumes.push_back(v);
    setTransferFunction(job, i, s.tfs[std::size_t(i)]);
  }
  job.camera = defaultFusedCamera(job);
  return job;
}

std::vector<double> timed(int warmup, int frames, const std::function<void()>& frame) {
  for (int i = 0; i < warmup; ++i) frame();
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    frame();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return ms;
}

void addError(nlohmann::json& row, const std::string& who, const Image& img, const Image& ref) {
  const ImageError e = compareImages(img, ref);
  row[who + "_rmse"] = e.rmse;
  row[who + "_max_error"] = e.maxError;
  row[who + "_fraction_over_1_255"] = e.fractionOver1of255;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Easel fused multi-volume benchmark against brute force and VTK 9.1"};
  BenchOptions o;
  addBenchOptions(app, o, "phantoms,stroke", "phantoms, stroke", "easel-bench-fusion");
  CLI11_PARSE(app, argc, argv);
  applySmoke(o);
  const int size = o.size, frames = o.frames, warmup = o.warmup;
  const bool smoke = o.smoke, noPeer = o.noPeer;
  const std::string& workDir = o.workDir;
  const std::string& casesArg = o.cases;
  auto ctx = gl::createHeadlessContext();
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::fprintf(stderr, "device: %s, LP_NUM_THREADS=%s\n", ctx->description().c_str(),
               threads ? threads : "(unset)");
  std::fprintf(stderr, "%-9s %2s %7s %9s %9s %9s %9s %8s %8s %10s %10s %10s\n", "case", "n",
               "regions", "bsp ms", "brute ms", "image ms", "vtk ms", "brute/b", "vtk/b",
               "bsp rmse", "image rmse", "vtk rmse");
  int failures = 0;
  std::stringstream list(casesArg);
  std::string name;
  while (std::getline(list, name, ',')) {
    BenchScene scene;
    if (name == "phantoms") {
      scene = phantoms(smoke);
    } else if (name == "stroke") {
      const auto dir = test::dataRoot() / "mr-multicontrast-stroke";
      if (!std::filesystem::exists(dir)) {
        std::fprintf(stderr, "stroke skipped: %s not found (set EASEL_DATA_DIR)\n",
                     dir.string().c_str());
        if (test::runningInCi()) ++failures;
        continue;
      }
      scene = stroke(dir);
    } else {
      throw Error("unknown benchmark case '" + name + "' (known: phantoms, stroke)");
    }
    for (int n = 2; n <= 4; ++n) {
      const FusedJob job = jobFor(scene, n, size);
      FusedRaycaster gpu;
      ImageIntermixer mixer;
      FusedStats st, brute;
      Image bspImage, bruteImage, mixImage;
      const auto bspMs = timed(warmup, frames, [&] { bspImage = gpu.render(job, &st); });
      const auto bruteMs = timed(warmup, frames, [&] {
        bruteImage = gpu.render(job, &brute, FusionMode::BruteForce);
      });
      const auto mixMs = timed(warmup, frames, [&] { mixImage = mixer.render(job); });
      const Image ref = renderFusedReference(job);
      // Beside the peer's image, for looking at what the error figures measure.
      std::filesystem::create_directories(workDir);
      const std::string stem = (std::filesystem::path(workDir) / (name + "-" + std::to_string(n))).string();
      writeImage(bspImage, stem + ".bsp.png");
      writeImage(mixImage, stem + ".image-level.png");
      writeImage(ref, stem + ".reference.png");
      nlohmann::json row = {{"case", name},
                            {"description", scene.description},
                            {"volumes", n},
                            {"size", {size, size}},
                            {"step", job.settings.step},
                            {"world_step_mm", job.worldStep()},
                            {"regions", st.regions},
                            {"variant", st.key.name()},
                            {"bsp_median_ms", median(bspMs)},
                            {"bsp_frame_ms", bspMs},
                            {"bsp_dispatch_ms", st.dispatchMilliseconds},
                            {"bsp_samples", st.samples},
                            {"brute_force_median_ms", median(bruteMs)},
                            {"brute_force_samples", brute.samples},
                            {"image_level_median_ms", median(mixMs)},
                            {"ratio_brute_force_over_bsp", median(bruteMs) / median(bspMs)},
                            {"device", ctx->description()},
                            {"lp_num_threads", threads ? threads : ""}};
      addError(row, "bsp", bspImage, ref);
      addError(row, "brute_force", bruteImage, ref);
      addError(row, "image_level", mixImage, ref);
      double vtkMs = 0.0, vtkRmse = -1.0;
      if (!noPeer) {
        std::vector<RenderJob> jobs;
        for (int i = 0; i < n; ++i) jobs.push_back(job.volumeJob(i));
        std::vector<const RenderJob*> pointers;
        for (const RenderJob& j : jobs) pointers.push_back(&j);
        const PeerResult peer = runVtkMultiPeer(pointers, workDir, name + "-" + std::to_string(n),
                                                frames, std::max(warmup, 1));
        if (!peer.ran) {
          row["vtk_error"] = peer.error;
          std::fprintf(stderr, "%s\n", peer.error.c_str());
          ++failures;
        } else {
          vtkMs = peer.medianMs;
          row["vtk_median_ms"] = peer.medianMs;
          row["vtk_renderer"] = peer.renderer;
          row["ratio_vtk_over_bsp"] = peer.medianMs / median(bspMs);
          addError(row, "vtk", peer.image, ref);
          vtkRmse = row["vtk_rmse"].get<double>();
        }
      }
      std::printf("%s\n", row.dump().c_str());
      std::fflush(stdout);
      std::fprintf(stderr, "%-9s %2d %7d %9.1f %9.1f %9.1f %9.1f %8.2f %8.2f %10.2e %10.2e %10.2e\n",
                   name.c_str(), n, st.regions, median(bspMs), median(bruteMs), median(mixMs),
                   vtkMs, median(bruteMs) / median(bspMs), vtkMs > 0 ? vtkMs / median(bspMs) : 0.0,
                   row["bsp_rmse"].get<double>(), row["image_level_rmse"].get<double>(), vtkRmse);
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_fusion", easel::bench::run, argc, argv);
}
