// easel quality: the speed/accuracy ladder of a scene (renderer/quality/quality_ladder.h) as CSV.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/commands.h"
#include "app/options.h"
#include "data/error.h"
#include "renderer/frame_setup.h"
#include "renderer/gl/context.h"
#include "renderer/quality/quality_ladder.h"

namespace easel::app {

namespace {

struct QualityCommandOptions {
  std::string input, output, preset;
  int frames = 5;
  bool quick = false;
  CommonRenderOptions common;
};

void runQuality(const QualityCommandOptions& o) {
  Scene scene = sceneForInput(o.input);
  if (!o.preset.empty())
    for (auto& v : scene.volumes) v.transferFunction = o.preset;
  applyTransferFunctionFile(o.common, scene);
  applyChannelOptions(o.common, scene);
  // Ladders are for comparing settings: a small default image keeps the CPU reference at step
  // 1/16 affordable (the scene's own size applies only when --size is not given).
  scene.render.width = scene.render.height = 128;
  applyCommonOptions(o.common, scene.render);
  applyGpuBudget(o.common);
  if (o.frames < 1 || o.frames > 1000) throw Error("--frames must be 1..1000");
  const Frame frame = prepareFrame(scene);
  auto ctx = gl::createHeadlessContext(backendFromOptions(o.common));
  GpuRaycaster gpu;
  QualityOptions q;
  q.frames = o.frames;
  q.quick = o.quick;
  const auto rows = runQualityLadder(gpu, frame.job, q, [](const std::string& what) {
    std::fprintf(stderr, "easel quality: %s\n", what.c_str());
  });
  const std::string csv = "# device: " + ctx->description() + "; input: " + o.input + "\n" +
                          qualityCsv(rows);
  if (o.output.empty()) {
    std::fputs(csv.c_str(), stdout);
    return;
  }
  std::ofstream out(o.output, std::ios::binary | std::ios::trunc);
  out << csv;
  if (!out) throw Error(o.output + ": cannot write the ladder CSV");
}

}  // namespace

void addQualityCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<QualityCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "quality", "Time every speed/accuracy setting and measure its error against the CPU "
                 "reference at the finest setting (CSV; plot with scripts/quality_plot.py)");
  cmd->add_option("input", opts->input, "scene.json, a volume file, a DICOM directory, or phantom:NAME")
      ->required();
  cmd->add_option("-o,--output", opts->output, "CSV file (default: standard output)");
  cmd->add_option("--preset", opts->preset, "Transfer-function preset for the volume");
  cmd->add_option("--frames", opts->frames, "Timed frames per setting (median reported)");
  cmd->add_flag("--quick", opts->quick, "Fewer settings per knob (smoke runs)");
  addCommonRenderOptions(*cmd, opts->common);
  cmd->callback([opts, &exitCode] {
    runQuality(*opts);
    exitCode = 0;
  });
}

}  // namespace easel::app
