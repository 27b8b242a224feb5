// easel render INPUT -o out.png: a scene file, a study (file or DICOM directory) or a phantom,
// drawn headlessly by the GPU raycaster (or by the CPU reference with --reference).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/condition_options.h"
#include "app/options.h"
#include "app/vessel_options.h"
#include "data/error.h"
#include "data/io/load_volume.h"
#include "fusion/abuffer/abuffer_reference.h"
#include "fusion/abuffer/abuffer_renderer.h"
#include "fusion/abuffer/depth_complexity.h"
#include "fusion/abuffer/hybrid_frame.h"
#include "fusion/render/fused_frame.h"
#include "fusion/render/fused_raycaster.h"
#include "fusion/render/fused_reference.h"
#include "fusion/render/image_intermix.h"
#include "renderer/frame_setup.h"
#include "renderer/gl/context.h"
#include "renderer/gl/objects.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"

namespace easel::app {

namespace {

// What the atlas stage did (docs/atlas-roi.md): where the transform came from, what it cost,
// and what the regions cover.
void printAtlasRoi(const Frame& frame) {
  if (!frame.job.roiDeEmphasis()) return;
  const AtlasRoiReport& r = frame.atlasReport;
  const DistanceDeEmphasis& e = frame.job.roi.deEmphasis;
  std::printf(
      "regions of interest: %zu voxels of a %dx%dx%d distance grid; %s de-emphasis over "
      "%.1f mm to %.2f\n",
      r.regionVoxels, r.distanceDims[0], r.distanceDims[1], r.distanceDims[2],
      deEmphasisName(e.mode), e.margin, e.floor);
  std::printf("  transform: %s%s%s; atlas stage %.1f s (affine %.1f s, deformable %.1f s)\n",
              r.transformSource.c_str(), r.cacheHit ? " (cache hit)" : "",
              r.cacheMiss.empty() ? "" : (" (cache " + r.cacheMiss + ", registered now)").c_str(),
              r.seconds, r.registration.affineSeconds, r.registration.deformableSeconds);
  if (!r.cacheWriteError.empty()) std::printf("  not cached: %s\n", r.cacheWriteError.c_str());
}

struct RenderOptions {
  std::string input;
  std::string output;
  std::string preset;
  std::string series;
  std::string dumpShaders;
  std::string statsFile;
  std::string fusion = "bsp";
  std::string abuffer;  // empty: the A-buffer only for scenes with translucent meshes
  int peelArray = 0;  // 0: ABufferOptions' defaults
  double poolMaxMiB = 0.0;
  std::string dchFile;
  bool reference = false;
  bool explain = false;
  CommonRenderOptions common;
  ConditionOptions conditions;
  VesselOptions vessels;
};

// The output must never replace or land inside a study the scene reads.
void refuseToOverwriteInputs(const Scene& scene, const std::string& output) {
  namespace fs = std::filesystem;
  const fs::path out = fs::weakly_canonical(fs::absolute(output));
  std::vector<std::string> inputs;
  if (!scene.path.empty() && fs::exists(scene.path)) inputs.push_back(scene.path);
  for (const auto& v : scene.volumes)
    if (!v.file.empty()) inputs.push_back(v.file);
  for (const auto& m : scene.meshes) inputs.push_back(m.file);
  for (const auto& in : inputs) {
    const fs::path p = fs::weakly_canonical(fs::absolute(in));
    const bool inside = fs::is_directory(p) && out.parent_path().string().rfind(p.string(), 0) == 0;
    if (out == p || inside)
      throw Error(output + ": refusing to write the image " + (inside ? "into" : "over") +
                  " the input " + in);
  }
}

struct RenderResult {
  Image image;
  std::string device;
  double ms = 0.0;
  double dispatchMs = -1.0;  // the GPU dispatch alone (no uploads, compilation, read-back)
  std::uint64_t samples = 0;
  std::string variant;
};

void printAllocations() {
  std::printf("GPU allocations (live):\n");
  for (const auto& a : gl::liveAllocations())
    std::printf("  %10zu bytes  %-10s %s\n", a.bytes, a.kind.c_str(), a.label.c_str());
  std::printf("  %10zu bytes  total\n", gl::liveAllocationBytes());
}

// What boundary-aware reconstruction derived for the frame, and what it holds on the GPU.
void printBoundaryAware(const BoundaryAwareData& data) {
  std::string labels;
  for (const std::string& l : data.features.labels) labels += (labels.empty() ? "" : ", ") + l;
  std::size_t support = 0, probabilities = 0;
  for (const NmdVolume& s : data.support) support += s.memoryBytes();
  for (const VoxelProbabilities& p : data.probabilities) probabilities += p.texels.size();
  const auto& g = data.support.front().grid.dims;
  std::printf(
      "boundary-aware reconstruction: %d features (%s); support over %dx%dx%d blocks "
      "(%zu bytes), voxel probabilities %zu bytes, derived in %.1f ms\n",
      data.features.count(), labels.c_str(), g[0], g[1], g[2], support, probabilities,
      data.milliseconds);
}

void printNmd(const NmdVolume& nmd, const NmdUpdateStats& update) {
  std::string materials;
  for (const auto& m : nmd.materials) materials += (materials.empty() ? "" : ", ") + m;
  const NmdGrid& g = nmd.grid;
  std::printf(
      "neighbourhood meta-data: %s over %dx%dx%d blocks of %d^3 voxels%s (%zu bytes; "
      "16^2-bin local histograms would take %zu); %d channel(s) computed in %.1f ms\n",
      materials.c_str(), g.dims[0], g.dims[1], g.dims[2], g.options.blockSize,
      g.options.overlap ? ", half-overlapping" : "", nmd.memoryBytes(),
      nmd.histogramBytes(256) * nmd.materials.size(), update.materialsComputed,
      update.milliseconds);
}

std::string joinChannels(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

RenderResult renderSingle(const RenderOptions& o, const Scene& scene) {
  Frame frame = prepareFrame(
      scene, [&](TransferFunction& tf) { applyConditionOptions(o.conditions, tf); },
      stderrProgress());
  for (const auto& w : frame.volume->warnings)
    std::fprintf(stderr, "easel: warning: %s\n", w.c_str());

  RenderResult r;
  if (o.reference) {
    ReferenceStats stats;
    const auto t0 = std::chrono::steady_clock::now();
    r.image = renderReference(frame.job, &stats);
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    r.samples = stats.samples;
    r.device = "CPU reference (double precision)";
    r.variant = "reference";
  } else {
    auto ctx = gl::createHeadlessContext(backendFromOptions(o.common));
    applyGpuBudget(o.common);
    GpuRaycaster raycaster;
    if (!o.dumpShaders.empty()) raycaster.setShaderDumpDir(o.dumpShaders);
    RaycastStats stats;
    const auto t0 = std::chrono::steady_clock::now();
    r.image = raycaster.render(frame.job, &stats);
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    r.samples = stats.samples;
    r.dispatchMs = stats.dispatchMilliseconds;
    r.device = ctx->description();
    r.variant = stats.key.name();
    if (o.explain) {
      if (frame.channels.size() > 1 || frame.channels.front().rfind("channel ", 0) != 0)
        std::printf("channels drawn: %s%s\n", joinChannels(frame.channels).c_str(),
                    frame.channels.size() == 2
                        ? (std::string(" (") + channelLayoutName(frame.job.settings.channelLayout) +
                           " layout)")
                              .c_str()
                        : "");
      std::printf("shader key:  %s\n", stats.key.name().c_str());
      for (const auto& [name, value] : stats.key.defines())
        std::printf("  #define %s %s\n", name.c_str(), value.c_str());
      if (stats.occupiedBrickFraction >= 0.0)
        std::printf("empty-space skipping: %.0f%% of bricks occupied under this TF -> %s\n",
                    100.0 * stats.occupiedBrickFraction,
                    stats.key.emptySpaceSkipping ? "used" : "left out (it only pays below 85%)");
      if (frame.job.nmd) printNmd(*frame.job.nmd, frame.nmdCache.lastUpdate());
      if (frame.job.boundary) printBoundaryAware(*frame.job.boundary);
      printVesselShift(frame);
      printAtlasRoi(frame);
      std::printf("variants compiled:\n");
      for (const auto& v : raycaster.compiledVariants()) std::printf("  %s\n", v.c_str());
      printAllocations();
    }
  }
  return r;
}

// Several volumes or meshes: the BSP raycaster, its brute-force baseline, image-level
// intermixing, or the CPU reference.
RenderResult renderFused(const RenderOptions& o, const Scene& scene) {
  FusedFrame frame = prepareFusedFrame(scene);
  for (const auto& v : frame.volumes)
    for (const auto& w : v->warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
  RenderResult r;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  if (o.reference) {
    ReferenceStats stats;
    r.image = renderFusedReference(frame.job, &stats);
    r.ms = elapsed();
    r.samples = stats.samples;
    r.device = "CPU reference (double precision, brute force)";
    r.variant = "fused-reference";
    return r;
  }
  auto ctx = gl::createHeadlessContext(backendFromOptions(o.common));
  applyGpuBudget(o.common);
  r.device = ctx->description();
  if (o.fusion == "image") {
    ImageIntermixer mixer;
    r.image = mixer.render(frame.job);
    r.ms = elapsed();
    r.variant = "image-level-intermixing";
    return r;
  }
  FusedRaycaster raycaster;
  if (!o.dumpShaders.empty()) raycaster.setShaderDumpDir(o.dumpShaders);
  FusedStats stats;
  r.image = raycaster.render(frame.job, &stats,
                             o.fusion == "brute-force" ? FusionMode::BruteForce : FusionMode::Bsp);
  r.ms = elapsed();
  r.samples = stats.samples;
  r.dispatchMs = stats.dispatchMilliseconds;
  r.variant = stats.key.name();
  if (o.explain) {
    std::printf("shader key:  %s\n", stats.key.name().c_str());
    for (const auto& [name, value] : stats.key.defines())
      std::printf("  #define %s %s\n", name.c_str(), value.c_str());
    std::printf("BSP: %d regions over %d visible volumes (built in %.3f ms)\n", stats.regions,
                stats.visibleVolumes, stats.bspMilliseconds);
    const FusedBoxes& boxes = raycaster.boxes();
    for (std::size_t b = 0; b < boxes.boxes.size(); ++b) {
      const auto& box = boxes.boxes[b];
      std::printf("  volume %d: visible index box [%g %g %g] .. [%g %g %g]\n", boxes.volumeOf[b],
                  box.lo.x, box.lo.y, box.lo.z, box.hi.x, box.hi.y, box.hi.z);
    }
    printAllocations();
  }
  return r;
}

// The DCH as CSV, plus the complexity image and the log-scale histogram beside it as PNGs.
void writeDch(const std::string& csv, const DepthComplexity& dc) {
  const std::vector<std::uint64_t> hist = depthComplexityHistogram(dc);
  writeDchCsv(csv, hist);
  const std::filesystem::path p(csv);
  const std::filesystem::path stem = p.parent_path() / p.stem();
  writeDchPng(stem.string() + "-complexity.png", stem.string() + "-histogram.png", dc, hist);
  std::fprintf(stderr,
               "easel: depth complexity histogram -> %s (+ %s-complexity.png, "
               "%s-histogram.png)\n",
               csv.c_str(), stem.string().c_str(), stem.string().c_str());
}

// Translucent meshes (or --abuffer): the A-buffer, or its CPU reference.
RenderResult renderHybrid(const RenderOptions& o, const Scene& scene) {
  HybridFrame frame = prepareHybridFrame(scene);
  for (const auto& v : frame.loaded.volumes)
    for (const auto& w : v->warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
  ABufferOptions options;
  if (!o.abuffer.empty()) options.method = parseABufferMethod(o.abuffer);
  if (o.peelArray > 0) options.peelArray = options.deepPeelArray = o.peelArray;
  options.maxPoolBytes = std::size_t(o.poolMaxMiB * 1024.0 * 1024.0);
  options.check();
  RenderResult r;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  if (o.reference) {
    HybridReferenceStats stats;
    r.image = renderHybridReference(frame.job, &stats);
    r.ms = elapsed();
    r.samples = stats.base.samples;
    r.device = "CPU reference (double precision, complete fragment lists)";
    r.variant = "abuffer-reference";
    if (!o.dchFile.empty()) writeDch(o.dchFile, stats.depthComplexity);
    return r;
  }
  auto ctx = gl::createHeadlessContext(backendFromOptions(o.common));
  applyGpuBudget(o.common);
  r.device = ctx->description();
  ABufferRenderer renderer;
  if (!o.dumpShaders.empty()) renderer.setShaderDumpDir(o.dumpShaders);
  ABufferStats st;
  r.image = renderer.render(frame.job, options, &st);
  r.ms = elapsed();
  r.samples = st.samples;
  r.dispatchMs = st.resolveMilliseconds;
  r.variant = std::string("abuffer-") + abufferMethodName(options.method);
  const int w = frame.job.fused.settings.width, h = frame.job.fused.settings.height;
  if (!o.dchFile.empty()) writeDch(o.dchFile, DepthComplexity{w, h, st.depthComplexity});
  if (o.explain) {
    std::printf("A-buffer: %s, %llu fragments (pool %zu, grown %d times), %llu dropped\n",
                abufferMethodName(options.method), (unsigned long long)st.fragments,
                st.poolCapacity, st.poolGrowths, (unsigned long long)st.dropped);
    std::printf("  build %.2f ms, classify %.2f ms, resolve %.2f ms\n", st.buildMilliseconds,
                st.classifyMilliseconds, st.resolveMilliseconds);
    std::printf("  one program per non-empty bucket:\n");
    for (const BucketReport& b : st.buckets)
      std::printf("    %-5s array %4d: %7u pixels, %6u work groups, program %s\n",
                  b.bucket.peel ? "peel" : "ppao", b.bucket.arraySize, b.population,
                  b.dispatchGroups, b.program.c_str());
    if (st.maxPasses > 1) std::printf("  deepest pixel: %u peeling passes\n", st.maxPasses);
    printAllocations();
  }
  return r;
}

void run(const RenderOptions& o) {
  Scene scene = sceneForInput(o.input);
  if (!o.series.empty())
    for (auto& v : scene.volumes) v.series = o.series;
  if (!o.preset.empty() && !o.common.tfFile.empty())
    throw Error("--preset and --tf both choose the transfer function; give one");
  if (!o.preset.empty())
    for (auto& v : scene.volumes) v.transferFunction = o.preset;
  applyTransferFunctionFile(o.common, scene);
  applyChannelOptions(o.common, scene);
  applyCommonOptions(o.common, scene.render);
  applyVesselOptions(o.vessels, scene);
  std::string output = o.output.empty() ? scene.output : o.output;
  if (output.empty())
    throw Error("no output file: pass -o out.png (or set \"output\" in the scene)");

  refuseToOverwriteInputs(scene, output);
  refuseConditionOptionsForFusion(o.conditions, scene);
  const bool hybrid = needsABuffer(scene) || !o.abuffer.empty();
  if (hybrid && o.fusion != "bsp")
    throw Error("--fusion " + o.fusion + " compares the fused renderer's baselines; this scene is " +
                "drawn through the A-buffer (translucent meshes): compare with --abuffer METHOD");
  if (!hybrid && !o.dchFile.empty())
    throw Error(
        "--dch reports the A-buffer's depth complexity: the scene has no translucent "
        "mesh; pass --abuffer METHOD to draw it through the A-buffer");
  const RenderResult r = hybrid               ? renderHybrid(o, scene)
                         : needsFusion(scene) ? renderFused(o, scene)
                                              : renderSingle(o, scene);
  const Image& image = r.image;
  writeImage(image, output);
  std::fprintf(stderr, "easel: %s -> %s (%dx%d, %s, %.1f ms, %llu samples, %s)\n", o.input.c_str(),
               output.c_str(), image.width, image.height, r.variant.c_str(), r.ms,
               (unsigned long long)r.samples, r.device.c_str());
  if (!o.statsFile.empty()) {
    const nlohmann::json stats = {
        {"input", o.input},       {"output", output},   {"width", image.width},
        {"height", image.height}, {"ms", r.ms},         {"samples", r.samples},
        {"variant", r.variant},   {"device", r.device}, {"dispatch_ms", r.dispatchMs}};
    std::ofstream s(o.statsFile);
    s << stats.dump(1) << "\n";
    if (!s) throw Error(o.statsFile + ": cannot write the stats file");
  }
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene, study or phantom to an image");
  cmd->add_option("input", o->input,
                  "scene.json, a volume file, a DICOM directory, or "
                  "phantom:torso|vessels|partial-volume|air-pockets|sinus|dual-energy")
      ->required();
  cmd->add_option("-o,--output", o->output, "Output image (PNG)");
  cmd->add_option("--preset", o->preset, "Transfer-function preset for the volume (e.g. ct-bone)");
  cmd->add_option("--series", o->series, "DICOM SeriesInstanceUID to load from a directory");
  cmd->add_flag("--reference", o->reference, "Render with the CPU reference instead of the GPU");
  cmd->add_option("--fusion", o->fusion,
                  "Fused scenes (several volumes or meshes): bsp (default), brute-force (every "
                  "volume tested at every sample) or image (image-level intermixing baseline)")
      ->check(CLI::IsMember({"bsp", "brute-force", "image"}));
  cmd->add_option("--abuffer", o->abuffer,
                  "Draw through the A-buffer (default for scenes with translucent meshes, "
                  "ppao+ppdp): static (one 64-entry array, drops deeper fragments), ppao "
                  "(buckets by depth complexity), ppdp (per-pixel depth peeling) or ppao+ppdp")
      ->check(CLI::IsMember({"static", "ppao", "ppdp", "ppao+ppdp"}));
  cmd->add_option("--peel-array", o->peelArray, "Fragments per ppDP pass (default 8)")
      ->check(CLI::Range(1, kMaxArraySize));
  cmd->add_option("--abuffer-pool-max", o->poolMaxMiB,
                  "Upper bound of the A-buffer fragment pool in MiB (default: the GPU's "
                  "GL_MAX_SHADER_STORAGE_BLOCK_SIZE)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--dch", o->dchFile,
                  "Write the A-buffer's depth complexity histogram as CSV, with the complexity "
                  "image and the log-scale histogram as PNGs beside it");
  cmd->add_flag("--explain", o->explain,
                "Print the shader key, compiled variants and live GPU allocations");
  cmd->add_option("--dump-shaders", o->dumpShaders, "Write every assembled shader variant here");
  cmd->add_option("--stats", o->statsFile, "Write timing and sample counts as JSON");
  addCommonRenderOptions(*cmd, o->common);
  addConditionOptions(*cmd, o->conditions);
  addVesselOptions(*cmd, o->vessels);
  cmd->callback([o, &exitCode] {
    run(*o);
    exitCode = 0;
  });
}

}  // namespace easel::app
