#pragma once
// Per-vertex normals of a triangle mesh, for surfaces made without them (label surfaces).
#include <glm/vec3.hpp>
#include <vector>

#include "data/mesh.h"

namespace easel {

// The normalised sum of the normals of the triangles around each vertex, each weighted by its
// area (the cross product's length), following the triangles' winding. A vertex with no
// triangle, or whose triangles cancel, gets (0, 0, 0).
std::vector<glm::vec3> vertexNormals(const Mesh& mesh);

}  // namespace easel
