// A-buffer benchmark (Lindholm et al., CGF 2015): frame times of the four resolve methods of
// fusion/abuffer (static-64: one 64-entry array for every pixel; ppAO: a program per
// power-of-two bucket of 4..256; ppDP: per-pixel depth peeling with an 8-entry array; ppAO with
// ppDP for the pixels deeper than 256) along a 360-degree orbit of the camera, on three hybrid
// scenes:
//  - tracts: the arcuate fasciculi of the AFQ example (TRX, data/io/trx_file.h) as translucent
//    tubes (data/geometry/tube_mesh.h) through the b0 volume they were tracked in;
//  - molecule: clusters of nested translucent UV spheres, many layers everywhere, no volume;
//  - decreasing: three large nested translucent boxes and a small volume (shallow everywhere)
//    around a small dense cluster of triangles (few pixels, very deep): a DCH that falls fast.
// Per case: every frame's time and the medians per method, each median's ratio to static-64's,
// the DCH (depth-complexity histogram) of every 10th frame, the fragments each method dropped,
// each method's image error against the CPU reference (renderHybridReference) on frame 0, and
// VTK 9.1's dual depth peeling (+ vtkGPUVolumeRayCastMapper, peeled with the meshes) on the same
// meshes, volume and camera path in the same run (tests/peers/vtk_depth_peeling.py), with its
// error against the same reference (informational: VTK's shading and sampling differ) and its
// frame-time ratio. One JSON object per case on stdout, a table on stderr.
//
//   easel_bench_abuffer [--size 256] [--frames 100] [--cases tracts,molecule,decreasing]
//                       [--smoke] [--no-peer] [--peer-frames 5] [--peer-max-peels 0]
//                       [--work-dir DIR]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "data/error.h"
#include "data/geometry/tube_mesh.h"
#include "data/io/load_volume.h"
#include "data/io/trx_file.h"
#include "data/statistics.h"
#include "fusion/abuffer/abuffer_reference.h"
#include "fusion/abuffer/abuffer_renderer.h"
#include "fusion/abuffer/depth_complexity.h"
#include "renderer/gl/context.h"
#include "tests/abuffer/hybrid_scenes.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/bench_options.h"
#include "tests/bench/bench_timing.h"
#include "tests/bench/peer_vtk.h"
#include "tests/support/data_root.h"

namespace easel::bench {
namespace {

namespace fs = std::filesystem;
using test::HybridScene;

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kTractsDir = "dwi-tracts-afq-niivue";
constexpr const char* kB0File = "sub-01_ses-01_dwi_desc-b0_dwi.nii.gz";
constexpr const char* kTrxFile =
    "sub-01_ses-01_dwi_space-RASMM_model-probCSD_algo-AFQ_tractography.trx";

struct AbufferBenchOptions {
  BenchOptions base;
  int peerFrames = 5;
  int peerMaxPeels = 0;       // 0: peel until a pass writes nothing (exact)
  double tractSpacing = 2.0;  // mm between the streamline points kept for the tubes
  double tubeRadius = 0.75;
  int tubeSides = 6;
  double tractOpacity = 0.3;
  double earlyTermination = 1.0;
};

struct Method {
  std::string label;
  ABufferOptions options;
};

std::vector<Method> methods() {
  std::vector<Method> m(4);
  m[0].label = "static-64";
  m[0].options.method = ABufferMethod::Static;
  m[0].options.staticArray = 64;
  m[1].label = "ppao";
  m[1].options.method = ABufferMethod::PpAO;
  m[2].label = "ppdp-8";
  m[2].options.method = ABufferMethod::PpDP;
  m[2].options.peelArray = 8;
  m[3].label = "ppao+ppdp";
  m[3].options.method = ABufferMethod::PpAOPpDP;
  return m;
}

struct BenchCase {
  std::string name;
  std::string description;
  HybridScene scene;
  Camera start;  // frame 0; the orbit turns about start.up through start.target
  nlohmann::json info;
};

// Frame i of n: the start camera turned by 360 i / n degrees about its up axis.
Camera orbitCamera(const Camera& start, int frame, int frames) {
  if (frame % std::max(frames, 1) == 0) return start;
  const double angle = 2.0 * kPi * double(frame) / double(std::max(frames, 1));
  const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), angle, glm::normalize(start.up));
  Camera c = start;
  c.eye = start.target + glm::dvec3(r * glm::dvec4(start.eye - start.target, 0.0));
  return c;
}

