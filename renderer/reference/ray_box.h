#pragma once
// Ray / box intersection in a volume's index space.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "data/volume.h"

namespace easel {

struct RaySpan {
  double t0 = 0.0;  // entry (clamped to 0: a camera inside the volume starts at the eye)
  double t1 = -1.0; // exit; t1 < t0 means the ray misses
  bool hit() const { return t1 >= t0; }
};

// The box [-0.5, dims - 0.5]^3 in index space, hit by origin + t * dir (both in index space,
// t shared with world space because the map is affine).
RaySpan intersectIndexBox(const glm::dvec3& origin, const glm::dvec3& dir,
                          const std::array<int, 3>& dims);

}  // namespace easel
