// The frame cost of distance-based de-emphasis (docs/atlas-roi.md): the torso phantom drawn
// plain and with a spherical region of interest in each de-emphasis mode, on the GPU (median
// dispatch time) and by the CPU reference, with the ratio to the plain frame. The region's
// distances are one more trilinear texture fetch per sample and the opacity correction moves
// from the table to the sample, which is what the ratio measures.
// One JSON object per row on stdout, a table on stderr.
//
//   easel_bench_roi [--size 256] [--volume 128] [--frames 9] [--smoke]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "data/phantom/phantom.h"
#include "renderer/gl/context.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_timing.h"
#include "tf/presets.h"

namespace easel::bench {
namespace {

// |x - c| - 60 mm around a point near the heart, on a 2.5x coarser lattice.
std::shared_ptr<const ScalarGrid> sphereDistance(const Volume& v) {
  const Bounds b = v.worldBounds();
  const glm::dvec3 c = b.centre() + 0.12 * b.extent() * glm::dvec3(1, 0, 0.5);
  const int n = std::max(4, v.dims()[0] * 2 / 5);
  const double step = (b.extent().x + 20.0) / (n - 1);
  const glm::dmat4 m = glm::translate(glm::dmat4(1.0), b.min - glm::dvec3(10.0)) *
                       glm::scale(glm::dmat4(1.0), glm::dvec3(step));
  ScalarGrid g = makeGrid({n, n, n}, m);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        g.at(i, j, k) =
            float(glm::length(glm::dvec3(m * glm::dvec4(i, j, k, 1.0)) - c) - 0.2 * b.extent().x);
  return std::make_shared<const ScalarGrid>(std::move(g));
}

int runBench(int argc, char** argv) {
  CLI::App app{"Easel regions of interest: the frame cost of distance-based de-emphasis"};
  int size = 256, volumeEdge = 128, frames = 9, refSize = 96;
  bool smoke = false;
  app.add_option("--size", size, "GPU image edge in pixels");
  app.add_option("--volume", volumeEdge, "Phantom edge in voxels");
  app.add_option("--frames", frames, "Timed frames per mode (median)");
  app.add_flag("--smoke", smoke, "Tiny sizes, one frame: that it runs");
  CLI11_PARSE(app, argc, argv);
  if (smoke) size = 32, volumeEdge = 24, frames = 1, refSize = 16;
  PhantomOptions po;
  po.dims = {volumeEdge, volumeEdge, volumeEdge};
  po.spacing = glm::dvec3(320.0 / volumeEdge);
  const Volume volume = makePhantom("torso", po);
  const auto distance = sphereDistance(volume);
  auto ctx = gl::createHeadlessContext();
  GpuRaycaster gpu;
  struct Mode {
    const char* name;
    bool roi;
    DeEmphasis mode;
  };
  const Mode modes[] = {{"plain", false, DeEmphasis::Opacity},
                        {"opacity", true, DeEmphasis::Opacity},
                        {"saturation", true, DeEmphasis::Saturation},
                        {"both", true, DeEmphasis::Both}};
  auto jobFor = [&](const Mode& m, int px) {
    RenderJob job;
    job.volume = &volume;
    job.settings.width = job.settings.height = px;
    job.settings.shading = true;
    setTransferFunction(job, presetTransferFunction("ct-bone"));
    job.camera = Camera::framing(volume.worldBounds(), {0.3, 1.0, -0.2}, {0, 0, 1}, 35.0);
    if (m.roi) {
      job.roi.distance = distance;
      job.roi.deEmphasis = {40.0, 0.1, m.mode};
    }
    return job;
  };
  std::fprintf(stderr, "%-9s %5s %-10s %10s %8s  %s\n", "renderer", "size", "mode", "median ms",
               "ratio", "variant");
  for (const char* renderer : {"gpu", "reference"}) {
    const bool onGpu = renderer[0] == 'g';
    double plainMs = 0.0;
    for (const Mode& m : modes) {
      const RenderJob job = jobFor(m, onGpu ? size : refSize);
      RaycastStats stats;
      if (onGpu) gpu.render(job, &stats);  // compile and upload outside the timing
      std::vector<double> ms;
      for (int i = 0; i < std::max(1, onGpu ? frames : 3); ++i) {
        if (onGpu) {
          gpu.render(job, &stats);
          ms.push_back(stats.dispatchMilliseconds);
        } else {
          const auto t0 = Clock::now();
          (void)renderReference(job);
          ms.push_back(msSince(t0));
        }
      }
      const double t = median(std::move(ms));
      if (!m.roi) plainMs = t;
      const std::string variant = onGpu ? stats.key.name() : "";
      const nlohmann::json row = {{"bench", "roi-render"},
                                  {"renderer", renderer},
                                  {"size", onGpu ? size : refSize},
                                  {"volume", volumeEdge},
                                  {"mode", m.name},
                                  {"median_ms", t},
                                  {"over_plain", t / plainMs},
                                  {"variant", variant},
                                  {"device", onGpu ? ctx->description() : "cpu"}};
      std::printf("%s\n", row.dump().c_str());
      std::fflush(stdout);
      std::fprintf(stderr, "%-9s %5d %-10s %10.2f %8.3f  %s\n", renderer, onGpu ? size : refSize,
                   m.name, t, t / plainMs, variant.c_str());
    }
  }
  return 0;
}

}  // namespace
}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_roi", easel::bench::runBench, argc, argv);
}