void baseSettings(HybridJob& job, int size, double earlyTermination) {
  RenderSettings& s = job.fused.settings;
  s.width = s.height = size;
  s.step = 0.5;
  s.earlyTermination = earlyTermination;
  s.background = {0.05, 0.05, 0.1, 1.0};
  s.tfTableSize = 1024;
}

std::size_t triangleCount(const HybridJob& job) {
  std::size_t n = 0;
  for (const TranslucentMesh& m : job.meshes) n += m.mesh->triangles.size();
  return n;
}

Bounds meshBounds(const HybridScene& s) {
  Bounds b{glm::dvec3(1e30), glm::dvec3(-1e30)};
  for (const auto& m : s.meshes)
    for (const glm::vec3& p : m->positions) {
      b.min = glm::min(b.min, glm::dvec3(p));
      b.max = glm::max(b.max, glm::dvec3(p));
    }
  return b;
}

// ---------------------------------------------------------------------------------------------
// tracts

// Keeps the points of each polyline at least `spacing` mm of arc apart (and the last point).
Mesh resamplePolylines(const Mesh& lines, double spacing) {
  Mesh out;
  out.source = lines.source;
  for (const auto& line : lines.polylines) {
    std::vector<std::uint32_t> kept;
    double run = 0.0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const glm::dvec3 p(lines.positions[line[i]]);
      if (i > 0) run += glm::length(p - glm::dvec3(lines.positions[line[i - 1]]));
      if (i == 0 || run >= spacing || i + 1 == line.size()) {
        kept.push_back(std::uint32_t(out.positions.size()));
        out.positions.push_back(glm::vec3(p));
        run = 0.0;
      }
    }
    out.polylines.push_back(std::move(kept));
  }
  return out;
}

// A grey ramp over the b0's bright voxels: transparent at the median of the positive voxels,
// white with opacity 0.04 per mm at their 99.5th percentile.
TransferFunction greyTf(const Volume& v) {
  std::vector<float> values;
  const auto& d = v.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        if (const double x = v.value(i, j, k); x > 0.0) values.push_back(float(x));
  const double lo = percentileInPlace(values, 0.5);
  const double hi = std::max(percentileInPlace(values, 0.995), lo + 1.0);
  return TransferFunction({{lo, {0.5, 0.5, 0.5, 0.0}}, {hi, {1.0, 1.0, 1.0, 0.04}}});
}

BenchCase tractsCase(const fs::path& dir, int size, const AbufferBenchOptions& o) {
  BenchCase c;
  c.name = "tracts";
  Volume b0 = loadVolume(dir / kB0File);
  const Mesh lines = loadTrx(dir / kTrxFile);
  const Mesh sparse = o.tractSpacing > 0.0 ? resamplePolylines(lines, o.tractSpacing) : lines;
  // The two arcuate fasciculi, by the side of their mean point (LPS: x > 0 is left).
  Mesh left, right;
  left.positions = right.positions = sparse.positions;
  for (const auto& line : sparse.polylines) {
    if (line.size() < 2) continue;
    double x = 0.0;
    for (std::uint32_t i : line) x += sparse.positions[i].x;
    (x > 0.0 ? left : right).polylines.push_back(line);
  }
  TubeOptions tube;
  tube.radius = o.tubeRadius;
  tube.sides = o.tubeSides;
  baseSettings(c.scene.job, size, o.earlyTermination);
  const TransferFunction tf = greyTf(b0);
  c.scene.addVolume(std::move(b0), tf).name = kB0File;
  int streamlines[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const Mesh& group = side == 0 ? left : right;
    streamlines[side] = int(group.polylines.size());
    if (group.polylines.empty()) continue;
    const glm::dvec3 rgb = side == 0 ? glm::dvec3(1.0, 0.7, 0.3) : glm::dvec3(0.3, 0.8, 1.0);
    c.scene.addMesh(tubesFromPolylines(group, tube), {rgb, o.tractOpacity}).name =
        std::string(side == 0 ? "left" : "right") + " arcuate tubes (" + kTrxFile + ")";
  }
  // Framed on the tracts, seen from the left; the b0 box reaches past the view.
  c.start = Camera::framing(meshBounds(c.scene), {-1.0, 0.25, 0.0}, {0.0, 0.0, 1.0}, 30.0);
  std::size_t points = 0;
  for (const auto& l : sparse.polylines) points += l.size();
  c.description = "AFQ arcuate fasciculi (" + std::to_string(lines.polylines.size()) +
                  " streamlines, loadTrx) as translucent tubes (tubesFromPolylines) through "
                  "the b0 volume (grey ramp)";
  c.info = {{"streamlines", lines.polylines.size()},
            {"streamlines_left", streamlines[0]},
            {"streamlines_right", streamlines[1]},
            {"points_in_file", lines.positions.size()},
            {"points_kept", points},
            {"point_spacing_mm", o.tractSpacing},
            {"tube_radius_mm", o.tubeRadius},
            {"tube_sides", o.tubeSides},
            {"tube_opacity", o.tractOpacity},
            {"streamline_source", "loadTrx (data/io/trx_file.h)"},
            {"tube_source", "tubesFromPolylines (data/geometry/tube_mesh.h)"}};
  return c;
}

