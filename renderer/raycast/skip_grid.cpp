#include "renderer/raycast/skip_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "data/error.h"

namespace easel {

namespace {

// Scans each brick's footprint directly: (B+4)^3 voxels per B^3 brick, exact rather than the
// whole-neighbour-brick dilation, which for B >= 8 would mark most bricks near anything occupied.
template <class T>
void scanBricks(const Volume& v, MinMaxGrid& g) {
  const T* voxels = v.as<T>();
  const auto& d = v.dims();
  const int B = g.block;
  const std::size_t stride = std::size_t(v.components());
  for (int bz = 0; bz < g.dims[2]; ++bz)
    for (int by = 0; by < g.dims[1]; ++by)
      for (int bx = 0; bx < g.dims[0]; ++bx) {
        float lo = std::numeric_limits<float>::infinity();
        float hi = -lo;
        const int z0 = std::max(0, bz * B - 2), z1 = std::min(d[2] - 1, (bz + 1) * B + 1);
        const int y0 = std::max(0, by * B - 2), y1 = std::min(d[1] - 1, (by + 1) * B + 1);
        const int x0 = std::max(0, bx * B - 2), x1 = std::min(d[0] - 1, (bx + 1) * B + 1);
        for (int z = z0; z <= z1; ++z)
          for (int y = y0; y <= y1; ++y) {
            const T* row = voxels + (std::size_t(z) * d[1] + y) * d[0] * stride;
            for (int x = x0; x <= x1; ++x) {
              const float val = float(row[std::size_t(x) * stride]);
              if (!std::isfinite(val)) continue;
              lo = std::min(lo, val);
              hi = std::max(hi, val);
            }
          }
        const std::size_t b = (std::size_t(bz) * g.dims[1] + by) * g.dims[0] + bx;
        // Stored to physical; a negative slope swaps the ends.
        const float a = float(lo * v.rescaleSlope + v.rescaleIntercept);
        const float c = float(hi * v.rescaleSlope + v.rescaleIntercept);
        g.minValue[b] = lo <= hi ? std::min(a, c) : lo;
        g.maxValue[b] = lo <= hi ? std::max(a, c) : hi;
      }
}

}  // namespace

MinMaxGrid computeMinMaxGrid(const Volume& v, int block) {
  if (block < 1) throw Error("empty-space skipping block size must be >= 1");
  MinMaxGrid g;
  g.block = block;
  const auto& d = v.dims();
  for (int a = 0; a < 3; ++a) g.dims[a] = (d[a] + block - 1) / block;
  const std::size_t n = std::size_t(g.dims[0]) * g.dims[1] * g.dims[2];
  g.minValue.resize(n);
  g.maxValue.resize(n);
  switch (v.type()) {
    case VoxelType::U8: scanBricks<std::uint8_t>(v, g); break;
    case VoxelType::I16: scanBricks<std::int16_t>(v, g); break;
    case VoxelType::U16: scanBricks<std::uint16_t>(v, g); break;
    case VoxelType::F32: scanBricks<float>(v, g); break;
  }
  return g;
}

std::vector<std::uint8_t> occupancyInRegions(const MinMaxGrid& g,
                                             const RegionOpacityBound& maxOpacity) {
  std::vector<std::uint8_t> occ(g.minValue.size(), 0);
  std::size_t b = 0;
  for (int z = 0; z < g.dims[2]; ++z)
    for (int y = 0; y < g.dims[1]; ++y)
      for (int x = 0; x < g.dims[0]; ++x, ++b) {
        if (g.minValue[b] > g.maxValue[b]) continue;  // only non-finite voxels: transparent
        const glm::dvec3 lo = glm::dvec3(x, y, z) * double(g.block) - 0.5;
        occ[b] = maxOpacity(g.minValue[b], g.maxValue[b], lo, lo + double(g.block)) > 0.0 ? 1 : 0;
      }
  return occ;
}

std::vector<std::uint8_t> occupancy(const MinMaxGrid& g,
                                    const std::function<double(double, double)>& maxOpacity) {
  return occupancyInRegions(
      g, [&](double a, double b, const glm::dvec3&, const glm::dvec3&) { return maxOpacity(a, b); });
}

std::vector<std::uint8_t> occupancy(const MinMaxGrid& g, const TfLut& lut) {
  return occupancy(g, [&](double a, double b) { return lut.maxOpacity(a, b); });
}

}  // namespace easel
