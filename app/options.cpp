#include "app/options.h"

#include <CLI/CLI.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <vector>

#include <nlohmann/json.hpp>

#include "data/error.h"
#include "tf/tf_file.h"
#include "renderer/gl/objects.h"

namespace easel::app {

void addCommonRenderOptions(CLI::App& cmd, CommonRenderOptions& o) {
  cmd.add_option("--size", o.size, "Image size WxH (e.g. 512x512)");
  cmd.add_option("--step", o.step, "Sample step in units of the smallest voxel spacing");
  cmd.add_option("--kernel", o.kernel, "Reconstruction: nearest, trilinear or tricubic");
  cmd.add_flag("--shading", o.shading, "Blinn-Phong gradient shading");
  cmd.add_flag("--no-shading", o.noShading, "No shading (overrides the scene)");
  cmd.add_flag("--no-skip", o.noSkip, "Disable empty-space skipping");
  cmd.add_option("--skip-block", o.skipBlock, "Empty-space skipping block edge in voxels");
  cmd.add_option("--early-termination", o.earlyTermination,
                 "Stop a ray when its opacity reaches this (1 = never)");
  cmd.add_option("--opacity-correction", o.opacityCorrection,
                 "Opacity correction for the step: table (per TF entry) or per-sample");
  cmd.add_option("--tf-eval", o.tfEvaluation,
                 "Transfer-function evaluation: table (baked) or analytic (from the widgets)");
  cmd.add_option("--tf-table-size", o.tfTableSize, "Entries of the baked TF table (2..65536)");
  cmd.add_option("--classification", o.classification,
                 "post (default), pre (blurry baseline) or pre-integrated");
  cmd.add_option("--preintegration-size", o.preIntegrationSize,
                 "Entries per axis of the pre-integration table (2..4096)");
  cmd.add_option("--reconstruction", o.reconstruction,
                 "standard (default) or boundary-aware (one signal per labelled feature)");
  cmd.add_option("--wide-kernel", o.wideKernel,
                 "Boundary-aware kernel near boundaries: gaussian (default) or tent");
  cmd.add_option("--wide-sigma", o.wideSigma,
                 "Boundary-aware Gaussian kernel sigma in voxels (0..4, default 1)");
  cmd.add_option("--wide-footprint", o.wideFootprint,
                 "Boundary-aware wide kernel footprint: 3 (default, the 3^3 nearest voxels) or 4");
  cmd.add_option("--tf", o.tfFile,
                 "Transfer-function file for every volume (Easel JSON, ParaView colour map, "
                 "Slicer .vp)");
  cmd.add_option("--tf-channels", o.tfChannels,
                 "Channels the transfer function reads, by name or index: one for a 1D "
                 "function, two (\"80 kV,140 kV\") for a function over two channels");
  cmd.add_flag("--dual-energy", o.dualEnergy,
               "The input is a DICOM folder holding a dual-energy pair (two series of one "
               "study at two kV): open it as one two-channel volume");
  cmd.add_option("--backend", o.backend,
                 "GL backend: auto, egl-device, egl-surfaceless, osmesa, glfw "
                 "(default: $EASEL_GL_BACKEND or auto)");
  cmd.add_option("--gpu-budget", o.gpuBudgetMiB,
                 "GPU memory budget in MiB (software GL has no memory query)");
  cmd.add_option("--crop-box", o.cropBox,
                 "Keep only the world-space box x0,y0,z0,x1,y1,z1 (mm) of the volumes "
                 "(replaces the scene's; docs/clipping.md)");
  cmd.add_option("--clip-plane", o.clipPlanes,
                 "Clip plane px,py,pz,nx,ny,nz (world mm): the side the normal points to is "
                 "kept (repeatable, at most 4; replaces the scene's)")
      ->allow_extra_args(false);
  cmd.add_flag("--no-clip", o.noClip, "Ignore the scene's crop box and clip planes");
}

namespace {

// "a,b,c,d,e,f" -> six finite numbers; `option` and `meaning` word the error.
std::array<double, 6> sixNumbers(const std::string& option, const std::string& text,
                                 const std::string& meaning) {
  std::array<double, 6> v{};
  std::size_t start = 0;
  for (int i = 0; i < 6; ++i) {
    const std::size_t comma = text.find(',', start);
    const bool last = i == 5;
    if (last != (comma == std::string::npos))
      throw Error(option + " '" + text + "': expected six comma-separated numbers " + meaning);
    const std::string part = text.substr(start, last ? std::string::npos : comma - start);
    std::size_t used = 0;
    try {
      v[std::size_t(i)] = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size() || !std::isfinite(v[std::size_t(i)]))
      throw Error(option + " '" + text + "': '" + part + "' is not a finite number (expected " +
                  meaning + ")");
    start = comma + 1;
  }
  return v;
}

void applyClipOptions(const CommonRenderOptions& o, RenderSettings& s) {
  if (o.noClip && (!o.cropBox.empty() || !o.clipPlanes.empty()))
    throw Error("--no-clip contradicts --crop-box / --clip-plane");
  if (o.noClip) s.clipping = Clipping{};
  if (!o.cropBox.empty()) {
    const auto v = sixNumbers("--crop-box", o.cropBox, "x0,y0,z0,x1,y1,z1");
    Clipping c;
    c.cropBox = CropBox{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
    c.validate("--crop-box '" + o.cropBox + "'");
    s.clipping.cropBox = c.cropBox;
  }
  if (!o.clipPlanes.empty()) {
    Clipping c;
    for (const std::string& text : o.clipPlanes) {
      const auto v = sixNumbers("--clip-plane", text, "px,py,pz,nx,ny,nz");
      c.planes.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
      c.validate("--clip-plane '" + text + "'");
    }
    s.clipping.planes = c.planes;
  }
}

}  // namespace

void applyCommonOptions(const CommonRenderOptions& o, RenderSettings& s) {
  if (!o.size.empty()) {
    static const std::regex re(R"((\d{1,5})x(\d{1,5}))");
    std::smatch m;
    if (!std::regex_match(o.size, m, re))
      throw Error("--size '" + o.size + "': expected WIDTHxHEIGHT, e.g. 512x512");
    s.width = std::stoi(m[1]);
    s.height = std::stoi(m[2]);
    if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
      throw Error("--size '" + o.size + "': each side must be 1..16384 pixels");
  }
  if (o.step) {
    if (!(*o.step > 0.0) || *o.step > 64.0)
      throw Error("--step " + std::to_string(*o.step) + ": must be in (0, 64] voxels");
    s.step = *o.step;
  }
  if (!o.kernel.empty()) {
    const auto k = kernelFromName(o.kernel);
    if (!k) throw Error("--kernel '" + o.kernel + "': expected nearest, trilinear or tricubic");
    s.kernel = *k;
  }
  if (o.shading && o.noShading) throw Error("--shading and --no-shading contradict each other");
  if (o.shading) s.shading = true;
  if (o.noShading) s.shading = false;
  if (o.noSkip) s.emptySpaceSkipping = false;
  if (o.skipBlock) {
    if (*o.skipBlock < 1 || *o.skipBlock > 256)
      throw Error("--skip-block " + std::to_string(*o.skipBlock) + ": must be 1..256 voxels");
    s.skipBlock = *o.skipBlock;
  }
  if (!o.opacityCorrection.empty()) {
    const auto c = opacityCorrectionFromName(o.opacityCorrection);
    if (!c)
      throw Error("--opacity-correction '" + o.opacityCorrection +
                  "': expected table or per-sample");
    s.opacityCorrection = *c;
  }
  if (!o.tfEvaluation.empty()) {
    const auto e = tfEvaluationFromName(o.tfEvaluation);
    if (!e) throw Error("--tf-eval '" + o.tfEvaluation + "': expected table or analytic");
    s.tfEvaluation = *e;
  }
  if (o.tfTableSize) {
    if (*o.tfTableSize < 2 || *o.tfTableSize > 65536)
      throw Error("--tf-table-size " + std::to_string(*o.tfTableSize) + ": must be 2..65536");
    s.tfTableSize = *o.tfTableSize;
  }
  if (!o.classification.empty()) {
    const auto c = classificationFromName(o.classification);
    if (!c)
      throw Error("--classification '" + o.classification +
                  "': expected post, pre or pre-integrated");
    s.classification = *c;
  }
  if (o.preIntegrationSize) {
    if (*o.preIntegrationSize < 2 || *o.preIntegrationSize > 4096)
      throw Error("--preintegration-size " + std::to_string(*o.preIntegrationSize) +
                  ": must be 2..4096");
    s.preIntegrationSize = *o.preIntegrationSize;
  }
  if (!o.reconstruction.empty()) {
    const auto r = reconstructionFromName(o.reconstruction);
    if (!r)
      throw Error("--reconstruction '" + o.reconstruction +
                  "': expected standard or boundary-aware");
    s.reconstruction = *r;
  }
  if (!o.wideKernel.empty()) {
    const auto k = wideKernelFromName(o.wideKernel);
    if (!k) throw Error("--wide-kernel '" + o.wideKernel + "': expected gaussian or tent");
    s.boundaryAware.wideKernel = *k;
  }
  if (o.wideSigma) s.boundaryAware.sigma = *o.wideSigma;
  if (o.wideFootprint) s.boundaryAware.footprint = *o.wideFootprint;
  if (!o.wideKernel.empty() || o.wideSigma || o.wideFootprint)
    s.boundaryAware.validate("--wide-kernel/--wide-sigma/--wide-footprint");
  if (o.earlyTermination) {
    if (!(*o.earlyTermination > 0.0 && *o.earlyTermination <= 1.0))
      throw Error("--early-termination must be in (0, 1]");
    s.earlyTermination = *o.earlyTermination;
  }
  applyClipOptions(o, s);
}

void applyChannelOptions(const CommonRenderOptions& o, Scene& scene) {
  std::vector<std::string> channels;
  if (!o.tfChannels.empty()) {
    std::string rest = o.tfChannels;
    for (std::size_t comma; (comma = rest.find(',')) != std::string::npos;) {
      channels.push_back(rest.substr(0, comma));
      rest = rest.substr(comma + 1);
    }
    channels.push_back(rest);
    for (const std::string& c : channels)
      if (c.empty() || channels.size() > 2)
        throw Error("--tf-channels '" + o.tfChannels +
                    "': expected one or two channel names or indices, separated by a comma");
  }
  for (VolumeEntry& v : scene.volumes) {
    if (o.dualEnergy) {
      if (v.file.empty() || !v.channels.empty())
        throw Error("--dual-energy opens a DICOM folder holding a dual-energy pair; '" +
                    (v.where.empty() ? scene.path : v.where) + "' is not given as one");
      v.dualEnergy = true;
    }
    if (!channels.empty()) {
      v.tfChannels = channels;
      v.tfChannelsWhere = "--tf-channels";
    }
  }
}

void applyTransferFunctionFile(const CommonRenderOptions& o, Scene& scene) {
  if (o.tfFile.empty()) return;
  TransferFunctionSpec spec;
  spec.name = "--tf " + o.tfFile;
  spec.file = o.tfFile;
  spec.json = nlohmann::json{{"file", o.tfFile}}.dump();
  spec.where = "--tf";
  spec.source = "--tf";
  (void)transferFunctionFromSpec(spec);  // a bad file is reported before anything is loaded
  scene.transferFunctions[spec.name] = spec;
  for (auto& v : scene.volumes) v.transferFunction = spec.name;
}

gl::Backend backendFromOptions(const CommonRenderOptions& o) {
  return o.backend.empty() ? gl::Backend::Auto : gl::parseBackend(o.backend);
}

void applyGpuBudget(const CommonRenderOptions& o) {
  if (!o.gpuBudgetMiB) return;
  if (!(*o.gpuBudgetMiB > 0.0)) throw Error("--gpu-budget must be a positive number of MiB");
  gl::setGpuBudget(std::size_t(*o.gpuBudgetMiB * 1024.0 * 1024.0));
}

}  // namespace easel::app
