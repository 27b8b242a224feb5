#include "fusion/render/mesh_hit.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace easel {

glm::dvec3 shadeMesh(const glm::dvec3& colour, const glm::dvec3& n, const glm::dvec3& dir,
                     const MeshShading& s) {
  const double len = glm::length(n);
  const double ndotl = len > 0.0 ? std::abs(glm::dot(n / len, dir)) : 1.0;
  return glm::min(colour * (s.ambient + s.diffuse * ndotl), glm::dvec3(1.0));
}

MeshHit nearestMeshHit(const FusedJob& job, const Ray& ray) {
  MeshHit best;
  for (const OpaqueMesh& om : job.meshes) {
    const Mesh& m = *om.mesh;
    for (const auto& tri : m.triangles) {
      const glm::dvec3 a(m.positions[tri[0]]), b(m.positions[tri[1]]), c(m.positions[tri[2]]);
      double t = 0.0;
      if (!rayTriangle(ray, a, b, c, &t)) continue;
      if (t < 0.0 || t >= best.t) continue;
      best.t = t;
      best.colour = shadeMesh(om.colour, glm::cross(b - a, c - a), ray.dir, job.meshShading);
    }
  }
  return best;
}

}  // namespace easel
