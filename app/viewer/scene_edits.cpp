#include "app/viewer/scene_edits.h"

#include <algorithm>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "data/error.h"

namespace easel {

glm::dmat4 ObjectPlacement::matrix(const glm::dvec3& centre) const {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), centre + translate);
  // Rotations about x, then y, then z: the last applied is the leftmost factor.
  m = glm::rotate(m, glm::radians(rotate.z), glm::dvec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotate.y), glm::dvec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotate.x), glm::dvec3(1, 0, 0));
  return glm::translate(m, -centre);
}

SceneEdits::SceneEdits(const Scene& scene, const FusedJob& loaded,
                       const std::vector<Volume*>& volumes, const std::vector<double>& opacities) {
  std::size_t next = 0;
  for (std::size_t e = 0; e < scene.volumes.size() && next < loaded.volumes.size(); ++e) {
    if (!scene.volumes[e].visible) continue;
    VolumeEdit v;
    v.entry = int(e);
    const VolumeEntry& ve = scene.volumes[e];
    v.label = "volumes[" + std::to_string(e) + "] " +
              (ve.phantom.empty() ? std::filesystem::path(ve.file).filename().string()
                                  : "phantom:" + ve.phantom);
    v.drawn = loaded.volumes[next];
    v.data = volumes.at(next);
    v.loadedVoxelToWorld = v.data->voxelToWorld;
    v.loadedTransform = scene.volumes[e].transform;
    const Bounds b = v.data->worldBounds();
    v.centre = 0.5 * (b.min + b.max);
    volumes_.push_back(std::move(v));
    ++next;
  }
  next = 0;
  for (std::size_t e = 0; e < scene.meshes.size() && next < loaded.meshes.size(); ++e) {
    if (!scene.meshes[e].visible) continue;
    const OpaqueMesh& om = loaded.meshes[next];
    MeshEdit m;
    m.entry = int(e);
    m.label = "meshes[" + std::to_string(e) + "] " +
              std::filesystem::path(scene.meshes[e].file).filename().string();
    m.name = om.name;
    m.loaded = om.mesh;
    m.loadedTransform = scene.meshes[e].transform;
    m.colour = om.colour;
    m.opacity = next < opacities.size() ? opacities[next] : 1.0;
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::vec3& p : om.mesh->positions) {
      lo = glm::min(lo, glm::dvec3(p));
      hi = glm::max(hi, glm::dvec3(p));
    }
    m.centre = om.mesh->positions.empty() ? glm::dvec3(0.0) : 0.5 * (lo + hi);
    meshes_.push_back(std::move(m));
    ++next;
  }
}

void SceneEdits::place(VolumeEdit& v) {
  v.data->voxelToWorld = v.placement.matrix(v.centre) * v.loadedVoxelToWorld;
}

void SceneEdits::place(MeshEdit& m) {
  if (m.placement == ObjectPlacement{}) {
    m.moved.reset();
    return;
  }
  auto moved = std::make_shared<Mesh>(*m.loaded);
  const glm::dmat4 t = m.placement.matrix(m.centre);
  for (glm::vec3& p : moved->positions) p = glm::vec3(t * glm::dvec4(glm::dvec3(p), 1.0));
  // Normals are left as loaded: the renderers shade on face normals.
  m.moved = std::move(moved);  // made before the old copy goes: a new address, a new upload
}

bool SceneEdits::translucent() const {
  return std::any_of(meshes_.begin(), meshes_.end(),
                     [](const MeshEdit& m) { return m.visible && m.opacity < 1.0; });
}

void SceneEdits::apply(FusedJob& job) const {
  job.volumes.clear();
  for (const VolumeEdit& v : volumes_)
    if (v.visible) job.volumes.push_back(v.drawn);
  job.meshes.clear();
  for (const MeshEdit& m : meshes_)
    if (m.visible) job.meshes.push_back({m.drawn(), m.colour, m.name});
  if (job.volumes.empty())
    throw Error(
        "every volume is hidden: a scene of opaque meshes only is not drawn (show a "
        "volume, or make a mesh translucent)");
}

void SceneEdits::apply(HybridJob& job) const {
  job.fused.volumes.clear();
  for (const VolumeEdit& v : volumes_)
    if (v.visible) job.fused.volumes.push_back(v.drawn);
  job.fused.meshes.clear();
  job.meshes.clear();
  for (const MeshEdit& m : meshes_)
    if (m.visible) job.meshes.push_back({m.drawn(), glm::dvec4(m.colour, m.opacity), m.name});
  if (job.fused.volumes.empty() && job.meshes.empty())
    throw Error("every volume and mesh is hidden: nothing to draw");
}

void SceneEdits::writeTo(Scene& scene) const {
  for (const VolumeEdit& v : volumes_) {
    VolumeEntry& e = scene.volumes.at(std::size_t(v.entry));
    e.visible = v.visible;
    e.weight = v.drawn.weight;
    e.transform = v.placement.matrix(v.centre) * v.loadedTransform;
  }
  for (const MeshEdit& m : meshes_) {
    MeshEntry& e = scene.meshes.at(std::size_t(m.entry));
    e.visible = m.visible;
    e.color = glm::dvec4(m.colour, m.opacity);
    e.transform = m.placement.matrix(m.centre) * m.loadedTransform;
  }
}

}  // namespace easel
