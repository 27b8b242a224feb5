#pragma once
// From a scene (or a bare study path) to what the raycaster draws: the loaded volume, its
// transfer function and a render job. The one code path the CLI, the viewer and the tests share.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "data/scene/scene.h"
#include "classify/nmd_cache.h"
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
};

// Recomputes (only what changed of) the job's neighbourhood meta-data for its function, and
// its boundary-aware features and support (updateBoundaryAware).
void updateConditions(Frame& frame);
// The job's boundary-aware features and their support for its function and settings (none when
// its reconstruction is standard): call after changing either.
void updateBoundaryAware(Frame& frame);
// Gives the frame's function these conditions (validated) and updates the job and its NMD.
void setSpatialConditions(Frame& frame, SpatialConditions conditions);

// A change to the resolved function before the job is built from it (rules given on the command
// line), so that what the function determines (its table, its NMD) is computed once, for the
// function actually drawn.
using FunctionAdjustment = std::function<void(TransferFunction&)>;

// Loads and resolves a single-volume scene. Scenes this renderer cannot draw yet (several
// volumes, meshes) are refused with a message saying so, never drawn partially.
Frame prepareFrame(const Scene& scene, const FunctionAdjustment& adjust = {});

}  // namespace easel