// ---------------------------------------------------------------------------------------------
// molecule

// A UV sphere: two poles and `stacks - 1` rings of `slices` vertices, wound outwards.
Mesh uvSphere(glm::dvec3 centre, double radius, int slices, int stacks) {
  Mesh m;
  m.positions.push_back(glm::vec3(centre + glm::dvec3(0.0, 0.0, radius)));
  for (int i = 1; i < stacks; ++i) {
    const double theta = kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2.0 * kPi * j / slices;
      m.positions.push_back(glm::vec3(centre + radius * glm::dvec3(std::sin(theta) * std::cos(phi),
                                                                   std::sin(theta) * std::sin(phi),
                                                                   std::cos(theta))));
    }
  }
  m.positions.push_back(glm::vec3(centre - glm::dvec3(0.0, 0.0, radius)));
  const auto ring = [&](int i, int j) {
    return std::uint32_t(1 + (i - 1) * slices + (j % slices));
  };
  const std::uint32_t south = std::uint32_t(m.positions.size() - 1);
  for (int j = 0; j < slices; ++j) {
    m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < stacks; ++i) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
    m.triangles.push_back({ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
  }
  return m;
}

glm::dvec3 hue(double h) {
  const glm::dvec3 k(0.0, 2.0 / 3.0, 1.0 / 3.0);
  glm::dvec3 c;
  for (int i = 0; i < 3; ++i)
    c[i] = std::clamp(std::abs(std::fmod(h + k[i], 1.0) * 6.0 - 3.0) - 1.0, 0.0, 1.0);
  return 0.25 + 0.75 * c;
}

BenchCase moleculeCase(int size, const AbufferBenchOptions& o) {
  BenchCase c;
  c.name = "molecule";
  baseSettings(c.scene.job, size, o.earlyTermination);
  std::mt19937 rng(2015);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int atoms = 20;
  int spheres = 0;
  Bounds centres{glm::dvec3(1e30), glm::dvec3(-1e30)};
  for (int a = 0; a < atoms; ++a) {
    const glm::dvec3 centre = glm::dvec3(u(rng), u(rng), u(rng)) * 56.0 - 28.0;
    centres.min = glm::min(centres.min, centre);
    centres.max = glm::max(centres.max, centre);
    const double r0 = 9.0 + 11.0 * u(rng);
    const int shells = 1 + int(rng() % 4);  // 1..4 nested spheres
    const glm::dvec3 rgb = hue(double(a) / atoms);
    for (int s = 0; s < shells; ++s) {
      const double r = r0 * (1.0 - 0.24 * s);
      c.scene.addMesh(uvSphere(centre, r, 32, 16), {rgb, 0.18 + 0.04 * s}).name =
          "atom " + std::to_string(a) + " shell " + std::to_string(s);
      ++spheres;
    }
  }
  // Framed on the centres, so that the spheres fill the view (the eye stays outside them all).
  c.start = Camera::framing(centres, {0.3, 1.0, -0.25}, {0.0, 0.0, 1.0}, 30.0);
  c.description = std::to_string(spheres) + " translucent UV spheres (32x16) around " +
                  std::to_string(atoms) + " centres, 1-4 nested at each, no volume";
  c.info = {{"spheres", spheres}, {"centres", atoms}};
  return c;
}

