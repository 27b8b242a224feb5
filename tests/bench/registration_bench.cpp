// Registration benchmark (classify/registration/registration.h): registerImages' time and peak
// memory for Demons and Morphons on
//  - synthetic: a textured head-like object on a size^3 grid (default 128), and
//  - atlas: the ICBM 2009 template's full grid (atlas-julich-icbm2009/ICBM2009asym.nii.gz under
//    the data root; skipped with a note when absent),
// each registered to itself moved by a known transform (a small affine after Gaussian bumps of
// displacement), so the row also gives the transform's error against the truth: the mean and
// largest |T(p) - T_true(p)| over the fixed image's foreground.
// Every case and method runs in a forked child, so that its peak resident set (getrusage
// ru_maxrss) is its own; the row gives the child's resident set before registering too.
// One JSON object per row on stdout, a table on stderr.
//
//   easel_bench_registration [--cases synthetic,atlas] [--methods demons,morphons] [--size 128]
//                            [--threads 0] [--iterations 0] [--smoke]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "classify/registration/registration.h"
#include "classify/registration/registration_grid.h"
#include "classify/scalar_grid.h"
#include "data/io/load_volume.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_timing.h"
#include "tests/support/data_root.h"

namespace easel::bench {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name;
  ScalarGrid moving;       // the image registered (the atlas's role)
  ScalarGrid fixed;        // the moving image pulled through `truth` (the patient's role)
  SpatialTransform truth;  // fixed world -> moving world
  std::vector<std::size_t> foreground;  // fixed voxels the error is measured over
};

double residentMiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return -1.0;
}

double peakMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

// A head-like test object in index units of an n^3 grid: an ellipsoid with a textured inside
// and a few bright and dark lumps (fixed seed).
ScalarGrid syntheticHead(int n) {
  ScalarGrid g = makeGrid({n, n, n}, glm::scale(glm::dmat4(1.0), glm::dvec3(1.0)));
  std::uint64_t s = 2024;
  auto next = [&] {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) / double(1ull << 53);
  };
  struct Lump {
    glm::dvec3 c;
    double a, sigma;
  };
  std::vector<Lump> lumps;
  for (int i = 0; i < 400; ++i)
    lumps.push_back({glm::dvec3(next(), next(), next()) * double(n - 1), next() - 0.3,
                     0.02 * n * (0.5 + next())});
  const glm::dvec3 c(0.5 * (n - 1)), r(0.38 * n, 0.33 * n, 0.3 * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const glm::dvec3 p(i, j, k);
        const double d = (1.0 - glm::length((p - c) / r)) * 0.33 * n;
        const double inside = 1.0 / (1.0 + std::exp(-d / 0.7));
        double tex = 0.0;
        for (const Lump& l : lumps) {
          const glm::dvec3 q = p - l.c;
          const double r2 = glm::dot(q, q), s2 = l.sigma * l.sigma;
          if (r2 < 16.0 * s2) tex += l.a * std::exp(-0.5 * r2 / s2);
        }
        g.at(i, j, k) = float(inside * (0.5 + 0.3 * tex));
      }
  return g;
}

// Gaussian bumps of displacement (mm) on the lattice, at most `peakMm` long.
DisplacementField bumpField(const ScalarGrid& lattice, double peakMm) {
  DisplacementField f = zeroField(lattice.dims, lattice.voxelToWorld);
  const std::array<int, 3>& d = lattice.dims;
  const glm::dvec3 centres[3] = {{0.35, 0.4, 0.5}, {0.65, 0.6, 0.4}, {0.5, 0.3, 0.7}};
  const glm::dvec3 dirs[3] = {glm::normalize(glm::dvec3(1, 0.5, 0)),
                              glm::normalize(glm::dvec3(-0.3, 1, 0.4)),
                              glm::normalize(glm::dvec3(0.2, -0.4, 1))};
  const double sigma = 0.15 * std::min({d[0], d[1], d[2]});
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        glm::dvec3 u(0.0);
        for (int b = 0; b < 3; ++b) {
          const glm::dvec3 q = glm::dvec3(i, j, k) - centres[b] * glm::dvec3(d[0], d[1], d[2]);
          u += dirs[b] * std::exp(-0.5 * glm::dot(q, q) / (sigma * sigma));
        }
        f.u[f.index(i, j, k)] = glm::vec3(peakMm * u);
      }
  return f;
}

