#pragma once
// Small builders shared by the BSP tests.
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "fusion/bsp/oriented_box.h"

namespace easel::fusion::testing {

// An axis-aligned world box [lo, hi] (identity matrix).
inline OrientedBox aabb(const glm::dvec3& lo, const glm::dvec3& hi) {
  OrientedBox b;
  b.lo = lo;
  b.hi = hi;
  return b;
}

// The index box [lo, hi] under an arbitrary matrix.
inline OrientedBox boxWith(const glm::dmat4& m, const glm::dvec3& lo, const glm::dvec3& hi) {
  OrientedBox b;
  b.indexToWorld = m;
  b.lo = lo;
  b.hi = hi;
  return b;
}

}  // namespace easel::fusion::testing
