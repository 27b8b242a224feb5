#pragma once
// Meshes as the mesh passes rasterise them (the opaque pass and the A-buffer build): each
// triangle's three vertices carry its face normal, interleaved position / normal
// (shaders/fusion/mesh.vert.glsl), so shading is flat without a geometry stage, as the CPU
// references' ray-triangle hits are; and the near and far planes that hold what is drawn.
#include <glm/vec3.hpp>
#include <string>
#include <utility>
#include <vector>

#include "data/camera.h"
#include "data/mesh.h"
#include "renderer/gl/objects.h"

namespace easel {

// Appends one triangle (3 vertices, 6 vec3).
void appendFlatTriangle(std::vector<glm::vec3>& data, const glm::vec3& a, const glm::vec3& b,
                        const glm::vec3& c);
// Appends every triangle of `mesh`; throws easel::Error naming `name` for a vertex index out
// of range. Returns the vertices appended.
int appendFlatTriangles(const Mesh& mesh, const std::string& name, std::vector<glm::vec3>& data);
// Attribute 0 position, 1 face normal, from `vertices` on binding 0 of `vao`.
void bindFlatTriangleLayout(const gl::VertexArray& vao, const gl::Buffer& vertices);

// The view-axis depth range of points, widened as they are added.
struct ViewDepthRange {
  double zmin = 1e300, zmax = -1e300;
  void add(const Camera& camera, const glm::dvec3& forward, const glm::dvec3& p);
  // Near and far planes holding the range with a 1% margin; the near plane stays in front of
  // the eye (perspective) or on the view plane (orthographic): nothing behind it is on a ray.
  std::pair<double, double> planes(const Camera& camera) const;
};

}  // namespace easel