Case makeCase(const std::string& name, ScalarGrid moving, double peakMm) {
  Case c;
  c.name = name;
  // The fixed image on the moving one's lattice, moved by a small affine about the centre.
  const std::array<int, 3>& d = moving.dims;
  const glm::dvec3 centre(moving.voxelToWorld *
                          glm::dvec4(0.5 * (d[0] - 1), 0.5 * (d[1] - 1), 0.5 * (d[2] - 1), 1.0));
  c.truth.affine = glm::translate(glm::dmat4(1.0), centre + glm::dvec3(3.0, -2.0, 1.5)) *
                   glm::rotate(glm::dmat4(1.0), glm::radians(4.0), glm::dvec3(0.2, 0.3, 1.0)) *
                   glm::scale(glm::dmat4(1.0), glm::dvec3(1.04, 0.97, 1.0)) *
                   glm::translate(glm::dmat4(1.0), -centre);
  c.truth.field = bumpField(moving, peakMm);
  const float background = *std::min_element(moving.v.begin(), moving.v.end());
  c.fixed = resample(moving, c.truth, moving.dims, moving.voxelToWorld, background);
  const auto [lo, hi] = std::minmax_element(c.fixed.v.begin(), c.fixed.v.end());
  const float threshold = *lo + 0.1f * (*hi - *lo);
  for (std::size_t n = 0; n < c.fixed.count(); n += 7)
    if (c.fixed.v[n] > threshold) c.foreground.push_back(n);
  c.moving = std::move(moving);
  return c;
}

bool loadCase(const std::string& name, int size, bool smoke, Case& c, std::string& note) {
  if (name == "synthetic") {
    const int n = smoke ? 32 : size;
    c = makeCase("synthetic-" + std::to_string(n) + "^3", syntheticHead(n), smoke ? 2.0 : 4.0);
    return true;
  }
  if (name == "atlas") {
    const fs::path p = test::dataRoot() / "atlas-julich-icbm2009/ICBM2009asym.nii.gz";
    if (!fs::exists(p)) {
      note = p.string() + " not found (set EASEL_DATA_DIR)";
      return false;
    }
    c = makeCase("icbm2009-atlas", physicalValues(loadVolume(p)), 4.0);
    return true;
  }
  throw Error("unknown case '" + name + "' (expected synthetic, atlas)");
}

nlohmann::json runOne(const std::string& caseName, RegistrationMethod method, int size, bool smoke,
                      int threads, int iterations, int levelCount) {
  Case c;
  std::string note;
  if (!loadCase(caseName, size, smoke, c, note)) return {{"skipped", note}};
  RegistrationOptions o;
  o.method = method;
  o.threads = threads;
  o.iterations = smoke ? 2 : iterations;
  o.levels = levelCount;
  const double before = residentMiB();
  RegistrationReport report;
  const auto t0 = Clock::now();
  const SpatialTransform t = registerImages(c.fixed, c.moving, o, {}, &report);
  const double ms = msSince(t0);
  const double peak = peakMiB();
  double sum = 0.0, worst = 0.0, sumTruth = 0.0;
  const std::size_t nx = std::size_t(c.fixed.dims[0]), nxy = nx * std::size_t(c.fixed.dims[1]);
  for (std::size_t n : c.foreground) {
    const glm::dvec3 q(double(n % nx), double((n % nxy) / nx), double(n / nxy));
    const glm::dvec3 p(c.fixed.voxelToWorld * glm::dvec4(q, 1.0));
    const double e = glm::length(t.map(p) - c.truth.map(p));
    sum += e;
    worst = std::max(worst, e);
    sumTruth += glm::length(p - c.truth.map(p));
  }
  const double count = double(std::max<std::size_t>(1, c.foreground.size()));
  nlohmann::json levels = nlohmann::json::array();
  for (const RegistrationLevel& l : report.levels)
    levels.push_back({{"dims", l.dims}, {"iterations", l.iterations}, {"seconds", l.seconds}});
  const glm::dvec3 spacing = c.fixed.spacing();
  return {{"bench", "registration"},
          {"case", c.name},
          {"method", registrationMethodName(method)},
          {"dims", c.fixed.dims},
          {"spacing_mm", {spacing.x, spacing.y, spacing.z}},
          {"threads", threads},
          {"hardware_threads", int(std::max(1u, std::thread::hardware_concurrency()))},
          {"total_ms", ms},
          {"affine_s", report.affineSeconds},
          {"deformable_s", report.deformableSeconds},
          {"levels", levels},
          {"rss_before_mib", before},
          {"peak_rss_mib", peak},
          {"mean_error_mm", sum / count},
          {"max_error_mm", worst},
          {"mean_true_motion_mm", sumTruth / count}};
}

