#include "fusion/abuffer/hybrid_job.h"

#include <cmath>

#include "data/error.h"

namespace easel {

void HybridJob::checkSupported() const {
  if (fused.volumes.empty() && meshes.empty())
    throw Error("a hybrid frame needs at least one volume or translucent mesh to draw");
  if (!fused.meshes.empty())
    throw Error(fused.meshes.front().name +
                ": hybrid frames draw every mesh through the A-buffer; give opaque meshes as "
                "translucent meshes of opacity 1");
  fused.checkVolumesAndSettings();
  for (const TranslucentMesh& m : meshes) {
    if (!m.mesh || m.mesh->triangles.empty())
      throw Error(m.name + ": the mesh has no triangles to draw");
    if (!(m.colour.a >= 0.0 && m.colour.a <= 1.0))
      throw Error(m.name + ": opacity " + std::to_string(m.colour.a) + " is outside [0, 1]");
    for (int c = 0; c < 3; ++c)
      if (!(m.colour[c] >= 0.0 && m.colour[c] <= 1.0))
        throw Error(m.name + ": colour components must lie in [0, 1]");
    const std::size_t n = m.mesh->positions.size();
    for (std::size_t i = 0; i < m.mesh->triangles.size(); ++i)
      for (std::uint32_t v : m.mesh->triangles[i])
        if (v >= n)
          throw Error(m.name + ": triangle " + std::to_string(i) + " refers to vertex " +
                      std::to_string(v) + " of " + std::to_string(n) + " (a broken mesh file?)");
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec3& p = m.mesh->positions[i];
      if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
        throw Error(m.name + ": vertex " + std::to_string(i) +
                    " is not finite (a broken mesh file?)");
    }
  }
}

}  // namespace easel
