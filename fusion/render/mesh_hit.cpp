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
      const glm::dvec3 e1 = b - a, e2 = c - a;
      const glm::dvec3 pv = glm::cross(ray.dir, e2);
      const double det = glm::dot(e1, pv);
      if (std::abs(det) < 1e-300) continue;  // parallel, or a degenerate triangle
      const double inv = 1.0 / det;
      const glm::dvec3 s = ray.origin - a;
      const double u = glm::dot(s, pv) * inv;
      if (u < 0.0 || u > 1.0) continue;
      const glm::dvec3 q = glm::cross(s, e1);
      const double v = glm::dot(ray.dir, q) * inv;
      if (v < 0.0 || u + v > 1.0) continue;
      const double t = glm::dot(e2, q) * inv;
      if (t < 0.0 || t >= best.t) continue;
      best.t = t;
      best.colour = shadeMesh(om.colour, glm::cross(e1, e2), ray.dir, job.meshShading);
    }
  }
  return best;
}

}  // namespace easel
