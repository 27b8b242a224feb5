#pragma once
// From a scene (or a bare study path) to what the raycaster draws: the loaded volume, its
// transfer function and a render job. The one code path the CLI, the viewer and the tests share.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "data/scene/scene.h"
#include "classify/nmd_cache.h"
#include "classify/progress.h"
#include "classify/registration/atlas_roi.h"
#include "classify/vessel_shift_cache.h"
#include "data/volume.h"
#include "renderer/render_job.h"
#include "tf/transfer_function.h"

namespace easel {

// Loads a scene entry's volume (file, DICOM directory or built-in phantom) and applies the
// entry's transform after the file's own voxel-to-world.
Volume loadSceneVolume(const VolumeEntry& entry);

// The TF an entry names (a scene TF or a preset); an entry naming none gets
// defaultTransferFunction(). Unknown names throw easel::Error with the entry's location.
TransferFunction resolveTransferFunction(const Scene& scene, const VolumeEntry& entry,
                                         const Volume& volume);
// CT-like data (values down to -500 HU or below) gets ct-bone; anything else a ramp over the
// upper part of its value range.
TransferFunction defaultTransferFunction(const Volume& volume);

// The channels of `volume` that `tf` reads, by index: one for a 1D function, two for a
// function over two channels, as the entry's tf_channels names them (default: the first one or
// two). Error naming the entry for a two-channel function on a one-channel volume, a count that
// does not match the function, or an unknown or repeated channel.
std::vector<int> drawnChannels(const VolumeEntry& entry, const Volume& volume,
                               const TransferFunction& tf);

// An anterior view (camera on the patient's front, head up) framing the volume's box.
Camera defaultCamera(const Volume& volume);

// A scene whose only volume is `input`: a scene file (.json), "phantom:NAME", or a study path.
Scene sceneForInput(const std::string& input);

// Everything one frame needs, owning the volume it points to.
struct Frame {
  Scene scene;
  std::unique_ptr<Volume> volume;
  TransferFunction transferFunction;
  RenderJob job;
  // The NMD of the function's spatial conditions: call updateConditions after changing it.
  NmdCache nmdCache;
  int entry = 0;  // the drawn volume's index in scene.volumes
  // The names of the channels drawn (the volume holds only these, in this order).
  std::vector<std::string> channels;
  // Vessel shifts (updateVesselShift): where the field came from, and what tuning it cost.
  std::string shiftSource;  // the field file, or the cache file
  ShiftCacheReport shiftCache;
  VesselShiftStats shiftStats;
  // Regions of interest (updateAtlasRoi): how the atlas was registered and what it covers.
  AtlasRoiReport atlasReport;
};

// Recomputes (only what changed of) the job's neighbourhood meta-data for its function, and
// its boundary-aware features and support (updateBoundaryAware).
void updateConditions(Frame& frame);
// The job's boundary-aware features and their support for its function and settings (none when
// its reconstruction is standard): call after changing either.
void updateBoundaryAware(Frame& frame);
// The job's vessel shifts for its volume entry's "vessel_shift" (none without one): the field
// read from its file, or tuned for the function's vessel widget (through the disk cache unless
// the entry turns it off). Call after changing the function or the entry's shift settings.
void updateVesselShift(Frame& frame, const Progress& progress = {});
// The job's regions of interest for its volume entry's "atlas" (none without one): the atlas
// registered to the volume (or its transform file, or the disk cache), its regions' signed
// distances, and the entry's de-emphasis. Call after changing the entry's atlas settings.
void updateAtlasRoi(Frame& frame, const Progress& progress = {});
// A shift field file as a grid: one finite scalar per voxel, |shift| <= 1e5 HU, else
// InputError naming the file.
ScalarGrid loadShiftField(const std::string& path);
// Gives the frame's function these conditions (validated) and updates the job and its NMD.
void setSpatialConditions(Frame& frame, SpatialConditions conditions);

// A change to the resolved function before the job is built from it (rules given on the command
// line), so that what the function determines (its table, its NMD) is computed once, for the
// function actually drawn.
using FunctionAdjustment = std::function<void(TransferFunction&)>;

// Loads and resolves a single-volume scene. Scenes this renderer cannot draw yet (several
// volumes, meshes) are refused with a message saying so, never drawn partially.
Frame prepareFrame(const Scene& scene, const FunctionAdjustment& adjust = {},
                   const Progress& progress = {});

}  // namespace easel
