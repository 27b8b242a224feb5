#pragma once
// Trilinear interpolation at a continuous index position, clamped to the grid's edges exactly as a
// GL sampler with CLAMP_TO_EDGE reads: the position is clamped to the outer voxel centres first,
// so in the outer half voxel the taps are the last two voxels with weights 1 and 0, and taps past
// the last voxel read the last one. All 8 taps are summed even at zero weight, so a non-finite
// neighbour makes the sample non-finite, as on the GPU. One definition for every CPU grid that
// the renderers also sample (volumes, shift fields).
#include <algorithm>
#include <array>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace easel {

// at(i, j, k) returns the voxel value at in-grid indices.
template <class At>
double trilinearClamped(const std::array<int, 3>& d, const glm::dvec3& p, const At& at) {
  const glm::dvec3 q = glm::clamp(p, glm::dvec3(0.0), glm::dvec3(d[0] - 1, d[1] - 1, d[2] - 1));
  const glm::dvec3 b = glm::floor(q);
  const glm::dvec3 f = q - b;
  const int i = int(b.x), j = int(b.y), k = int(b.z);
  double acc = 0.0;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const double w = (dx ? f.x : 1.0 - f.x) * (dy ? f.y : 1.0 - f.y) * (dz ? f.z : 1.0 - f.z);
        acc += w * double(at(std::min(i + dx, d[0] - 1), std::min(j + dy, d[1] - 1),
                             std::min(k + dz, d[2] - 1)));
      }
  return acc;
}

}  // namespace easel
