// Spatial-conditions benchmark (docs/spatial-conditions.md, docs/benchmarks.md):
//  - "nmd" rows: neighbourhood meta-data of one material for block sizes 4/8/16, with and
//    without half overlap, on a 256^3 and a 512x512x90 volume (the air-pocket phantom at those
//    sizes; the head-neck CT when the shared data is there): Easel's time (probabilities,
//    block averages, quantisation), its memory against 16^2-bin local histograms, and SciPy's
//    uniform_filter on the same probabilities in the same run (time ratio, largest difference).
//  - "render" rows: frame time of 0, 1, 2 and 4 rules on the air-pocket phantom, through tables
//    (the 1D table, or the conditioned function's group tables) and per-widget (analytic)
//    evaluation, with the ratio to the plain table frame beside each.
// One JSON object per row on stdout, a table on stderr.
//
//   easel_bench_nmd [--size 512] [--frames 5] [--cases ...] [--no-peer] [--smoke]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "classify/nmd_cache.h"
#include "classify/nmd_encoder.h"
#include "data/io/load_volume.h"
#include "data/phantom/phantom.h"
#include "renderer/frame_setup.h"
#include "renderer/gl/context.h"
#include "renderer/quality/quality_ladder.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_options.h"
#include "tests/classify/conditions_test_util.h"
#include "tests/support/data_root.h"
#include "tf/spatial_rules.h"
#include "tests/bench/bench_timing.h"

