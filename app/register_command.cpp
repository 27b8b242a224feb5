// easel register FIXED MOVING -o field.nii.gz: registers MOVING (an atlas template) to FIXED
// (the patient) and writes the transform as a displacement field on FIXED's lattice
// (classify/registration/transform_file.h), which a scene's "atlas" can name as its transform.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/commands.h"
#include "app/vessel_options.h"
#include "classify/registration/registration.h"
#include "classify/registration/registration_grid.h"
#include "classify/registration/transform_file.h"
#include "data/error.h"
#include "data/io/write_volume.h"
#include "renderer/frame_setup.h"

namespace easel::app {

namespace {

struct RegisterOptions {
  std::string fixed, moving, output, method = "morphons", labels, labelsOutput;
  int levels = 0, iterations = 0, threads = 0;
  bool noAffine = false, affineOnly = false;
};

ScalarGrid studyValues(const std::string& input, Volume* kept = nullptr) {
  const Scene scene = sceneForInput(input);
  if (scene.volumes.size() != 1)
    throw Error(input + ": registration takes one volume; the scene has " +
                std::to_string(scene.volumes.size()));
  Volume v = loadSceneVolume(scene.volumes.front());
  for (const auto& w : v.warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
  std::size_t replaced = 0;
  ScalarGrid g = physicalValues(v, &replaced);
  if (replaced)
    std::fprintf(stderr,
                 "easel: warning: %s: %zu NaN/Inf voxels registered as the smallest value\n",
                 input.c_str(), replaced);
  if (kept) *kept = std::move(v);
  return g;
}

void runRegister(const RegisterOptions& o) {
  if (o.noAffine && o.affineOnly)
    throw Error("--no-affine and --affine-only leave nothing to do; give at most one");
  if (!o.labelsOutput.empty() && o.labels.empty())
    throw Error("--labels-output needs --labels (the moving image's label volume)");
  RegistrationOptions options;
  options.method = parseRegistrationMethod(o.method);
  options.affine = !o.noAffine;
  options.deformable = !o.affineOnly;
  options.levels = o.levels;
  options.iterations = o.iterations;
  options.threads = o.threads;
  Volume fixedVolume;
  const ScalarGrid fixed = studyValues(o.fixed, &fixedVolume);
  const ScalarGrid moving = studyValues(o.moving);
  RegistrationReport report;
  const SpatialTransform t = registerImages(fixed, moving, options, stderrProgress(), &report);
  writeTransformField(t, fixed.dims, fixed.voxelToWorld, o.output);
  std::printf(
      "registered %s (%dx%dx%d) to %s (%dx%dx%d) by %s: affine %.2f s, deformable %.2f s "
      "over %zu levels -> %s\n",
      o.moving.c_str(), moving.dims[0], moving.dims[1], moving.dims[2], o.fixed.c_str(),
      fixed.dims[0], fixed.dims[1], fixed.dims[2],
      options.deformable ? o.method.c_str() : "affine only", report.affineSeconds,
      report.deformableSeconds, report.levels.size(), o.output.c_str());
  if (o.labels.empty()) return;
  const ScalarGrid labels = studyValues(o.labels);
  if (labels.dims != moving.dims)
    throw Error(o.labels + ": the labels are not on the moving image's grid");
  const ScalarGrid warped = resampleLabels(labels, t, fixed.dims, fixed.voxelToWorld);
  Volume out = toVolume(warped, fixedVolume.source);
  writeVolume(out, o.labelsOutput);
  std::printf("labels %s carried to %s -> %s\n", o.labels.c_str(), o.fixed.c_str(),
              o.labelsOutput.c_str());
}

}  // namespace

void addRegisterCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<RegisterOptions>();
  CLI::App* cmd =
      app.add_subcommand("register",
                         "Register a moving image (an atlas template) to a fixed one; writes the "
                         "displacement field as NIfTI");
  cmd->add_option("fixed", o->fixed,
                  "The fixed image (the patient): file, DICOM folder or phantom:NAME")
      ->required();
  cmd->add_option("moving", o->moving, "The moving image (the atlas template)")->required();
  cmd->add_option("-o,--output", o->output, "Displacement field (.nii or .nii.gz)")->required();
  cmd->add_option("--method", o->method, "morphons (default, phase-based) or demons");
  cmd->add_option("--levels", o->levels, "Pyramid levels (0: automatic)");
  cmd->add_option("--iterations", o->iterations, "Iterations per level (0: the method's default)");
  cmd->add_option("--threads", o->threads, "Threads (0: all cores)");
  cmd->add_flag("--no-affine", o->noAffine, "Skip the affine pre-alignment (images share a frame)");
  cmd->add_flag("--affine-only", o->affineOnly, "Stop after the affine pre-alignment");
  cmd->add_option("--labels", o->labels, "The moving image's label volume, carried to the fixed");
  cmd->add_option("--labels-output", o->labelsOutput, "Where the carried labels go (.nii.gz)");
  cmd->callback([o, &exitCode] {
    runRegister(*o);
    exitCode = 0;
  });
}

}  // namespace easel::app