// ---------------------------------------------------------------------------------------------
// decreasing

BenchCase decreasingCase(int size, const AbufferBenchOptions& o) {
  BenchCase c;
  c.name = "decreasing";
  baseSettings(c.scene.job, size, o.earlyTermination);
  // The test blob, lighter than its test TF so that the cluster inside it shows.
  const TransferFunction blobTf({{20.0, {0.2, 0.3, 0.8, 0.0}},
                                 {70.0, {0.3, 0.6, 0.9, 0.005}},
                                 {150.0, {0.4, 0.7, 1.0, 0.03}},
                                 {230.0, {0.9, 0.9, 1.0, 0.12}}});
  c.scene.addVolume(test::blobVolume(), blobTf).name = "blob (tests/raycast/scenes.h)";
  const double halves[3] = {24.0, 32.0, 40.0};
  const glm::dvec3 tints[3] = {{0.9, 0.4, 0.3}, {0.4, 0.9, 0.4}, {0.5, 0.6, 1.0}};
  for (int i = 0; i < 3; ++i)
    c.scene.addMesh(test::boxMesh(glm::dvec3(-halves[i]), glm::dvec3(halves[i])), {tints[i], 0.12})
        .name = "box " + std::to_string(i);
  // Nested clusters of random triangles, each denser than the last: the deepest pixels are few.
  std::mt19937 rng(42);
  const double clusterHalves[4] = {8.0, 4.0, 2.0, 1.0};
  const int perCluster = 3000;
  for (double h : clusterHalves)
    c.scene
        .addMesh(test::randomTriangles(rng, perCluster, glm::dvec3(-h), glm::dvec3(h), h),
                 glm::dvec4(1.0, 0.9, 0.5, 0.04))
        .name = "cluster " + std::to_string(int(h * 2)) + " mm";
  c.start = Camera::framing({glm::dvec3(-26.0), glm::dvec3(26.0)}, {0.35, 1.0, -0.3},
                            {0.0, 0.0, 1.0}, 30.0);
  c.description =
      "3 large nested translucent boxes around the blob volume and 4 nested "
      "clusters of " +
      std::to_string(perCluster) + " small translucent triangles (16, 8, 4, 2 mm)";
  c.info = {{"boxes", 3}, {"cluster_triangles", 4 * perCluster}};
  return c;
}

// ---------------------------------------------------------------------------------------------

nlohmann::json dchPairs(const std::vector<std::uint64_t>& hist) {
  nlohmann::json pairs = nlohmann::json::array();
  for (std::size_t c = 0; c < hist.size(); ++c)
    if (hist[c] > 0) pairs.push_back({c, hist[c]});
  return pairs;
}

std::uint64_t pixelsDeeperThan(const std::vector<std::uint64_t>& hist, std::size_t n) {
  std::uint64_t p = 0;
  for (std::size_t c = n + 1; c < hist.size(); ++c) p += hist[c];
  return p;
}

nlohmann::json errorJson(const Image& img, const Image& ref) {
  const ImageError e = compareImages(img, ref);
  return {{"max_abs", e.maxError}, {"rmse", e.rmse}, {"fraction_over_1_255", e.fractionOver1of255}};
}