namespace easel::bench {
namespace {

namespace fs = std::filesystem;

TransferFunction benchTf() {
  return TransferFunction(
      {test::labelled(WidgetShape::Trapezoid, {-1100, -1050, -930, -880}, {0.35, 0.75, 1.0}, 0.1,
                      "air"),
       test::labelled(WidgetShape::Trapezoid, {-150, -110, -90, -50}, {0.9, 0.8, 0.4}, 0.01, "fat"),
       test::labelled(WidgetShape::Gaussian, {40, 30, 0, 0}, {0.9, 0.65, 0.55}, 0.01,
                      "soft-tissue"),
       test::labelled(WidgetShape::Trapezoid, {150, 250, 500, 700}, {0.9, 0.15, 0.1}, 0.08,
                      "blood")},
      CombineRule::MaxOpacity, "nmd-bench");
}

struct Case {
  std::string name;
  Volume volume;
};

std::vector<Case> volumesFor(const BenchOptions& o) {
  std::vector<Case> cases;
  auto wanted = [&](const std::string& n) {
    return ("," + o.cases + ",").find("," + n + ",") != std::string::npos;
  };
  auto phantom = [](std::array<int, 3> dims) {
    PhantomOptions p;
    p.dims = dims;
    p.noiseHU = 10.0;
    return makePhantom("air-pockets", p);
  };
  if (o.smoke) {
    cases.push_back({"phantom-32", phantom({32, 32, 32})});
    return cases;
  }
  if (wanted("phantom256")) cases.push_back({"air-pockets-256^3", phantom({256, 256, 256})});
  if (wanted("phantom512x90")) cases.push_back({"air-pockets-512x512x90", phantom({512, 512, 90})});
  if (wanted("cerr")) {
    const fs::path dir = test::dataRoot() / "ct-dicom-headneck-cerr";
    if (fs::exists(dir)) {
      for (const auto& e : fs::directory_iterator(dir))
        if (e.is_directory()) {
          cases.push_back({"headneck-ct-511x511x90", loadVolume(e.path().string())});
          break;
        }
    } else {
      std::fprintf(stderr, "skipping cerr: %s not found\n", dir.string().c_str());
    }
  }
  return cases;
}

struct PeerResult {
  double ms = -1.0;
  double maxDifference = -1.0;
  std::string error;
};

PeerResult runPeer(const std::vector<float>& p, const NmdGrid& grid,
                   const std::vector<double>& ours, const fs::path& work, int frames) {
  PeerResult r;
  fs::create_directories(work);
  const fs::path raw = work / "p.f32", out = work / "blocks.f64", json = work / "peer.json";
  {
    std::ofstream f(raw, std::ios::binary);
    f.write(reinterpret_cast<const char*>(p.data()), std::streamsize(p.size() * sizeof(float)));
  }
  std::ostringstream cmd;
  cmd << "/usr/bin/python3 '" << (test::sourceRoot() / "tests/peers/nmd_box_filter.py").string()
      << "' --raw '" << raw.string() << "' --dims " << grid.volumeDims[0] << ' '
      << grid.volumeDims[1] << ' ' << grid.volumeDims[2] << " --block " << grid.options.blockSize
      << " --stride " << grid.options.stride() << " --out-raw '" << out.string() << "' --out-json '"
      << json.string() << "' --frames " << frames << " 2> '" << (work / "peer.log").string() << "'";
  if (std::system(cmd.str().c_str()) != 0) {
    r.error = "peer failed, see " + (work / "peer.log").string();
    return r;
  }
  r.ms = nlohmann::json::parse(std::ifstream(json)).at("median_ms").get<double>();
  std::vector<double> theirs(ours.size());
  std::ifstream f(out, std::ios::binary);
  f.read(reinterpret_cast<char*>(theirs.data()), std::streamsize(theirs.size() * sizeof(double)));
  if (!f) {
    r.error = "peer wrote fewer block averages than Easel has";
    return r;
  }
  r.maxDifference = 0.0;
  for (std::size_t i = 0; i < ours.size(); ++i)
    r.maxDifference = std::max(r.maxDifference, std::abs(ours[i] - theirs[i]));
  fs::remove(raw);
  return r;
}

void benchNmd(const BenchOptions& o) {
  const TransferFunction tf = benchTf();
  const MaterialClassifiers classifiers(tf);
  std::fprintf(stderr, "%-24s %5s %7s %12s %9s %9s %9s %11s %9s %8s %9s\n", "volume", "block",
               "overlap", "blocks", "prob ms", "avg ms", "total ms", "nmd bytes", "peer ms",
               "ratio", "max diff");
  for (Case& c : volumesFor(o)) {
    const std::vector<float> p = materialProbabilities(c.volume, classifiers, "blood");
    const double probMs =
        medianMs(o.frames, [&] { (void)materialProbabilities(c.volume, classifiers, "blood"); });
    for (int block : {4, 8, 16})
      for (bool overlap : {false, true}) {
        const NmdGrid grid = NmdGrid::forVolume(c.volume.dims(), {block, overlap});
        std::vector<double> averages;
        const double avgMs = medianMs(o.frames, [&] { averages = blockAverages(p, grid); });
        const double quantMs = medianMs(o.frames, [&] { (void)quantiseNmd(averages); });
        const std::size_t bytes = grid.blockCount();
        nlohmann::json row = {{"bench", "nmd"},
                              {"volume", c.name},
                              {"dims", c.volume.dims()},
                              {"block", block},
                              {"overlap", overlap},
                              {"blocks", grid.dims},
                              {"materials", 1},
                              {"probabilities_ms", probMs},
                              {"block_average_ms", avgMs},
                              {"quantise_ms", quantMs},
                              {"total_ms", probMs + avgMs + quantMs},
                              {"nmd_bytes_per_material", bytes},
                              {"histogram_16x16_bytes_per_material", bytes * 256}};
        PeerResult peer;
        if (!o.noPeer) {
          peer = runPeer(p, grid, averages, fs::path(o.workDir) / "nmd", o.frames);
          if (peer.error.empty()) {
            row["peer"] = "scipy.ndimage.uniform_filter";
            row["peer_ms"] = peer.ms;
            row["peer_over_easel_block_average"] = peer.ms / avgMs;
            row["peer_max_difference"] = peer.maxDifference;
          } else {
            row["peer_error"] = peer.error;
          }
        }
        std::printf("%s\n", row.dump().c_str());
        std::fprintf(stderr,
                     "%-24s %5d %7s %4dx%3dx%3d %9.1f %9.1f %9.1f %11zu %9.1f %8.2f %9.1e\n",
                     c.name.c_str(), block, overlap ? "half" : "no", grid.dims[0], grid.dims[1],
                     grid.dims[2], probMs, avgMs, probMs + avgMs + quantMs, bytes, peer.ms,
                     peer.ms > 0 ? peer.ms / avgMs : 0.0, peer.maxDifference);
        std::fflush(stdout);
      }
  }
}

void benchRender(const BenchOptions& o) {
  auto ctx = gl::createHeadlessContext();
  const std::string device = ctx->description();
  Scene scene;
  VolumeEntry e;
  e.phantom = "air-pockets";
  e.phantomOptions.dims =
      o.smoke ? std::array<int, 3>{32, 32, 32} : std::array<int, 3>{128, 128, 128};
  e.phantomOptions.noiseHU = 10.0;
  scene.volumes.push_back(e);
  scene.render.width = scene.render.height = o.size;
  // Skipping as by default: the plain function fills every brick with outer air (so the frame
  // runs without it), conditions empty the bricks the NMD shows cannot meet them.
  Frame frame = prepareFrame(scene);
  const TransferFunction tf = benchTf();
  const std::vector<std::string> rules = {"air near blood", "soft-tissue not near air",
                                          "blood not inside air", "fat near soft-tissue"};
  GpuRaycaster gpu;
  std::fprintf(stderr, "%-6s %-9s %10s %8s  %s\n", "rules", "eval", "gpu ms", "ratio", "variant");
  double plainMs = 0.0;
  auto report = [&](int n, const char* eval, double ms, const std::string& variant) {
    if (plainMs == 0.0) plainMs = ms;
    const nlohmann::json row = {{"bench", "render"},   {"rules", n},
                                {"evaluation", eval},  {"size", o.size},
                                {"gpu_median_ms", ms}, {"over_plain_table", ms / plainMs},
                                {"variant", variant},  {"device", device}};
    std::printf("%s\n", row.dump().c_str());
    std::fprintf(stderr, "%-6d %-9s %10.1f %8.2f  %s\n", n, eval, ms, ms / plainMs,
                 variant.c_str());
    std::fflush(stdout);
  };
  for (TfEvaluation eval : {TfEvaluation::Table, TfEvaluation::Analytic}) {
    frame.job.settings.tfEvaluation = eval;
    frame.transferFunction = tf;
    setSpatialConditions(frame, {});
    const TimedFrame t = timeFrames(gpu, frame.job, o.frames);
    report(0, eval == TfEvaluation::Table ? "table" : "analytic", t.milliseconds, t.variant);
  }
  for (int n : {1, 2, 4})
    for (TfEvaluation eval : {TfEvaluation::Table, TfEvaluation::Analytic}) {
      SpatialConditions c;
      for (int i = 0; i < n; ++i)
        c.rules.push_back(parseSpatialRule(rules[std::size_t(i)], tf.labels(), "bench"));
      frame.job.settings.tfEvaluation = eval;
      setSpatialConditions(frame, c);
      const TimedFrame t = timeFrames(gpu, frame.job, o.frames);
      report(n, eval == TfEvaluation::Table ? "tables" : "analytic", t.milliseconds, t.variant);
    }
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Easel neighbourhood meta-data and spatial-condition cost"};
  BenchOptions o;
  addBenchOptions(app, o, "phantom256,phantom512x90,cerr,render",
                  "phantom256, phantom512x90, cerr, render", "easel-bench-nmd");
  CLI11_PARSE(app, argc, argv);
  applySmoke(o);
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::fprintf(stderr, "LP_NUM_THREADS=%s, %u hardware threads\n", threads ? threads : "",
               std::thread::hardware_concurrency());
  benchNmd(o);
  if (o.smoke || ("," + o.cases + ",").find(",render,") != std::string::npos) benchRender(o);
  return 0;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_nmd", easel::bench::run, argc, argv);
}
