// Vesselness benchmark (classify/vesselness.h): multi-scale Sato (ITK's measure) for 3 and 5
// scales from sigma1 (default 1 mm, so 5 scales reach 4 mm) on the CTA aorta crop and a 256^3
// volume (the bonsai; a vessel phantom of that size when the shared data is absent), with one
// thread and with all, beside scikit-image's skimage.filters.sato on the same physical values
// and scales in the same run (tests/peers/skimage_sato.py, its filter time alone).
// One JSON object per row on stdout, a table on stderr.
//
//   easel_bench_vesselness [--frames 3] [--cases cta,bonsai] [--sigma1 1.0] [--no-peer]
//                          [--smoke]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "classify/vesselness.h"
#include "data/io/load_volume.h"
#include "data/phantom/phantom.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_options.h"
#include "tests/support/data_root.h"
#include "tests/bench/bench_timing.h"

namespace easel::bench {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name;
  ScalarGrid grid;
};

ScalarGrid vesselPhantom(std::array<int, 3> dims) {
  PhantomOptions p;
  p.dims = dims;
  p.noiseHU = 10.0;
  return physicalValues(makePhantom("vessels", p));
}

std::vector<Case> casesFor(const BenchOptions& o) {
  std::vector<Case> cases;
  if (o.smoke) {
    cases.push_back({"vessels-phantom-32^3", vesselPhantom({32, 32, 32})});
    return cases;
  }
  auto wanted = [&](const std::string& n) {
    return ("," + o.cases + ",").find("," + n + ",") != std::string::npos;
  };
  auto fromData = [&](const char* rel, const std::string& name, std::array<int, 3> standIn) {
    const fs::path p = test::dataRoot() / rel;
    if (fs::exists(p)) {
      cases.push_back({name, physicalValues(loadVolume(p))});
    } else {
      std::fprintf(stderr, "%s not found: a vessel phantom of %dx%dx%d instead\n",
                   p.string().c_str(), standIn[0], standIn[1], standIn[2]);
      cases.push_back({"vessels-phantom", vesselPhantom(standIn)});
    }
  };
  if (wanted("cta"))
    fromData("cta-aorta-chest-totalseg/aorta_crop/ct_cropped.nii.gz", "cta-aorta-crop",
             {120, 126, 164});
  if (wanted("bonsai")) fromData("vr-bonsai-opensci/bonsai.nii.gz", "bonsai", {256, 256, 256});
  return cases;
}

struct PeerResult {
  double ms = -1.0;
  double maxRssBytes = -1.0;
  std::string error;
};

