// Exact Euclidean distance transforms (classify/distance_transform.h) against VTK 9.1's
// vtkImageEuclideanDistance (Saito, tests/peers/vtk_distance.py) in the same run: time, the
// ratio, and the largest difference of the distances (both are exact, so it should be float
// rounding). Cases: a ball on an anisotropic 128^3 grid, and the union of the Julich-Brain V1
// labels on the atlas's full grid (skipped with a note without the shared data).
// One JSON object per row on stdout, a table on stderr.
//
//   easel_bench_distance [--frames 3] [--smoke]
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "classify/distance_transform.h"
#include "data/io/load_volume.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_timing.h"
#include "tests/support/data_root.h"

namespace easel::bench {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name;
  std::array<int, 3> dims;
  glm::dvec3 spacing;
  std::vector<std::uint8_t> mask;
};

Case ball(int n) {
  Case c{"ball", {n, n, n}, {1.0, 1.0, 2.0}, {}};
  c.mask.resize(std::size_t(n) * n * n);
  const glm::dvec3 centre = 0.5 * glm::dvec3(n - 1) * c.spacing;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        c.mask[(std::size_t(k) * n + j) * n + i] =
            glm::length(glm::dvec3(i, j, k) * c.spacing - centre) < 0.25 * n ? 1 : 0;
  return c;
}

struct Peer {
  double ms = -1.0;
  std::vector<float> distance;
  std::string error;
};

Peer runPeer(const Case& c, const fs::path& work, int frames) {
  Peer r;
  fs::create_directories(work);
  const fs::path raw = work / "mask.u8", out = work / "d.f32", json = work / "peer.json",
                 log = work / "peer.log";
  std::ofstream(raw, std::ios::binary)
      .write(reinterpret_cast<const char*>(c.mask.data()), std::streamsize(c.mask.size()));
  std::ostringstream cmd;
  cmd << "/usr/bin/python3 '" << (test::sourceRoot() / "tests/peers/vtk_distance.py").string()
      << "' --raw '" << raw.string() << "' --dims " << c.dims[0] << ' ' << c.dims[1] << ' '
      << c.dims[2] << " --spacing " << c.spacing.x << ' ' << c.spacing.y << ' ' << c.spacing.z
      << " --frames " << frames << " --out-raw '" << out.string() << "' --out-json '"
      << json.string() << "' 2> '" << log.string() << "'";
  if (const int status = std::system(cmd.str().c_str()); status != 0) {
    r.error = "peer failed (status " + std::to_string(status) + "), see " + log.string();
    return r;
  }
  r.ms = nlohmann::json::parse(std::ifstream(json)).at("median_ms").get<double>();
  r.distance.resize(c.mask.size());
  std::ifstream(out, std::ios::binary)
      .read(reinterpret_cast<char*>(r.distance.data()),
            std::streamsize(r.distance.size() * sizeof(float)));
  fs::remove(raw);
  fs::remove(out);
  return r;
}

int runBench(int argc, char** argv) {
  CLI::App app{"Easel exact distance transform against VTK's vtkImageEuclideanDistance"};
  int frames = 3, size = 128;
  bool smoke = false;
  app.add_option("--frames", frames, "Timed runs per row (median)");
  app.add_option("--size", size, "Edge of the ball case in voxels");
  app.add_flag("--smoke", smoke, "A 16^3 ball, one run: that it runs");
  CLI11_PARSE(app, argc, argv);
  if (smoke) frames = 1, size = 16;
  std::vector<Case> cases{ball(size)};
  const fs::path lh = test::dataRoot() / "atlas-julich-icbm2009/JulichBrainAtlas31_LH.nii.gz";
  if (!smoke && fs::exists(lh)) {
    const Volume labels = loadVolume(lh);
    Case v1{"julich-v1-lh", labels.dims(), labels.spacing(), {}};
    v1.mask.resize(labels.voxelCount());
    // Label 91 is "Area hOc1 (V1, 17, CalcS)" in Julich.json.
    for (std::size_t i = 0; i < v1.mask.size(); ++i)
      v1.mask[i] = labels.as<std::uint8_t>()[i] == 91 ? 1 : 0;
    cases.push_back(std::move(v1));
  } else if (!smoke) {
    std::fprintf(stderr, "%s not found: the atlas case is skipped\n", lh.string().c_str());
  }
  std::fprintf(stderr, "%-14s %-12s %10s %10s %8s %14s\n", "case", "dims", "easel ms", "vtk ms",
               "ratio", "max |diff| mm");
  const fs::path work = fs::temp_directory_path() / "easel-bench-distance";
  for (const Case& c : cases) {
    std::vector<double> squared;
    const double ms =
        medianMs(frames, [&] { squared = squaredDistanceToMask(c.mask, c.dims, c.spacing); });
    const Peer peer = runPeer(c, work, frames);
    double worst = -1.0;
    if (peer.error.empty()) {
      worst = 0.0;
      for (std::size_t i = 0; i < squared.size(); ++i)
        worst = std::max(worst, std::abs(std::sqrt(squared[i]) - double(peer.distance[i])));
    }
    const std::string dims = std::to_string(c.dims[0]) + "x" + std::to_string(c.dims[1]) + "x" +
                             std::to_string(c.dims[2]);
    nlohmann::json row = {{"bench", "distance"}, {"case", c.name},    {"dims", dims},
                          {"easel_ms", ms},      {"vtk_ms", peer.ms}, {"max_diff_mm", worst}};
    if (peer.error.empty())
      row["vtk_over_easel"] = peer.ms / ms;
    else
      row["peer_error"] = peer.error;
    std::printf("%s\n", row.dump().c_str());
    std::fflush(stdout);
    std::fprintf(stderr, "%-14s %-12s %10.1f %10.1f %8.2f %14.2e  %s\n", c.name.c_str(),
                 dims.c_str(), ms, peer.ms, peer.error.empty() ? peer.ms / ms : 0.0, worst,
                 peer.error.c_str());
    if (!peer.error.empty()) return 1;
  }
  return 0;
}

}  // namespace
}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_distance", easel::bench::runBench, argc, argv);
}
