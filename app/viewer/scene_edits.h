#pragma once
// What the viewer's scene panel changes in a fused or hybrid scene (issue 9 part 4), GL- and
// ImGui-free: each loaded volume's visibility, weight and transform, each mesh's visibility,
// colour, opacity and transform. The loaded frame keeps its volumes and meshes; the edits are
// written into the job that is drawn (apply) and into the scene a session saves (writeTo), so
// `easel render` of the saved session draws what the window shows.
//
// A transform edit is a translation and a rotation (degrees about the world x, y, z axes, in
// that order) about the object's centre as loaded, applied after the scene's own transform.
// A volume's edit moves its voxel-to-world matrix; a mesh's is applied to a copy of its
// positions, a new Mesh, so the renderers' uploads (kept per mesh) see a new mesh.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "data/mesh.h"
#include "data/volume.h"
#include "fusion/abuffer/hybrid_job.h"
#include "fusion/render/fused_job.h"

namespace easel {

struct ObjectPlacement {
  glm::dvec3 translate{0.0};  // mm
  glm::dvec3 rotate{0.0};     // degrees about x, then y, then z
  // The world matrix of the edit about `centre`: T(centre + translate) R T(-centre).
  glm::dmat4 matrix(const glm::dvec3& centre) const;
  friend bool operator==(const ObjectPlacement&, const ObjectPlacement&) = default;
};

struct VolumeEdit {
  int entry = 0;      // index in the scene's volumes
  std::string label;  // short, for the panel: "volumes[1] T2.nii.gz"
  FusedVolume drawn;  // function, table and weight, as drawn while visible
  Volume* data = nullptr;
  glm::dmat4 loadedVoxelToWorld{1.0}, loadedTransform{1.0};
  glm::dvec3 centre{0.0};
  bool visible = true;
  ObjectPlacement placement;
};

struct MeshEdit {
  int entry = 0;  // index in the scene's meshes
  std::string name;
  std::string label;  // short, for the panel: "meshes[0] aorta.nii.gz"
  const Mesh* loaded = nullptr;
  std::shared_ptr<const Mesh> moved;  // the positions under the placement; null: none
  glm::dmat4 loadedTransform{1.0};
  glm::dvec3 centre{0.0};
  glm::dvec3 colour{1.0};
  double opacity = 1.0;
  bool visible = true;
  ObjectPlacement placement;
  const Mesh* drawn() const { return moved ? moved.get() : loaded; }
};

class SceneEdits {
 public:
  SceneEdits() = default;
  // From a job as loaded (fusion/render/fused_frame.h: its volumes are the scene's visible
  // ones in order, `volumes` the frame's own), the scene it came from and each loaded mesh's
  // opacity (in order; empty: all opaque).
  SceneEdits(const Scene& scene, const FusedJob& loaded, const std::vector<Volume*>& volumes,
             const std::vector<double>& opacities);

  std::vector<VolumeEdit>& volumes() { return volumes_; }
  const std::vector<VolumeEdit>& volumes() const { return volumes_; }
  std::vector<MeshEdit>& meshes() { return meshes_; }
  const std::vector<MeshEdit>& meshes() const { return meshes_; }

  // After a placement changed: moves the volume's matrix, or makes the mesh's moved copy.
  void place(VolumeEdit& v);
  void place(MeshEdit& m);
  // Whether a visible mesh is translucent: the frame needs the A-buffer.
  bool translucent() const;
  // The job's visible volumes and meshes as edited (fused: opaque meshes only; hybrid: all).
  // Throws easel::Error when no volume is visible and there is no mesh to draw instead (fused).
  void apply(FusedJob& job) const;
  void apply(HybridJob& job) const;
  // The edits into the scene: visibility, weights, transforms, mesh colours.
  void writeTo(Scene& scene) const;

 private:
  std::vector<VolumeEdit> volumes_;
  std::vector<MeshEdit> meshes_;
};

}  // namespace easel
