#include "fusion/render/visible_boxes.h"

#include <algorithm>

namespace easel {

fusion::OrientedBox fullBox(const Volume& v) {
  fusion::OrientedBox b;
  b.indexToWorld = v.voxelToWorld;
  b.lo = glm::dvec3(-0.5);
  b.hi = glm::dvec3(v.dims()[0], v.dims()[1], v.dims()[2]) - 0.5;
  return b;
}

std::optional<fusion::OrientedBox> visibleBox(const Volume& volume, const MinMaxGrid& grid,
                                              const TfLut& table, double weight) {
  if (!(weight > 0.0)) return std::nullopt;
  const std::vector<std::uint8_t> occ = occupancy(grid, table);
  const auto& g = grid.dims;
  glm::ivec3 lo(g[0], g[1], g[2]), hi(-1);
  for (int z = 0; z < g[2]; ++z)
    for (int y = 0; y < g[1]; ++y)
      for (int x = 0; x < g[0]; ++x)
        if (occ[(std::size_t(z) * g[1] + y) * g[0] + x]) {
          lo = glm::min(lo, glm::ivec3(x, y, z));
          hi = glm::max(hi, glm::ivec3(x, y, z));
        }
  if (hi.x < 0) return std::nullopt;
  fusion::OrientedBox b = fullBox(volume);
  const double block = grid.block;
  b.lo = glm::max(b.lo, glm::dvec3(lo) * block - 0.5);
  b.hi = glm::min(b.hi, (glm::dvec3(hi) + 1.0) * block - 0.5);
  return b;
}

}  // namespace easel
