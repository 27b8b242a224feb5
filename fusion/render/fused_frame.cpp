#include "fusion/render/fused_frame.h"

#include <algorithm>

#include "data/channels.h"
#include "data/error.h"
#include "data/io/load_volume.h"
#include "data/scene/scene_mesh.h"
#include "data/standard_views.h"
#include "renderer/frame_setup.h"

namespace easel {

bool needsFusion(const Scene& scene) {
  const auto visible = std::count_if(scene.volumes.begin(), scene.volumes.end(),
                                     [](const VolumeEntry& v) { return v.visible; });
  return visible > 1 || std::any_of(scene.meshes.begin(), scene.meshes.end(),
                                    [](const MeshEntry& m) { return m.visible; });
}

Bounds fusedWorldBounds(const FusedJob& job) {
  Bounds all{glm::dvec3(std::numeric_limits<double>::infinity()),
             glm::dvec3(-std::numeric_limits<double>::infinity())};
  for (const FusedVolume& v : job.volumes) {
    const Bounds b = v.volume->worldBounds();
    all.min = glm::min(all.min, b.min);
    all.max = glm::max(all.max, b.max);
  }
  for (const OpaqueMesh& m : job.meshes)
    for (const glm::vec3& p : m.mesh->positions) {
      all.min = glm::min(all.min, glm::dvec3(p));
      all.max = glm::max(all.max, glm::dvec3(p));
    }
  return all;
}

Camera defaultFusedCamera(const FusedJob& job) {
  return standardView(fusedWorldBounds(job), StandardView::Anterior, 30.0);
}

FusedFrame loadFusedScene(const Scene& scene, std::vector<double>* meshOpacities) {
  FusedFrame f;
  f.scene = scene;
  f.job.settings = scene.render;
  for (std::size_t i = 0; i < scene.volumes.size(); ++i) {
    const VolumeEntry& e = scene.volumes[i];
    if (!e.visible) continue;
    if (e.vesselShift.enabled)  // refused before loading anything, never silently left out
      throw Error((e.where.empty() ? scene.path : e.where) +
                  ": vessel shifts are drawn by the single-volume renderer; a fused scene "
                  "cannot apply them yet (remove \"vessel_shift\" or render the volume alone)");
    if (e.atlas.enabled)
      throw Error((e.where.empty() ? scene.path : e.where) +
                  ": atlas regions of interest are drawn by the single-volume renderer; a fused "
                  "scene cannot apply them yet (remove \"atlas\" or render the volume alone)");
    f.volumes.push_back(std::make_unique<Volume>(loadSceneVolume(e)));
    FusedVolume fv;
    fv.volume = f.volumes.back().get();
    fv.weight = e.weight;
    const std::string file = !e.phantom.empty() ? "phantom:" + e.phantom : e.file;
    fv.name =
        (e.where.empty() ? "volumes[" + std::to_string(i) + "]" : e.where) + " (" + file + ")";
    f.job.volumes.push_back(std::move(fv));
    const TransferFunction tf = resolveTransferFunction(scene, e, *f.volumes.back());
    // A multi-channel volume takes part through the one channel its (1D) function reads; 2D
    // functions are refused by the fused job whatever the volume.
    if (f.volumes.back()->components() > 1 && !tf.is2D())
      *f.volumes.back() =
          selectChannels(*f.volumes.back(), drawnChannels(e, *f.volumes.back(), tf));
    setTransferFunction(f.job, int(f.job.volumes.size()) - 1, tf);
  }
  if (f.job.volumes.empty() && (!meshOpacities || !needsFusion(scene)))
    throw Error(scene.path +
                ": every volume of the scene is hidden (\"visible\": false); "
                "nothing to render");
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const MeshEntry& e = scene.meshes[i];
    if (!e.visible) continue;
    const std::string where = e.where.empty() ? "meshes[" + std::to_string(i) + "]" : e.where;
    if (e.color.a < 1.0 && !meshOpacities)
      throw Error(where + ": the mesh is translucent (colour alpha " + std::to_string(e.color.a) +
                  "); the fused renderer draws opaque meshes only, translucent ones are drawn "
                  "by the hybrid A-buffer renderer (easel render --abuffer)");
    if (meshOpacities) meshOpacities->push_back(e.color.a);
    auto mesh = std::make_unique<Mesh>(loadSceneMesh(e));
    OpaqueMesh om;
    om.mesh = mesh.get();
    om.colour = glm::dvec3(e.color);
    om.name = where + " (" + e.file + ")";
    f.meshes.push_back(std::move(mesh));
    f.job.meshes.push_back(om);
  }
  f.job.camera = scene.camera ? *scene.camera : defaultFusedCamera(f.job);
  return f;
}

FusedFrame prepareFusedFrame(const Scene& scene) {
  FusedFrame f = loadFusedScene(scene, nullptr);
  f.job.checkSupported();
  return f;
}

}  // namespace easel
