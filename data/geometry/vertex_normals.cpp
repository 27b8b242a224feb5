// vertexNormals: area-weighted face normals accumulated in double precision.
#include "data/geometry/vertex_normals.h"

#include <glm/geometric.hpp>

namespace easel {

std::vector<glm::vec3> vertexNormals(const Mesh& mesh) {
  std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    for (std::uint32_t v : t) sum[v] += n;
  }
  std::vector<glm::vec3> out(sum.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double len = glm::length(sum[i]);
    if (len > 0.0) out[i] = glm::vec3(sum[i] / len);
  }
  return out;
}

}  // namespace easel
