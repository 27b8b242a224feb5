// easel view [INPUT]: the interactive window (app/viewer/viewer_window.h). This file only maps
// the command line onto it: the options every input opened in the window gets, and the window's
// own switches.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <system_error>

#include "app/commands.h"
#include "app/condition_options.h"
#include "app/options.h"
#include "app/vessel_options.h"
#include "app/viewer/viewer_window.h"

namespace easel::app {

namespace {

struct ViewOptions {
  ViewerConfig window;
  CommonRenderOptions common;
  ConditionOptions conditions;
  VesselOptions vessels;
};

// The request's DICOM series on the scene's only volume. A scene names its series per volume; a
// phantom or a volume file has none. A path that does not exist is left to the loader.
void applySeries(const OpenRequest& request, Scene& scene) {
  if (request.series.empty()) return;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(request.input);
  const bool dicom = fs::is_directory(p, ec) || p.extension() == ".dcm" || p.extension() == ".DCM";
  if (p.extension() == ".json" || scene.volumes[0].file.empty() || (fs::exists(p, ec) && !dicom))
    throw Error(request.input + ": a series (" + request.series +
                ") picks one of a DICOM folder's series; this is not a DICOM folder or file");
  scene.volumes[0].series = request.series;
}

// What the window draws for an input, with the command line's options applied (to the first
// input and to every file opened later).
ViewerScene loadForView(const ViewOptions& o, const OpenRequest& request,
                        const Progress& progress) {
  const std::string& input = request.input;
  Scene scene = sceneForInput(input);
  applySeries(request, scene);
  applyTransferFunctionFile(o.common, scene);
  applyChannelOptions(o.common, scene);
  applyCommonOptions(o.common, scene.render);
  applyVesselOptions(o.vessels, scene);
  if (o.common.size.empty()) scene.render.width = scene.render.height = 512;
  refuseConditionOptionsForFusion(o.conditions, scene);
  ViewerScene v;
  v.input = input;
  v.series = request.series;
  if (needsABuffer(scene)) {
    v.hybrid = std::make_unique<HybridFrame>(prepareHybridFrame(scene));
  } else if (needsFusion(scene)) {
    v.fused = std::make_unique<FusedFrame>(prepareFusedFrame(scene));
  } else {
    v.single = std::make_unique<Frame>(prepareFrame(
        scene, [&](TransferFunction& tf) { applyConditionOptions(o.conditions, tf); }, progress));
  }
  return v;
}

}  // namespace

void addViewCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<ViewOptions>();
  ViewerConfig& w = o->window;
  CLI::App* cmd = app.add_subcommand("view", "Open an interactive window");
  cmd->add_option("input", w.input, "Scene, study or phantom:NAME (default phantom:torso)");
  cmd->add_option("--screenshot", w.screenshot,
                  "On exit, save the rendered image (full quality, no panel) to this PNG");
  cmd->add_flag("--exit", w.exitAfterFirstFrame,
                "Exit once a full-quality frame is shown (after --script, if given)");
  cmd->add_option("--script", w.script, "Replay input events from this JSON file");
  cmd->add_option("--save-scene", w.saveScene,
                  "On exit, save the session (camera, settings, controls) as a scene file");
  cmd->add_option("--target-ms", w.targetMs,
                  "Frame time to hold while interacting (default 50): coarser while dragging");
  cmd->add_flag("--frame-log", w.frameLog, "Print each frame's quality rung and time");
  cmd->add_flag("!--no-panel", w.panel, "No ImGui panel");
  cmd->add_option("--series", w.series,
                  "DICOM SeriesInstanceUID to open from the input folder (default: most slices)");
  addCommonRenderOptions(*cmd, o->common);
  addConditionOptions(*cmd, o->conditions);
  addVesselOptions(*cmd, o->vessels);
  cmd->callback([o, &exitCode] {
    ViewerConfig config = o->window;
    const ViewOptions* options = o.get();
    config.load = [options](const OpenRequest& request, const Progress& progress) {
      return loadForView(*options, request, progress);
    };
    runViewer(config);
    exitCode = 0;
  });
}

}  // namespace easel::app
