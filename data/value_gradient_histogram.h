#pragma once
// The joint histogram of value and gradient magnitude: what a 2D transfer function over
// (value, gradient magnitude) is drawn against (Kniss et al.: boundaries between materials are
// arches, rising from each material's value to a peak gradient between them).
//
// The gradient is the renderer's y axis (shaders/raycast/gradient.glsl and the CPU reference's
// gradientWorld): central differences one voxel apart of the physical value, indices clamped
// to the grid as a CLAMP_TO_EDGE fetch reads them, mapped to world by the inverse transpose of
// voxelToWorld, so its unit is the value's per mm (HU/mm for CT). It is taken at the voxel
// centres, where every kernel the renderer samples with reads the voxels themselves.
#include <cstdint>
#include <vector>

#include "data/histogram.h"
#include "data/volume.h"

namespace easel {

struct ValueGradientHistogram {
  int channel = 0;
  HistogramBins x;                    // the channel's physical values (chooseHistogramBins)
  HistogramBins y;                    // gradient magnitude from 0 to maxGradient
  double maxGradient = 0.0;           // the largest finite magnitude (0: a constant volume)
  std::vector<std::uint64_t> counts;  // x.count * y.count, x fastest
  // Voxels whose value or any of the six neighbours the differences read is NaN/Inf: the
  // renderer draws their samples transparent, and they are not counted.
  std::uint64_t nonFinite = 0;

  std::uint64_t at(int ix, int iy) const {
    return counts[std::size_t(iy) * std::size_t(x.count) + std::size_t(ix)];
  }
  std::uint64_t total() const;
};

// The world gradient magnitude at voxel (i, j, k) of channel c, as defined above; NaN where it
// reads a non-finite voxel.
double gradientMagnitudeAt(const Volume& v, int i, int j, int k, int c = 0);
// The largest finite gradient magnitude over the volume (0 for a constant one).
double maxGradientMagnitude(const Volume& v, int c = 0);

// Bins per axis: values as data/histogram.h lays them out, gradient magnitude in binsY equal
// bins from 0 to the largest magnitude (the last closed; a constant volume: from 0 to 1).
// Error for a channel out of range or bins outside 1..kMaxValueGradientBins.
inline constexpr int kMaxValueGradientBins = 4096;
ValueGradientHistogram valueGradientHistogram(const Volume& v, int binsX, int binsY, int c = 0);

}  // namespace easel
