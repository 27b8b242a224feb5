#include "data/scene/scene.h"

#include <tuple>
#include <utility>

#include "data/enum_names.h"

namespace easel {

namespace {
// Collects the first difference; later comparisons are skipped once one is found.
class Differ {
 public:
  template <class T>
  void operator()(const std::string& what, const T& a, const T& b) {
    if (first_.empty() && !(a == b)) first_ = what;
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

void compareCamera(Differ& d, const Camera& a, const Camera& b) {
  d("camera.eye", a.eye, b.eye);
  d("camera.target", a.target, b.target);
  d("camera.up", a.up, b.up);
  d("camera.orthographic", a.orthographic, b.orthographic);
  if (a.orthographic && b.orthographic) d("camera.ortho_height", a.orthoHeight, b.orthoHeight);
  if (!a.orthographic && !b.orthographic) d("camera.fov_y", a.fovYDegrees, b.fovYDegrees);
}

void compareRender(Differ& d, const RenderSettings& a, const RenderSettings& b) {
  d("render.size", std::pair(a.width, a.height), std::pair(b.width, b.height));
  d("render.step", a.step, b.step);
  d("render.kernel", a.kernel, b.kernel);
  d("render.shading", a.shading, b.shading);
  d("render.empty_space_skipping", a.emptySpaceSkipping, b.emptySpaceSkipping);
  d("render.skip_block", a.skipBlock, b.skipBlock);
  d("render.opacity_correction", a.opacityCorrection, b.opacityCorrection);
  d("render.channel_layout", a.channelLayout, b.channelLayout);
  d("render.tf_evaluation", a.tfEvaluation, b.tfEvaluation);
  d("render.tf_table_size", a.tfTableSize, b.tfTableSize);
  d("render.classification", a.classification, b.classification);
  d("render.preintegration_size", a.preIntegrationSize, b.preIntegrationSize);
  d("render.reconstruction", a.reconstruction, b.reconstruction);
  const BoundaryAwareSettings &x = a.boundaryAware, &y = b.boundaryAware;
  d("render.boundary_aware.kernel", x.wideKernel, y.wideKernel);
  d("render.boundary_aware.sigma", x.sigma, y.sigma);
  d("render.boundary_aware.footprint", x.footprint, y.footprint);
  d("render.boundary_aware.solid_support", std::pair(x.solidLow, x.solidHigh),
    std::pair(y.solidLow, y.solidHigh));
  d("render.boundary_aware.validity", std::pair(x.validityLow, x.validityHigh),
    std::pair(y.validityLow, y.validityHigh));
  d("render.background", a.background, b.background);
  d("render.early_termination", a.earlyTermination, b.earlyTermination);
  d("render.crop_box", a.clipping.cropBox, b.clipping.cropBox);
  d("render.clip_planes", a.clipping.planes, b.clipping.planes);
}
}  // namespace

const char* kernelName(Kernel k) {
  switch (k) {
    case Kernel::Nearest: return "nearest";
    case Kernel::Trilinear: return "trilinear";
    case Kernel::TricubicBSpline: return "tricubic";
  }
  return "?";
}

const char* tfEvaluationName(TfEvaluation e) {
  return e == TfEvaluation::Table ? "table" : "analytic";
}

std::optional<TfEvaluation> tfEvaluationFromName(const std::string& name) {
  return enumFromName(name, {TfEvaluation::Table, TfEvaluation::Analytic}, tfEvaluationName);
}

const char* classificationName(Classification c) {
  switch (c) {
    case Classification::Post: return "post";
    case Classification::Pre: return "pre";
    case Classification::PreIntegrated: return "pre-integrated";
  }
  return "?";
}

std::optional<Classification> classificationFromName(const std::string& name) {
  return enumFromName(name,
                      {Classification::Post, Classification::Pre, Classification::PreIntegrated},
                      classificationName);
}

const char* channelLayoutName(ChannelLayout l) {
  return l == ChannelLayout::Packed ? "packed" : "separate";
}

std::optional<ChannelLayout> channelLayoutFromName(const std::string& name) {
  return enumFromName(name, {ChannelLayout::Packed, ChannelLayout::Separate}, channelLayoutName);
}

const char* opacityCorrectionName(OpacityCorrection c) {
  return c == OpacityCorrection::Table ? "table" : "per-sample";
}

std::optional<OpacityCorrection> opacityCorrectionFromName(const std::string& name) {
  return enumFromName(name, {OpacityCorrection::Table, OpacityCorrection::PerSample},
                      opacityCorrectionName);
}

std::optional<Kernel> kernelFromName(const std::string& name) {
  return enumFromName(name, {Kernel::Nearest, Kernel::Trilinear, Kernel::TricubicBSpline},
                      kernelName);
}

std::string sceneDifference(const Scene& a, const Scene& b) {
  Differ d;
  d("version", a.version, b.version);
  d("volumes.size", a.volumes.size(), b.volumes.size());
  for (std::size_t i = 0; i < a.volumes.size() && i < b.volumes.size(); ++i) {
    const VolumeEntry& x = a.volumes[i];
    const VolumeEntry& y = b.volumes[i];
    const std::string p = "volumes[" + std::to_string(i) + "].";
    d(p + "file", x.file, y.file);
    d(p + "phantom", x.phantom, y.phantom);
    d(p + "series", x.series, y.series);
    d(p + "transform", x.transform, y.transform);
    d(p + "transfer_function", x.transferFunction, y.transferFunction);
    d(p + "visible", x.visible, y.visible);
    d(p + "weight", x.weight, y.weight);
    if (!x.phantom.empty()) d(p + "phantom options", x.phantomOptions, y.phantomOptions);
    d(p + "vessel_shift", x.vesselShift, y.vesselShift);
    d(p + "atlas", x.atlas, y.atlas);
    d(p + "channels", x.channels, y.channels);
    d(p + "dual_energy", std::tie(x.dualEnergy, x.lowSeries, x.highSeries),
      std::tie(y.dualEnergy, y.lowSeries, y.highSeries));
    d(p + "tf_channels", x.tfChannels, y.tfChannels);
  }
  d("meshes.size", a.meshes.size(), b.meshes.size());
  for (std::size_t i = 0; i < a.meshes.size() && i < b.meshes.size(); ++i) {
    const std::string p = "meshes[" + std::to_string(i) + "].";
    d(p + "file", a.meshes[i].file, b.meshes[i].file);
    d(p + "transform", a.meshes[i].transform, b.meshes[i].transform);
    d(p + "color", a.meshes[i].color, b.meshes[i].color);
    d(p + "tube.radius", a.meshes[i].tubeRadius, b.meshes[i].tubeRadius);
    d(p + "tube.sides", a.meshes[i].tubeSides, b.meshes[i].tubeSides);
    d(p + "labels", a.meshes[i].labels, b.meshes[i].labels);
    d(p + "smoothing", a.meshes[i].smoothing, b.meshes[i].smoothing);
  }
  d("transfer_functions.size", a.transferFunctions.size(), b.transferFunctions.size());
  for (const auto& [name, x] : a.transferFunctions) {
    const auto it = b.transferFunctions.find(name);
    const std::string p = "transfer_functions[" + name + "]";
    if (it == b.transferFunctions.end()) {
      d(p, true, false);
      continue;
    }
    const TransferFunctionSpec& y = it->second;
    d(p + ".file", x.file, y.file);
    // Files are compared by what they name; inline documents by their JSON (dumped compactly
    // with sorted keys, so formatting does not count).
    if (x.file.empty() && y.file.empty()) d(p, x.json, y.json);
  }
  d("camera", a.camera.has_value(), b.camera.has_value());
  if (a.camera && b.camera) compareCamera(d, *a.camera, *b.camera);
  compareRender(d, a.render, b.render);
  d("output", a.output, b.output);
  d("description", a.description, b.description);
  return d.first();
}

}  // namespace easel
