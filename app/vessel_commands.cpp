// easel vesselness INPUT -o out.nii.gz: Sato's multi-scale line filter of a study.
// easel tune-vessels INPUT -o shift.nii.gz: the local vessel-widget shift field of a scene.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "app/commands.h"
#include "app/vessel_options.h"
#include "classify/vesselness.h"
#include "data/error.h"
#include "data/io/write_volume.h"
#include "renderer/frame_setup.h"

namespace easel::app {

namespace {

struct VesselnessCommandOptions {
  std::string input, output, measure = "sato-itk", polarity = "bright";
  VesselnessOptions filter;
};

void runVesselness(const VesselnessCommandOptions& o) {
  VesselnessOptions f = o.filter;
  const auto measure = vesselnessMeasureFromName(o.measure);
  if (!measure) throw Error("--measure '" + o.measure + "' is not sato-itk or sato-gamma");
  const auto polarity = vesselPolarityFromName(o.polarity);
  if (!polarity) throw Error("--polarity '" + o.polarity + "' is not bright or dark");
  f.measure = *measure;
  f.polarity = *polarity;
  f.validate("command line");
  const Scene scene = sceneForInput(o.input);
  if (scene.volumes.size() != 1)
    throw Error(o.input + ": vesselness filters one volume; the scene has " +
                std::to_string(scene.volumes.size()));
  const Volume v = loadSceneVolume(scene.volumes.front());
  for (const auto& w : v.warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
  std::size_t replaced = 0;
  const ScalarGrid values = physicalValues(v, &replaced);
  if (replaced)
    std::fprintf(stderr, "easel: warning: %zu NaN/Inf voxels filtered as the smallest value\n",
                 replaced);
  const auto t0 = std::chrono::steady_clock::now();
  const ScalarGrid r = vesselness(values, f, stderrProgress());
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  Volume out = toVolume(r, v.source);
  writeVolume(out, o.output);
  std::printf(
      "vesselness (%s, %s, sigma %.2f mm x %d scales) of %dx%dx%d voxels in %.0f ms -> %s\n",
      o.measure.c_str(), o.polarity.c_str(), f.sigma1, f.scales, v.dims()[0], v.dims()[1],
      v.dims()[2], ms, o.output.c_str());
}

struct TuneOptions {
  std::string input, output;
  bool explain = false;
  VesselOptions vessels;
};

void runTune(const TuneOptions& o) {
  Scene scene = sceneForInput(o.input);
  applyVesselOptions(o.vessels, scene);
  const VolumeEntry* entry = nullptr;
  for (const VolumeEntry& v : scene.volumes)
    if (v.visible) entry = entry ? entry : &v;
  if (!entry || !entry->vesselShift.enabled)
    throw Error(o.input +
                ": nothing to tune: give --vessel-widget LABEL or a scene whose volume "
                "has a \"vessel_shift\" block");
  if (!entry->vesselShift.field.empty())
    throw Error(o.input + ": the volume's vessel_shift already reads the field " +
                entry->vesselShift.field + "; remove \"field\" to tune a new one");
  const Frame frame = prepareFrame(scene, {}, stderrProgress());
  Volume out = toVolume(*frame.job.vesselShift.field, frame.volume->source);
  writeVolume(out, o.output);
  if (o.explain) printVesselShift(frame);
  const glm::dvec2 r = frame.job.vesselShift.range();
  std::printf("vessel shift field %dx%dx%d, shifts in [%.1f, %.1f] HU -> %s\n", out.dims()[0],
              out.dims()[1], out.dims()[2], r.x, r.y, o.output.c_str());
}

}  // namespace

void addVesselnessCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<VesselnessCommandOptions>();
  CLI::App* cmd = app.add_subcommand("vesselness", "Sato vesselness of a study, written as NIfTI");
  cmd->add_option("input", o->input, "A study (file or DICOM directory), scene or phantom:NAME")
      ->required();
  cmd->add_option("-o,--output", o->output, "Output volume (.nii or .nii.gz)")->required();
  cmd->add_option("--sigma1", o->filter.sigma1, "Smallest scale in mm (default 1)");
  cmd->add_option("--scales", o->filter.scales,
                  "Number of scales, sigma_i = sigma1 * sqrt(2)^(i-1) (default 3)");
  cmd->add_option("--measure", o->measure, "sato-itk (default) or sato-gamma");
  cmd->add_option("--polarity", o->polarity, "bright (default) or dark vessels");
  cmd->add_option("--threads", o->filter.threads, "Threads (0: all cores)");
  cmd->callback([o, &exitCode] {
    runVesselness(*o);
    exitCode = 0;
  });
}

void addTuneVesselsCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tune-vessels", "Tune the local vessel-widget shift field of a scene, written as NIfTI");
  cmd->add_option("input", o->input, "A scene (its volume's vessel_shift block) or a study")
      ->required();
  cmd->add_option("-o,--output", o->output, "Output shift field (.nii or .nii.gz)")->required();
  cmd->add_flag("--explain", o->explain, "Print the tuning's candidates, times and cache use");
  addVesselOptions(*cmd, o->vessels);
  cmd->callback([o, &exitCode] {
    runTune(*o);
    exitCode = 0;
  });
}

}  // namespace easel::app
