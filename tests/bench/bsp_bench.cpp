// BSP build cost and size: for 2, 5, 10 and 16 boxes, in general position (random rotations,
// overlapping) and in a clinical-like arrangement (CT, slightly rotated MR volumes, a PET box
// covering most, a small high-resolution focus box, then more MR slabs), the median and
// minimum build time and the region count, node count and depth. One JSON object per case on
// stdout, then a reference line comparing with Lindholm's figures (2.25 ms for a five-volume
// scene with < 200 fragments, 9 ms for ~400).
//
//   easel_bench_bsp [--repetitions 25] [--smoke]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "fusion/bsp/bsp_tree.h"
#include "tests/bench/bench_main.h"

namespace easel::bench {
namespace {

using fusion::BspTree;
using fusion::OrientedBox;
using Clock = std::chrono::steady_clock;

// A volume of dims voxels at `spacing` mm, rotated by `degrees` about `axis`, centred at `centre`.
OrientedBox volume(glm::dvec3 dims, glm::dvec3 spacing, glm::dvec3 centre, double degrees = 0.0,
                   glm::dvec3 axis = {0, 0, 1}) {
  OrientedBox b;
  b.lo = glm::dvec3(-0.5);
  b.hi = dims - 0.5;
  const glm::dmat4 rot = glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis));
  const glm::dmat4 lin = rot * glm::scale(glm::dmat4(1.0), spacing);
  const glm::dvec3 mid = glm::dvec3(lin * glm::dvec4(0.5 * (b.lo + b.hi), 1.0));
  b.indexToWorld = glm::translate(glm::dmat4(1.0), centre - mid) * lin;
  return b;
}

// The first n of: CT, MR T1 (3 and 2 degrees off, shifted), PET (coarse, covering most),
// a 0.2 mm focus box inside, an MR T2 slab, then MR stacks in sagittal and coronal
// orientations a few degrees off and small high-resolution slabs.
std::vector<OrientedBox> clinical(int n) {
  std::vector<OrientedBox> v{
      volume({512, 512, 300}, {0.8, 0.8, 1.5}, {0, 0, 0}),
      volume({256, 256, 176}, {1.0, 1.0, 1.0}, {5, -8, 12}, 3.0, {1, 0.6, 0}),
      volume({128, 128, 90}, {4.0, 4.0, 4.0}, {0, 0, -20}),
      volume({200, 200, 100}, {0.2, 0.2, 0.2}, {20, 10, 30}, 10.0, {0, 1, 1}),
      volume({384, 384, 30}, {0.6, 0.6, 4.0}, {-3, 4, 25}, 4.0, {1, 0, 0}),
  };
  std::mt19937_64 rng(2009);
  std::uniform_real_distribution<double> offset(-60, 60), tilt(-5, 5);
  for (int k = 0; int(v.size()) < n; ++k) {
    const glm::dvec3 c{offset(rng), offset(rng), offset(rng) * 0.5};
    if (k % 3 == 2) {
      v.push_back(volume({160, 160, 40}, {0.3, 0.3, 0.5}, c, tilt(rng) * 2, {1, 1, 0}));
    } else {
      // Sagittal (k even) or coronal stacks: 90 degrees about y or x, then a few degrees more.
      const glm::dvec3 axis = k % 2 == 0 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
      v.push_back(volume({256, 256, 24}, {0.9, 0.9, 5.0}, c, 90.0 + tilt(rng), axis));
    }
  }
  v.resize(n);
  return v;
}

// Boxes of 100-200 mm with random rotations and mild anisotropy, centres within 40 mm of each
// other: every box overlaps most others.
std::vector<OrientedBox> general(int n) {
  std::mt19937_64 rng(1234 + n);
  std::uniform_real_distribution<double> size(100, 200), offset(-40, 40);
  std::normal_distribution<double> g;
  std::vector<OrientedBox> v;
  for (int i = 0; i < n; ++i) {
    const glm::dquat q = glm::normalize(glm::dquat(g(rng), g(rng), g(rng), g(rng)));
    const double angle = glm::degrees(glm::angle(q));
    const glm::dvec3 axis = glm::axis(q);
    v.push_back(volume({size(rng), size(rng), size(rng)}, {1.0, 1.0, 1.0},
                       {offset(rng), offset(rng), offset(rng)}, angle, axis));
  }
  return v;
}

struct Timing {
  double median = 0, min = 0;
};

Timing timeBuild(const std::vector<OrientedBox>& boxes, int repetitions, BspTree& tree) {
  std::vector<double> ms;
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = Clock::now();
    tree = BspTree::build(boxes);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.front()};
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Easel BSP build cost"};
  int repetitions = 25;
  bool smoke = false;
  app.add_option("--repetitions", repetitions, "Timed builds per case (median reported)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--smoke", smoke, "Three repetitions per case (CI's bench-smoke)");
  CLI11_PARSE(app, argc, argv);
  if (smoke) repetitions = 3;

  double clinical5 = 0, general5 = 0, msPerRegion = 0;
  int regionsTimed = 0;
  for (const std::string name : {"general", "clinical"}) {
    for (int n : {2, 5, 10, 16}) {
      const auto boxes = name == "general" ? general(n) : clinical(n);
      BspTree tree;
      const Timing t = timeBuild(boxes, repetitions, tree);
      const auto& st = tree.stats();
      const nlohmann::json row = {{"bench", "bsp_build"},       {"case", name},
                                  {"boxes", n},                 {"regions", st.regions},
                                  {"nodes", st.nodes},          {"depth", st.depth},
                                  {"build_ms_median", t.median}, {"build_ms_min", t.min},
                                  {"repetitions", repetitions}};
      std::printf("%s\n", row.dump().c_str());
      if (n == 5) (name == "general" ? general5 : clinical5) = t.median;
      msPerRegion += t.median;
      regionsTimed += st.regions;
    }
  }
  // Per-fragment cost over all cases, scaled to the thesis's ~400-fragment scene.
  const double ms400 = regionsTimed > 0 ? 400.0 * msPerRegion / regionsTimed : 0.0;
  const nlohmann::json ref = {
      {"bench", "bsp_reference"},
      {"reference", "Lindholm et al. 2009: 2.25 ms for a five-volume scene with < 200 fragments, "
                    "9 ms for ~400 fragments"},
      {"thesis_five_volume_ms", 2.25},
      {"thesis_400_fragments_ms", 9.0},
      {"clinical_5_ms", clinical5},
      {"ratio_clinical_5_to_thesis", clinical5 / 2.25},
      {"general_5_ms", general5},
      {"ratio_general_5_to_thesis", general5 / 2.25},
      {"ms_per_400_regions_all_cases", ms400},
      {"ratio_400_to_thesis", ms400 / 9.0}};
  std::printf("%s\n", ref.dump().c_str());
  return 0;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_bsp", easel::bench::run, argc, argv);
}
