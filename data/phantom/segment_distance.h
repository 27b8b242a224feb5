#pragma once
#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace easel {

// Parameter in [0, 1] of the point of segment ab nearest to p.
inline double segmentParameter(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  if (len2 == 0.0) return 0.0;
  return std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0);
}

inline double segmentDistanceSquared(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
  const glm::dvec3 d = p - (a + (b - a) * segmentParameter(p, a, b));
  return glm::dot(d, d);
}

}  // namespace easel