PeerResult runPeer(const ScalarGrid& g, const std::vector<double>& sigmasVoxels,
                   const fs::path& work, int frames) {
  PeerResult r;
  fs::create_directories(work);
  const fs::path raw = work / "volume.f32", json = work / "peer.json", log = work / "peer.log";
  {
    std::ofstream f(raw, std::ios::binary);
    f.write(reinterpret_cast<const char*>(g.v.data()), std::streamsize(g.count() * sizeof(float)));
  }
  std::ostringstream cmd;
  cmd << "/usr/bin/python3 '" << (test::sourceRoot() / "tests/peers/skimage_sato.py").string()
      << "' --raw '" << raw.string() << "' --dims " << g.dims[0] << ' ' << g.dims[1] << ' '
      << g.dims[2] << " --sigmas";
  for (double s : sigmasVoxels) cmd << ' ' << s;
  cmd << " --frames " << frames << " --out-json '" << json.string() << "' 2> '" << log.string()
      << "'";
  const int status = std::system(cmd.str().c_str());
  fs::remove(raw);
  if (status != 0) {
    r.error = "peer failed (status " + std::to_string(status) + "), see " + log.string();
    return r;
  }
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(json));
  r.ms = j.at("median_ms").get<double>();
  r.maxRssBytes = j.at("max_rss_bytes").get<double>();
  return r;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Easel vesselness (Sato) against scikit-image"};
  BenchOptions o;
  addBenchOptions(app, o, "cta,bonsai", "cta, bonsai", "easel-bench-vesselness");
  o.frames = 3;
  double sigma1 = 1.0;
  int peerFrames = 1;
  app.add_option("--sigma1", sigma1, "Smallest scale in mm; scales grow by sqrt(2)");
  app.add_option("--peer-frames", peerFrames, "Timed runs of the (slow) peer per row");
  CLI11_PARSE(app, argc, argv);
  applySmoke(o);
  const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));
  std::fprintf(stderr, "%d hardware threads; sigma1 %.2f mm\n", hardware, sigma1);
  std::fprintf(stderr, "%-22s %-12s %6s %7s %10s %10s %8s %12s %12s\n", "case", "dims", "scales",
               "threads", "easel ms", "peer ms", "ratio", "easel MiB", "peer MiB");
  bool peerFailed = false;
  for (const Case& c : casesFor(o)) {
    const glm::dvec3 spacing = c.grid.spacing();
    const bool isotropic = std::abs(spacing.y - spacing.x) < 1e-6 * spacing.x &&
                           std::abs(spacing.z - spacing.x) < 1e-6 * spacing.x;
    for (int scales : {3, 5}) {
      VesselnessOptions v;
      v.sigma1 = sigma1;
      v.scales = scales;
      const std::vector<double> sigmas = v.sigmas();
      PeerResult peer;
      if (!o.noPeer) {
        if (isotropic) {
          std::vector<double> voxels;
          for (double s : sigmas) voxels.push_back(s / spacing.x);
          peer = runPeer(c.grid, voxels, fs::path(o.workDir), o.smoke ? 1 : peerFrames);
        } else {
          peer.error = "skimage's sato takes one sigma in voxels: needs isotropic spacing";
        }
        peerFailed = peerFailed || !peer.error.empty();
      }
      std::vector<int> threadCounts = {1};
      if (hardware > 1) threadCounts.push_back(hardware);
      for (int threads : threadCounts) {
        v.threads = threads;
        float peak = 0.0f;
        const double ms = medianMs(o.frames, [&] {
          const ScalarGrid r = vesselness(c.grid, v);
          peak = *std::max_element(r.v.begin(), r.v.end());
        });
        // Input and output grids, and nine double slice buffers per thread.
        const double plane = double(c.grid.dims[0]) * c.grid.dims[1];
        const double bytes = 2.0 * 4.0 * double(c.grid.count()) + threads * 9.0 * 8.0 * plane;
        nlohmann::json row = {{"bench", "vesselness"},
                              {"case", c.name},
                              {"dims", c.grid.dims},
                              {"spacing_mm", {spacing.x, spacing.y, spacing.z}},
                              {"measure", vesselnessMeasureName(v.measure)},
                              {"scales", scales},
                              {"sigmas_mm", sigmas},
                              {"threads", threads},
                              {"hardware_threads", hardware},
                              {"frames", std::max(1, o.frames)},
                              {"easel_ms", ms},
                              {"easel_peak_response", peak},
                              {"easel_bytes_estimate", bytes}};
        if (!o.noPeer) {
          if (peer.error.empty()) {
            row["peer"] = "skimage.filters.sato";
            row["peer_ms"] = peer.ms;
            row["ratio"] = peer.ms / ms;  // skimage time / Easel time
            row["peer_max_rss_bytes"] = peer.maxRssBytes;
          } else {
            row["peer_error"] = peer.error;
          }
        }
        std::printf("%s\n", row.dump().c_str());
        std::fflush(stdout);
        char dims[32];
        std::snprintf(dims, sizeof dims, "%dx%dx%d", c.grid.dims[0], c.grid.dims[1],
                      c.grid.dims[2]);
        char peerMs[32] = "-", ratio[32] = "-", peerMiB[32] = "-";
        if (peer.ms > 0) {
          std::snprintf(peerMs, sizeof peerMs, "%.1f", peer.ms);
          std::snprintf(ratio, sizeof ratio, "%.2f", peer.ms / ms);
          std::snprintf(peerMiB, sizeof peerMiB, "%.1f", peer.maxRssBytes / 1048576.0);
        }
        std::fprintf(stderr, "%-22s %-12s %6d %7d %10.1f %10s %8s %12.1f %12s\n", c.name.c_str(),
                     dims, scales, threads, ms, peerMs, ratio, bytes / 1048576.0, peerMiB);
      }
    }
  }
  return peerFailed ? 1 : 0;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_vesselness", easel::bench::run, argc, argv);
}