void writeObj(const Mesh& m, const fs::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw Error("cannot write " + path.string());
  for (const glm::vec3& p : m.positions) std::fprintf(f, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
  for (const auto& t : m.triangles) std::fprintf(f, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
  if (std::fclose(f) != 0) throw Error("cannot write " + path.string());
}

// VTK's depth peeling on the case's meshes and (its only) volume, along `peerFrames` cameras
// spread over the orbit; its image is of frame 0.
PeerResult runDepthPeelingPeer(const BenchCase& c, const HybridJob& job, int frames, int peerFrames,
                               int maxPeels, const fs::path& workDir, nlohmann::json& row) {
  fs::create_directories(workDir);
  const RenderSettings& s = job.fused.settings;
  nlohmann::json spec;
  std::vector<fs::path> raws;
  const bool volume = job.fused.volumes.size() == 1;
  if (volume) {
    const RenderJob rj = job.fused.volumeJob(0);
    spec = peerViewSpec(rj);
    const fs::path raw = workDir / (c.name + ".raw");
    writeRawVoxels(*rj.volume, raw);
    addPeerVolumeSpec(spec, rj, fs::absolute(raw).string());
  } else {
    spec = {{"camera", peerCameraSpec(job.fused.camera)},
            {"size", {s.width, s.height}},
            {"sample_distance_mm", 1.0},
            {"shading", false},
            {"background", {s.background.r, s.background.g, s.background.b}},
            {"interpolation", "linear"}};
  }
  row["vtk_mode"] = volume ? "meshes + volume (peeled together)"
                    : job.fused.volumes.empty()
                        ? "mesh-only (the scene has no volume)"
                        : "mesh-only (the peer takes one volume, the scene has several)";
  nlohmann::json meshes = nlohmann::json::array();
  for (std::size_t i = 0; i < job.meshes.size(); ++i) {
    const TranslucentMesh& m = job.meshes[i];
    const fs::path obj = workDir / (c.name + ".mesh" + std::to_string(i) + ".obj");
    writeObj(*m.mesh, obj);
    meshes.push_back({{"obj", fs::absolute(obj).string()},
                      {"colour", {m.colour.r, m.colour.g, m.colour.b}},
                      {"opacity", m.colour.a}});
  }
  spec["meshes"] = std::move(meshes);
  spec["mesh_shading"] = {{"ambient", job.fused.meshShading.ambient},
                          {"diffuse", job.fused.meshShading.diffuse}};
  nlohmann::json cameras = nlohmann::json::array();
  for (int k = 0; k < peerFrames; ++k)
    cameras.push_back(peerCameraSpec(
        orbitCamera(c.start, int(std::lround(double(k) * frames / peerFrames)), frames)));
  spec["cameras"] = std::move(cameras);
  spec["depth_peeling"] = {{"max_peels", maxPeels}, {"occlusion_ratio", 0.0}};
  std::ofstream(workDir / (c.name + ".spec.json")) << spec.dump(1);
  // The voxels and OBJs stay beside the spec, so that the peer can be rerun by hand.
  return runPeerScript("vtk_depth_peeling.py", workDir, c.name, {}, peerFrames, 1);
}

struct MethodRun {
  std::vector<double> frameMs, wallMs, buildMs, classifyMs, resolveMs;
  std::uint64_t dropped = 0, droppedMaxFrame = 0, fragments = 0;
  std::uint32_t maxPasses = 0;
  int poolGrowths = 0;
  std::size_t poolCapacity = 0;
  Image frame0;
  nlohmann::json buckets = nlohmann::json::array();
  std::string error;
};

// Renders the case along its orbit with every method (frame by frame, the methods in turn, so
// that a change in the machine's load hits them alike), then the checks. Returns failures.
int runCase(BenchCase& c, const AbufferBenchOptions& opt, const gl::Context& ctx) {
  const BenchOptions& o = opt.base;
  HybridJob& job = c.scene.job;
  const std::vector<Method> ms = methods();
  std::vector<std::unique_ptr<ABufferRenderer>> renderers;
  std::vector<MethodRun> runs(ms.size());
  for (std::size_t m = 0; m < ms.size(); ++m)
    renderers.push_back(std::make_unique<ABufferRenderer>());
  int failures = 0;
  job.fused.camera = c.start;
  for (std::size_t m = 0; m < ms.size(); ++m) {
    try {
      for (int w = 0; w < o.warmup; ++w) renderers[m]->render(job, ms[m].options);
    } catch (const Error& e) {
      runs[m].error = e.what();
    }
  }
  nlohmann::json dch = nlohmann::json::array();
  std::vector<std::uint64_t> fragmentsPerFrame;
  bool fragmentsAgree = true;
  std::uint32_t deepest = 0;
  for (int f = 0; f < o.frames; ++f) {
    job.fused.camera = orbitCamera(c.start, f, o.frames);
    std::uint64_t frameFragments = 0;
    bool first = true;
    for (std::size_t m = 0; m < ms.size(); ++m) {
      MethodRun& r = runs[m];
      if (!r.error.empty()) continue;
      ABufferStats st;
      Image img;
      const auto t0 = Clock::now();
      try {
        img = renderers[m]->render(job, ms[m].options, &st);
      } catch (const Error& e) {
        r.error = "frame " + std::to_string(f) + ": " + e.what();
        continue;
      }
      r.wallMs.push_back(msSince(t0));
      r.frameMs.push_back(st.totalMilliseconds());
      r.buildMs.push_back(st.buildMilliseconds);
      r.classifyMs.push_back(st.classifyMilliseconds);
      r.resolveMs.push_back(st.resolveMilliseconds);
      r.dropped += st.dropped;
      r.droppedMaxFrame = std::max(r.droppedMaxFrame, st.dropped);
      r.fragments += st.fragments;
      r.maxPasses = std::max(r.maxPasses, st.maxPasses);
      r.poolGrowths += st.poolGrowths;
      r.poolCapacity = std::max(r.poolCapacity, st.poolCapacity);
      if (first) {
        frameFragments = st.fragments;
        fragmentsPerFrame.push_back(st.fragments);
        for (std::uint32_t d : st.depthComplexity) deepest = std::max(deepest, d);
        if (f % 10 == 0) {
          const DepthComplexity dc{job.fused.settings.width, job.fused.settings.height,
                                   st.depthComplexity};
          const std::vector<std::uint64_t> hist = depthComplexityHistogram(dc);
          dch.push_back({{"frame", f},
                         {"fragments", st.fragments},
                         {"max", hist.size() - 1},
                         {"pixels_over_8", pixelsDeeperThan(hist, 8)},
                         {"pixels_over_64", pixelsDeeperThan(hist, 64)},
                         {"pixels_over_256", pixelsDeeperThan(hist, 256)},
                         {"pairs", dchPairs(hist)}});
        }
        first = false;
      } else if (st.fragments != frameFragments) {
        fragmentsAgree = false;
      }
      if (f == 0) {
        r.frame0 = std::move(img);
        for (const BucketReport& b : st.buckets)
          r.buckets.push_back({{"array", b.bucket.arraySize},
                               {"peel", b.bucket.peel},
                               {"pixels", b.population},
                               {"program", b.program}});
      }
    }
  }

  // The CPU reference of frame 0: every fragment, and truncated as static-64 and ppAO do.
  job.fused.camera = c.start;
  HybridReferenceStats refStats;
  const auto tr = Clock::now();
  const Image ref = renderHybridReference(job, &refStats);
  const double refMs = msSince(tr);
  const std::uint64_t maxArray = std::uint64_t(ms[1].options.bucketSizes.back());
  const Image ref64 = renderHybridReference(job, nullptr, 0, {ms[0].options.staticArray});
  const Image ref256 = renderHybridReference(job, nullptr, 0, {int(maxArray)});
  const std::string stem = (fs::path(o.workDir) / c.name).string();
  fs::create_directories(o.workDir);
  writeImage(ref, stem + ".reference.png");

  const RenderSettings& s = job.fused.settings;
  nlohmann::json row = {
      {"case", c.name},
      {"description", c.description},
      {"scene", c.info},
      {"size", {s.width, s.height}},
      {"frames", o.frames},
      {"warmup", o.warmup},
      {"orbit_degrees", 360},
      {"meshes", job.meshes.size()},
      {"triangles", triangleCount(job)},
      {"volumes", job.fused.volumes.size()},
      {"step", s.step},
      {"early_termination", s.earlyTermination},
      {"device", ctx.description()},
      {"lp_num_threads", std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : ""},
      {"fragments_median",
       fragmentsPerFrame.empty()
           ? 0.0
           : median(std::vector<double>(fragmentsPerFrame.begin(), fragmentsPerFrame.end()))},
      {"fragments_agree_across_methods", fragmentsAgree},
      {"max_depth_complexity", deepest},
      {"dch_every_10th_frame", dch},
      {"reference_ms", refMs},
      {"reference_fragments_frame0", refStats.totalFragments},
      {"reference_max_depth_complexity_frame0",
       refStats.dch.empty() ? 0 : refStats.dch.size() - 1}};
  const double staticMedian = runs[0].frameMs.empty() ? 0.0 : median(runs[0].frameMs);
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t m = 0; m < ms.size(); ++m) {
    const MethodRun& r = runs[m];
    nlohmann::json j;
    if (!r.error.empty()) {
      j["error"] = r.error;
      std::fprintf(stderr, "%s %s: %s\n", c.name.c_str(), ms[m].label.c_str(), r.error.c_str());
      ++failures;
    }
    if (!r.frameMs.empty()) {
      const double med = median(r.frameMs);
      j["median_ms"] = med;
      j["wall_median_ms"] = median(r.wallMs);
      j["build_median_ms"] = median(r.buildMs);
      j["classify_median_ms"] = median(r.classifyMs);
      j["resolve_median_ms"] = median(r.resolveMs);
      j["ratio_over_static64"] = staticMedian > 0.0 ? med / staticMedian : 0.0;
      j["speedup_over_static64"] = med > 0.0 ? staticMedian / med : 0.0;
      j["frame_ms"] = r.frameMs;
      j["dropped_total"] = r.dropped;
      j["dropped_max_frame"] = r.droppedMaxFrame;
      j["fragments_total"] = r.fragments;
      j["max_passes"] = r.maxPasses;
      j["pool_growths"] = r.poolGrowths;
      j["pool_capacity"] = r.poolCapacity;
      j["buckets_frame0"] = r.buckets;
      j["error_vs_reference"] = errorJson(r.frame0, ref);
      if (ms[m].options.method == ABufferMethod::Static)
        j["error_vs_reference_keep_64"] = errorJson(r.frame0, ref64);
      if (ms[m].options.method == ABufferMethod::PpAO)
        j["error_vs_reference_keep_256"] = errorJson(r.frame0, ref256);
      writeImage(r.frame0, stem + "." + ms[m].label + ".png");
      // Only the truncating methods may drop: static beyond 64, ppAO alone beyond 256.
      const bool truncates = ms[m].options.method == ABufferMethod::Static ||
                             ms[m].options.method == ABufferMethod::PpAO;
      if (!truncates && r.dropped > 0) {
        std::fprintf(stderr, "%s %s: dropped %llu fragments (a peeling method must not drop)\n",
                     c.name.c_str(), ms[m].label.c_str(), (unsigned long long)r.dropped);
        j["unexpected_drop"] = true;
        ++failures;
      }
    }
    out[ms[m].label] = std::move(j);
  }
  row["methods"] = std::move(out);

  if (!o.noPeer) {
    const PeerResult peer =
        runDepthPeelingPeer(c, job, o.frames, opt.peerFrames, opt.peerMaxPeels, o.workDir, row);
    if (!peer.ran) {
      row["vtk_error"] = peer.error;
      std::fprintf(stderr, "%s\n", peer.error.c_str());
      ++failures;
    } else {
      nlohmann::json v = {{"median_ms", peer.medianMs},
                          {"min_ms", peer.minMs},
                          {"frames", peer.result.value("frames", 0)},
                          {"frame_ms", peer.result.value("frame_ms", nlohmann::json::array())},
                          {"renderer", peer.renderer},
                          {"peer", peer.result.value("peer", "")},
                          {"depth_peeling", peer.result.value("depth_peeling", nlohmann::json())},
                          {"error_vs_reference", errorJson(peer.image, ref)},
                          {"warnings", peer.result.value("vtk_warnings", nlohmann::json::array())}};
      for (std::size_t m = 0; m < ms.size(); ++m)
        if (!runs[m].frameMs.empty())
          v["ratio_vtk_over_" + ms[m].label] = peer.medianMs / median(runs[m].frameMs);
      row["vtk"] = std::move(v);
    }
  }
  std::printf("%s\n", row.dump().c_str());
  std::fflush(stdout);

  std::fprintf(stderr, "%-10s %-10s %10s %9s %8s %12s %9s %9s\n", "case", "method", "median ms",
               "wall ms", "x/static", "dropped", "max err", "rmse");
  for (std::size_t m = 0; m < ms.size(); ++m) {
    const nlohmann::json& j = row["methods"][ms[m].label];
    if (!j.contains("median_ms")) continue;
    std::fprintf(stderr, "%-10s %-10s %10.2f %9.2f %8.2f %12llu %9.2e %9.2e\n", c.name.c_str(),
                 ms[m].label.c_str(), j["median_ms"].get<double>(),
                 j["wall_median_ms"].get<double>(), j["ratio_over_static64"].get<double>(),
                 (unsigned long long)j["dropped_total"].get<std::uint64_t>(),
                 j["error_vs_reference"]["max_abs"].get<double>(),
                 j["error_vs_reference"]["rmse"].get<double>());
  }
  if (row.contains("vtk")) {
    const nlohmann::json& v = row["vtk"];
    std::fprintf(
        stderr, "%-10s %-10s %10.2f %9s %8.2f %12s %9.2e %9.2e  (%s, vtk/ppao+ppdp %.2f)\n",
        c.name.c_str(), "vtk-ddp", v["median_ms"].get<double>(), "",
        staticMedian > 0 ? v["median_ms"].get<double>() / staticMedian : 0.0, "-",
        v["error_vs_reference"]["max_abs"].get<double>(),
        v["error_vs_reference"]["rmse"].get<double>(), row["vtk_mode"].get<std::string>().c_str(),
        v.value("ratio_vtk_over_ppao+ppdp", 0.0));
  }
  std::fprintf(stderr,
               "%-10s depth complexity up to %u, %s fragments per frame (median), "
               "reference %.0f ms\n",
               c.name.c_str(), deepest,
               std::to_string(std::llround(row["fragments_median"].get<double>())).c_str(), refMs);
  return failures;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{
      "Easel A-buffer benchmark: static-64, ppAO, ppDP, ppAO+ppDP and VTK 9.1 dual "
      "depth peeling"};
  AbufferBenchOptions opt;
  BenchOptions& o = opt.base;
  o.size = 256;
  o.frames = 100;
  addBenchOptions(app, o, "tracts,molecule,decreasing", "tracts, molecule, decreasing",
                  "easel-bench-abuffer");
  app.add_option("--peer-frames", opt.peerFrames,
                 "Timed VTK frames, spread over the orbit (a deep frame takes seconds on "
                 "llvmpipe: every peel redraws every mesh)");
  app.add_option("--peer-max-peels", opt.peerMaxPeels,
                 "VTK's MaximumNumberOfPeels (0: peel until a pass writes nothing, exact)");
  app.add_option("--tract-spacing", opt.tractSpacing,
                 "mm between streamline points kept for the tubes (0: all)");
  app.add_option("--tube-radius", opt.tubeRadius, "Tract tube radius, mm");
  app.add_option("--tube-sides", opt.tubeSides, "Tract tube sides");
  app.add_option("--early-termination", opt.earlyTermination,
                 "Stop a ray at this opacity (1: resolve every fragment, as the paper times)");
  CLI11_PARSE(app, argc, argv);
  if (o.smoke) {
    // Tiny but every path: 64x64, 3 frames of the orbit, one VTK frame of at most 4 peels (an
    // exact one of the tracts takes 15 s here; the smoke VTK error is therefore not exact).
    o.size = 64;
    o.frames = 3;
    o.warmup = 1;
    opt.peerFrames = 1;
    opt.peerMaxPeels = 4;
  }
  if (o.frames < 1 || o.size < 1 || opt.peerFrames < 1)
    throw Error("--size, --frames and --peer-frames must be >= 1");
  auto ctx = gl::createHeadlessContext();
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::fprintf(stderr, "device: %s, LP_NUM_THREADS=%s, %dx%d, %d frames\n",
               ctx->description().c_str(), threads ? threads : "(unset)", o.size, o.size, o.frames);
  int failures = 0;
  std::stringstream list(o.cases);
  std::string name;
  while (std::getline(list, name, ',')) {
    BenchCase c;
    if (name == "tracts") {
      const fs::path dir = test::dataRoot() / kTractsDir;
      if (!fs::exists(dir / kB0File) || !fs::exists(dir / kTrxFile)) {
        std::fprintf(stderr, "tracts skipped: %s not found (set EASEL_DATA_DIR)\n",
                     dir.string().c_str());
        if (test::runningInCi()) ++failures;
        continue;
      }
      c = tractsCase(dir, o.size, opt);
    } else if (name == "molecule") {
      c = moleculeCase(o.size, opt);
    } else if (name == "decreasing") {
      c = decreasingCase(o.size, opt);
    } else {
      throw Error("unknown benchmark case '" + name + "' (known: tracts, molecule, decreasing)");
    }
    failures += runCase(c, opt, *ctx);
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace easel::bench

int main(int argc, char** argv) {
  return easel::bench::benchMain("easel_bench_abuffer", easel::bench::run, argc, argv);
}
