#include "renderer/frame_setup.h"

#include <algorithm>
#include <cmath>

#include "data/channels.h"
#include "data/error.h"
#include "data/io/dicom_dual_energy.h"
#include "data/io/load_channels.h"
#include "data/io/load_volume.h"
#include "data/phantom/phantom.h"
#include "data/standard_views.h"
#include "tf/presets.h"
#include "tf/tf_file.h"

namespace easel {

Volume loadSceneVolume(const VolumeEntry& entry) {
  Volume v;
  if (!entry.phantom.empty()) {
    v = makePhantom(entry.phantom, entry.phantomOptions);
  } else if (!entry.channels.empty()) {
    std::vector<ChannelFile> files;
    for (const ChannelEntry& c : entry.channels) files.push_back({c.file, c.name, c.series});
    v = loadChannels(files);
  } else if (entry.dualEnergy) {
    v = loadDualEnergyStudy(entry.file, entry.lowSeries, entry.highSeries);
  } else {
    LoadOptions options;
    options.seriesUid = entry.series;
    v = loadVolume(entry.file, options);
  }
  v.voxelToWorld = entry.transform * v.voxelToWorld;
  return v;
}

TransferFunction defaultTransferFunction(const Volume& v) {
  const ValueRange r = v.valueRange();
  if (r.min <= -500.0) return presetTransferFunction("ct-bone");
  // A ramp over the upper 70% of the range: the lowest values are usually background.
  const double lo = r.min + 0.3 * (r.max - r.min), hi = std::max(r.max, lo + 1e-6);
  Widget ramp;
  ramp.shape = WidgetShape::Ramp;
  ramp.p = {lo, hi, 0.0, 0.0};
  ramp.colour = {0.95, 0.9, 0.8};
  ramp.opacity = 0.6;
  return TransferFunction({ramp}, CombineRule::MaxOpacity, "default ramp");
}

TransferFunction resolveTransferFunction(const Scene& scene, const VolumeEntry& entry,
                                         const Volume& volume) {
  const std::string& name = entry.transferFunction;
  if (name.empty()) return defaultTransferFunction(volume);
  if (auto it = scene.transferFunctions.find(name); it != scene.transferFunctions.end()) {
    return transferFunctionFromSpec(it->second);
  }
  try {
    return presetTransferFunction(name);
  } catch (const Error& e) {
    throw Error((entry.where.empty() ? scene.path : entry.where) + ": " + e.what());
  }
}

Camera defaultCamera(const Volume& v) {
  return standardView(v.worldBounds(), StandardView::Anterior, 30.0);
}

Scene sceneForInput(const std::string& input) {
  const std::filesystem::path p(input);
  if (p.extension() == ".json") {
    Scene scene = loadScene(p, presetNames());
    checkTransferFunctions(scene);
    return scene;
  }
  Scene scene;
  VolumeEntry e;
  if (input.rfind("phantom:", 0) == 0)
    e.phantom = input.substr(8);
  else
    e.file = input;
  e.where = input;
  scene.volumes.push_back(e);
  scene.path = input;
  return scene;
}

std::vector<int> drawnChannels(const VolumeEntry& entry, const Volume& volume,
                               const TransferFunction& tf) {
  const int needed = tf.axes() == WidgetAxes::TwoChannels ? 2 : 1;
  const std::string where = entry.where.empty() ? volume.source : entry.where;
  const std::string name = tf.name().empty() ? "the transfer function" : "'" + tf.name() + "'";
  if (needed > volume.components())
    throw Error(where + ": " + name + " is 2D over two channels, but the volume has one; give "
                "the entry \"channels\" (files on one grid) or a dual-energy pair "
                "(\"dual_energy\"), or use a 1D function");
  if (!entry.tfChannels.empty() && int(entry.tfChannels.size()) != needed)
    throw Error((entry.tfChannelsWhere.empty() ? where : entry.tfChannelsWhere) + ": " + name +
                " reads " + std::to_string(needed) + (needed == 1 ? " channel" : " channels") +
                ", but tf_channels names " + std::to_string(entry.tfChannels.size()));
  std::vector<int> which;
  for (int i = 0; i < needed; ++i)
    which.push_back(entry.tfChannels.empty()
                        ? i
                        : channelIndex(volume, entry.tfChannels[std::size_t(i)],
                                       entry.tfChannelsWhere.empty() ? where
                                                                     : entry.tfChannelsWhere));
  if (needed == 2 && which[0] == which[1])
    throw Error((entry.tfChannelsWhere.empty() ? where : entry.tfChannelsWhere) + ": " + name +
                " is over two channels; tf_channels names channel '" +
                volume.channelName(which[0]) + "' twice");
  return which;
}

Frame prepareFrame(const Scene& scene, const FunctionAdjustment& adjust,
                   const Progress& progress) {
  if (scene.volumes.empty()) throw Error(scene.path + ": the scene has no volume to render");
  std::vector<const VolumeEntry*> visible;
  for (const VolumeEntry& v : scene.volumes)
    if (v.visible) visible.push_back(&v);
  if (visible.empty())
    throw Error(scene.path + ": every volume of the scene is hidden (\"visible\": false); "
                             "nothing to render");
  if (visible.size() > 1 || !scene.meshes.empty())
    throw Error(scene.path + ": the scene has " + std::to_string(visible.size()) +
                " visible volumes and " + std::to_string(scene.meshes.size()) +
                " meshes; such scenes are drawn by the fused renderer "
                "(fusion/render/fused_frame.h), not the single-volume one");
  Frame f;
  f.scene = scene;
  f.entry = int(visible[0] - scene.volumes.data());
  f.volume = std::make_unique<Volume>(loadSceneVolume(*visible[0]));
  const VolumeEntry& entry = *visible[0];
  // Only the channels the function reads go on to the renderers (and their GPU memory). The
  // default function is 1D and derived from the values it draws, so its channel comes first.
  const bool defaultFunction = entry.transferFunction.empty();
  auto keep = [&](const TransferFunction& tf) {
    const std::vector<int> which = drawnChannels(entry, *f.volume, tf);
    for (int c : which) f.channels.push_back(f.volume->channelName(c));
    const bool all = int(which.size()) == f.volume->components() &&
                     std::is_sorted(which.begin(), which.end());
    if (f.volume->components() > 1 && !all)
      f.volume = std::make_unique<Volume>(selectChannels(*f.volume, which));
  };
  if (defaultFunction) keep(TransferFunction());
  f.transferFunction = resolveTransferFunction(scene, entry, *f.volume);
  if (adjust) adjust(f.transferFunction);
  if (!defaultFunction) keep(f.transferFunction);
  f.job.volume = f.volume.get();
  f.job.camera = scene.camera ? *scene.camera : defaultCamera(*f.volume);
  f.job.settings = scene.render;
  setTransferFunction(f.job, f.transferFunction);
  updateConditions(f);
  updateVesselShift(f, progress);
  updateAtlasRoi(f, progress);
  f.job.checkSupported();
  return f;
}

ScalarGrid loadShiftField(const std::string& path) {
  const Volume v = loadVolume(path);
  if (v.components() != 1)
    throw InputError(path, "a vessel shift field has one value per voxel; this file has " +
                               std::to_string(v.components()) + " components");
  std::size_t replaced = 0;
  ScalarGrid g = physicalValues(v, &replaced);
  if (replaced > 0)
    throw InputError(path, std::to_string(replaced) +
                               " shifts are NaN or infinite; a shift field must be finite");
  for (float x : g.v)
    if (std::abs(x) > 1e5f)
      throw InputError(path, "holds a shift of " + std::to_string(x) +
                                 " HU; shifts beyond 1e5 HU are not a shift field");
  return g;
}

void updateVesselShift(Frame& frame, const Progress& progress) {
  RenderJob& job = frame.job;
  job.vesselShift = VesselShiftJob();
  frame.shiftSource.clear();
  frame.shiftCache = ShiftCacheReport();
  frame.shiftStats = VesselShiftStats();
  const VolumeEntry& entry = frame.scene.volumes.at(std::size_t(frame.entry));
  const VesselShiftSettings& s = entry.vesselShift;
  if (!s.enabled) return;
  const std::string where = entry.where.empty() ? frame.scene.path : entry.where;
  s.validate(where);
  VesselShiftJob& vs = job.vesselShift;
  vs.widget = vesselWidgetIndex(job.tf, s.widget, where);
  vs.strength = s.strength;
  vs.colourByShift = s.colourByShift;
  vs.colourRange = s.colourRange;
  if (!s.field.empty()) {
    vs.field = std::make_shared<const ScalarGrid>(loadShiftField(s.field));
    frame.shiftSource = s.field;
    return;
  }
  const Widget& w = job.tf.widgets()[std::size_t(vs.widget)];
  if (s.cache) {
    vs.field = std::make_shared<const ScalarGrid>(cachedVesselShifts(
        *job.volume, w, s.tuning, where, progress, &frame.shiftCache, &frame.shiftStats));
    frame.shiftSource = frame.shiftCache.file.string();
  } else {
    VesselShiftField tuned = tuneVesselShifts(*job.volume, w, s.tuning, where, progress);
    frame.shiftStats = tuned.stats;
    vs.field = std::make_shared<const ScalarGrid>(std::move(tuned.shift));
  }
}

void updateAtlasRoi(Frame& frame, const Progress& progress) {
  RenderJob& job = frame.job;
  job.roi = RoiJob();
  frame.atlasReport = AtlasRoiReport();
  const VolumeEntry& entry = frame.scene.volumes.at(std::size_t(frame.entry));
  if (!entry.atlas.enabled) return;
  const std::string where = entry.where.empty() ? frame.scene.path : entry.where;
  AtlasRoi roi = computeAtlasRoi(*job.volume, entry.atlas, where, progress, &frame.atlasReport);
  job.roi.distance = std::move(roi.distance);
  job.roi.deEmphasis = entry.atlas.deEmphasis;
}

void setSpatialConditions(Frame& frame, SpatialConditions conditions) {
  conditions.validate("spatial conditions");
  frame.transferFunction.conditions = std::move(conditions);
  setTransferFunction(frame.job, frame.transferFunction);
  updateConditions(frame);
  frame.job.checkSupported();
}

void updateConditions(Frame& frame) {
  try {
    frame.job.nmd = frame.nmdCache.update(*frame.job.volume, frame.job.tf);
  } catch (const Error& e) {
    throw Error(frame.scene.path + ": " + e.what());
  }
  updateBoundaryAware(frame);
}

void updateBoundaryAware(Frame& frame) {
  RenderJob& job = frame.job;
  if (!job.boundaryAware()) {
    job.boundary.reset();
    return;
  }
  const std::string name =
      job.tf.name().empty() ? "the transfer function" : "'" + job.tf.name() + "'";
  job.boundary = computeBoundaryAware(*job.volume, job.tf, job.settings.tfTableSize,
                                      frame.scene.path + ": " + name);
}

}  // namespace easel
