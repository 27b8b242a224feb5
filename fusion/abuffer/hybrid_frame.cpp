#include "fusion/abuffer/hybrid_frame.h"

#include <algorithm>

namespace easel {

bool needsABuffer(const Scene& scene) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(),
                     [](const MeshEntry& m) { return m.visible && m.color.a < 1.0; });
}

HybridFrame prepareHybridFrame(const Scene& scene) {
  HybridFrame f;
  std::vector<double> opacities;
  f.loaded = loadFusedScene(scene, &opacities);
  f.job.fused = f.loaded.job;
  f.job.fused.meshes.clear();
  for (std::size_t i = 0; i < f.loaded.job.meshes.size(); ++i) {
    const OpaqueMesh& m = f.loaded.job.meshes[i];
    f.job.meshes.push_back({m.mesh, glm::dvec4(m.colour, opacities[i]), m.name});
  }
  f.job.checkSupported();
  return f;
}

}  // namespace easel
