#include "renderer/reference/ray_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace easel {

RaySpan intersectIndexBox(const glm::dvec3& origin, const glm::dvec3& dir,
                          const std::array<int, 3>& dims) {
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double lo = -0.5, hi = dims[a] - 0.5;
    if (dir[a] == 0.0) {
      // Parallel to the slab: inside or a miss. A ray exactly on a face counts as inside.
      if (origin[a] < lo || origin[a] > hi) return {0.0, -1.0};
      continue;
    }
    const double inv = 1.0 / dir[a];
    double ta = (lo - origin[a]) * inv, tb = (hi - origin[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return {t0, t1};
}

}  // namespace easel
