#pragma once
// A triangle mesh (or polyline set) in Easel's world frame (LPS, mm).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace easel {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;                 // per vertex; empty if the file had none
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::vector<std::uint32_t>> polylines;  // for streamlines; may be empty
  std::string source;
};

}  // namespace easel
