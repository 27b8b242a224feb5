#pragma once
// The coarse min/max grid behind empty-space skipping (GL-free, computed on the CPU once per
// volume and block size), and the per-TF occupancy derived from it.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "data/volume.h"
#include "tf/transfer_function.h"

namespace easel {

struct MinMaxGrid {
  int block = 8;
  std::array<int, 3> dims{0, 0, 0};  // bricks per axis
  std::vector<float> minValue;       // physical values, NaN/Inf voxels ignored
  std::vector<float> maxValue;
};

// Brick (bx,by,bz) covers index positions [b*block - 0.5, (b+1)*block - 0.5) and records the
// range of voxels [b*block - 2, (b+1)*block + 1]: the footprint of every kernel (the cubic
// B-spline reads floor(p)-1 .. floor(p)+2) for any sample inside the brick.
MinMaxGrid computeMinMaxGrid(const Volume& volume, int block);

// 1 where the TF can give a value in the brick's range any opacity, else 0; `maxOpacity(a, b)`
// bounds the opacity over values [a, b] (RenderJob::maxOpacity).
std::vector<std::uint8_t> occupancy(const MinMaxGrid& grid,
                                    const std::function<double(double, double)>& maxOpacity);
std::vector<std::uint8_t> occupancy(const MinMaxGrid& grid, const TfLut& lut);
// The same with each brick's index-space box [lo, hi] passed on, for bounds that depend on where
// the brick is (spatial conditions bound their factors from the NMD over it).
using RegionOpacityBound =
    std::function<double(double a, double b, const glm::dvec3& lo, const glm::dvec3& hi)>;
std::vector<std::uint8_t> occupancyInRegions(const MinMaxGrid& grid,
                                             const RegionOpacityBound& maxOpacity);

}  // namespace easel
