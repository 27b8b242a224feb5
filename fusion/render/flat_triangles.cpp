#include "fusion/render/flat_triangles.h"

#include <algorithm>
#include <glm/geometric.hpp>

#include "data/error.h"

namespace easel {

void appendFlatTriangle(std::vector<glm::vec3>& data, const glm::vec3& a, const glm::vec3& b,
                        const glm::vec3& c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  for (const glm::vec3& p : {a, b, c}) {
    data.push_back(p);
    data.push_back(n);
  }
}

int appendFlatTriangles(const Mesh& m, const std::string& name, std::vector<glm::vec3>& data) {
  for (const auto& t : m.triangles) {
    for (std::uint32_t i : t)
      if (i >= m.positions.size())
        throw Error(name + ": triangle vertex index " + std::to_string(i) + " is out of range (" +
                    std::to_string(m.positions.size()) + " vertices)");
    appendFlatTriangle(data, m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]);
  }
  return int(m.triangles.size() * 3);
}

void bindFlatTriangleLayout(const gl::VertexArray& vao, const gl::Buffer& vertices) {
  glVertexArrayVertexBuffer(vao.id(), 0, vertices.id(), 0, 2 * sizeof(glm::vec3));
  for (GLuint a = 0; a < 2; ++a) {
    glEnableVertexArrayAttrib(vao.id(), a);
    glVertexArrayAttribFormat(vao.id(), a, 3, GL_FLOAT, GL_FALSE, a * sizeof(glm::vec3));
    glVertexArrayAttribBinding(vao.id(), a, 0);
  }
}

void ViewDepthRange::add(const Camera& camera, const glm::dvec3& forward, const glm::dvec3& p) {
  const double z = glm::dot(p - camera.eye, forward);
  zmin = std::min(zmin, z);
  zmax = std::max(zmax, z);
}

std::pair<double, double> ViewDepthRange::planes(const Camera& camera) const {
  const double span = std::max(zmax - zmin, 1e-3);
  double near = zmin - 0.01 * span, far = zmax + 0.01 * span;
  near = camera.orthographic ? std::max(near, 0.0) : std::max(near, 1e-4 * far);
  if (!(far > near)) far = near + 1.0;  // everything behind the eye: nothing to draw
  return {near, far};
}

}  // namespace easel