// The row of one case and method from a forked child, through a pipe.
nlohmann::json inChild(const std::string& caseName, RegistrationMethod method, int size, bool smoke,
                       int threads, int iterations, int levels) {
  int fd[2];
  if (pipe(fd) != 0) throw Error(std::string("pipe: ") + std::strerror(errno));
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw Error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    close(fd[0]);
    std::string out;
    int status = 0;
    try {
      out = runOne(caseName, method, size, smoke, threads, iterations, levels).dump();
    } catch (const std::exception& e) {
      out = nlohmann::json{{"error", e.what()}}.dump();
      status = 1;
    }
    std::size_t done = 0;
    while (done < out.size()) {
      const ssize_t w = write(fd[1], out.data() + done, out.size() - done);
      if (w <= 0) break;
      done += std::size_t(w);
    }
    close(fd[1]);
    _exit(status);
  }
  close(fd[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t r; (r = read(fd[0], buffer, sizeof buffer)) > 0;)
    text.append(buffer, std::size_t(r));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (text.empty())
    return {{"error", "the child ended without a result (status " + std::to_string(status) + ")"}};
  return nlohmann::json::parse(text);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = s.find(',', start);
    const std::string item =
        s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Easel atlas registration: time, peak memory and error against a known warp"};
  std::string cases = "synthetic,atlas", methods = "demons,morphons";
  int size = 128, threads = 0, iterations = 0, levels = 0;
  bool smoke = false;
  app.add_option("--cases", cases, "Comma-separated: synthetic, atlas");
  app.add_option("--methods", methods, "Comma-separated: demons, morphons");
  app.add_option("--size", size, "Voxels per axis of the synthetic case");
  app.add_option("--threads", threads, "Registration threads (0: one per hardware thread)");
  app.add_option("--iterations", iterations, "Per level (0: the method's default)");
  app.add_option("--levels", levels, "Pyramid levels (0: the registration's default)");
  app.add_flag("--smoke", smoke, "The synthetic case at 32^3, 2 iterations (CI's bench-smoke)");
  CLI11_PARSE(app, argc, argv);
  if (smoke) cases = "synthetic";
  std::fprintf(stderr, "%-20s %-9s %-12s %9s %9s %10s %10s %9s %9s %9s\n", "case", "method", "dims",
               "total s", "affine s", "rss MiB", "peak MiB", "motion", "mean err", "max err");
  bool failed = false;
  for (const std::string& caseName : split(cases))
    for (const std::string& m : split(methods)) {
      const RegistrationMethod method = parseRegistrationMethod(m);
      const nlohmann::json row =
          inChild(caseName, method, size, smoke, threads, iterations, levels);
      if (row.contains("skipped")) {
        std::fprintf(stderr, "%s: skipped, %s\n", caseName.c_str(),
                     row["skipped"].get<std::string>().c_str());
        break;
      }
      if (row.contains("error")) {
        std::fprintf(stderr, "%s %s: error: %s\n", caseName.c_str(), m.c_str(),
                     row["error"].get<std::string>().c_str());
        failed = true;
        continue;
      }
      std::printf("%s\n", row.dump().c_str());
      std::fflush(stdout);
      const auto& d = row["dims"];
      char dims[40];
      std::snprintf(dims, sizeof dims, "%dx%dx%d", d[0].get<int>(), d[1].get<int>(),
                    d[2].get<int>());
      std::fprintf(stderr, "%-20s %-9s %-12s %9.2f %9.2f %10.1f %10.1f %9.2f %9.2f %9.2f\n",
                   row["case"].get<std::string>().c_str(), m.c_str(), dims,
                   row["total_ms"].get<double>() / 1000.0, row["affine_s"].get<double>(),
                   row["rss_before_mib"].get<double>(), row["peak_rss_mib"].get<double>(),
                   row["mean_true_motion_mm"].get<double>(), row["mean_error_mm"].get<double>(),
                   row["max_error_mm"].get<double>());
    }
  return failed ? 1 : 0;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_registration", easel::bench::run, argc, argv);
}
