#include "tests/support/mesh_checks.h"

#include <array>
#include <glm/geometric.hpp>
#include <map>
#include <utility>
#include <vector>

namespace easel::test {

std::size_t edgeDefects(const Mesh& mesh, bool weld) {
  std::vector<std::uint32_t> id(mesh.positions.size());
  std::map<std::array<float, 3>, std::uint32_t> first;
  for (std::uint32_t i = 0; i < id.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    id[i] = weld ? first.emplace(std::array<float, 3>{p.x, p.y, p.z}, i).first->second : i;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) ++directed[{id[t[c]], id[t[(c + 1) % 3]]}];
  std::size_t defects = 0;
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    const int reverse = back == directed.end() ? 0 : back->second;
    if (reverse == 0)
      ++defects;  // no triangle on the other side (or it is wound the same way)
    else if (edge.first < edge.second && (count != 1 || reverse != 1))
      ++defects;  // shared by more than two triangles
  }
  return defects;
}

double signedVolume(const Mesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

double surfaceArea(const Mesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    area += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  return area;
}

}  // namespace easel::test
