#pragma once
// From a scene with several volumes and/or opaque meshes to a fused job: loads every visible
// volume (with its transform) and mesh, resolves each volume's TF, and frames the camera on
// everything when the scene gives none. The CLI, the viewer and the tests share it.
#include <memory>
#include <vector>

#include "data/mesh.h"
#include "data/scene/scene.h"
#include "data/volume.h"
#include "fusion/render/fused_job.h"

namespace easel {

// Whether the scene needs the fused renderer: more than one visible volume, or meshes.
bool needsFusion(const Scene& scene);

struct FusedFrame {
  Scene scene;
  std::vector<std::unique_ptr<Volume>> volumes;  // visible ones, in scene order
  std::vector<std::unique_ptr<Mesh>> meshes;
  FusedJob job;
};

// Throws easel::Error / InputError naming the scene entry: unreadable files, no visible volume,
// translucent meshes (those are drawn by the hybrid A-buffer renderer, not by this one).
FusedFrame prepareFusedFrame(const Scene& scene);

// The loading half of prepareFusedFrame, without the fused job's checks: with meshOpacities,
// translucent meshes are loaded too (their colour alpha appended there, in mesh order) and a
// scene of meshes only is accepted; for the hybrid A-buffer frame.
FusedFrame loadFusedScene(const Scene& scene, std::vector<double>* meshOpacities);

// The world bounds of all the job's volumes and meshes, and the anterior view framing them.
Bounds fusedWorldBounds(const FusedJob& job);
Camera defaultFusedCamera(const FusedJob& job);

}  // namespace easel
