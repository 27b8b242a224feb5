// easel render INPUT -o out.png: a scene file, a study (file or DICOM directory) or a phantom,
// drawn headlessly by the GPU raycaster (or by the CPU reference with --reference).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/condition_options.h"
#include "app/options.h"
#include "app/vessel_options.h"
#include "data/error.h"
#include "data/io/load_volume.h"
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
  std::printf("regions of interest: %zu voxels of a %dx%dx%d distance grid; %s de-emphasis over "
              "%.1f mm to %.2f\n",
              r.regionVoxels, r.distanceDims[0], r.distanceDims[1], r.distanceDims[2],
              deEmphasisName(e.mode), e.margin, e.floor);
  std::printf("  transform: %s%s%s; atlas stage %.1f s (affine %.1f s, deformable %.1f s)\n",
              r.transformSource.c_str(), r.cacheHit ? " (cache hit)" : "",
              r.cacheMiss.empty() ? "" : (" (cache " + r.cacheMiss + ", registered now)").c_str(),
              r.seconds, r.registration.affineSeconds, r.registration.deformableSeconds);
  if (!r.cacheWriteError.empty())
    std::printf("  not cached: %s\n", r.cacheWriteError.c_str());
}

struct RenderOptions {
  std::string input;
  std::string output;
  std::string preset;
  std::string series;
  std::string dumpShaders;
  std::string statsFile;
  std::string fusion = "bsp";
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
  std::printf("boundary-aware reconstruction: %d features (%s); support over %dx%dx%d blocks "
              "(%zu bytes), voxel probabilities %zu bytes, derived in %.1f ms\n",
              data.features.count(), labels.c_str(), g[0], g[1], g[2], support, probabilities,
              data.milliseconds);
}

void printNmd(const NmdVolume& nmd, const NmdUpdateStats& update) {
  std::string materials;
  for (const auto& m : nmd.materials) materials += (materials.empty() ? "" : ", ") + m;
  const NmdGrid& g = nmd.grid;
  std::printf("neighbourhood meta-data: %s over %dx%dx%d blocks of %d^3 voxels%s (%zu bytes; "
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
  for (const auto& w : frame.volume->warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());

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
                    stats.key.emptySpaceSkipping ? "used"
                                                 : "left out (it only pays below 85%)");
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
  if (output.empty()) throw Error("no output file: pass -o out.png (or set \"output\" in the scene)");

  refuseToOverwriteInputs(scene, output);
  refuseConditionOptionsForFusion(o.conditions, scene);
  const RenderResult r = needsFusion(scene) ? renderFused(o, scene) : renderSingle(o, scene);
  const Image& image = r.image;
  writeImage(image, output);
  std::fprintf(stderr, "easel: %s -> %s (%dx%d, %s, %.1f ms, %llu samples, %s)\n",
               o.input.c_str(), output.c_str(), image.width, image.height, r.variant.c_str(), r.ms,
               (unsigned long long)r.samples, r.device.c_str());
  if (!o.statsFile.empty()) {
    const nlohmann::json stats = {{"input", o.input},     {"output", output},
                                  {"width", image.width}, {"height", image.height},
                                  {"ms", r.ms},           {"samples", r.samples},
                                  {"variant", r.variant}, {"device", r.device},
                                  {"dispatch_ms", r.dispatchMs}};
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
