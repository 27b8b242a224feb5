#pragma once
// Neighbourhood Meta-Data (NMD): for each material a frame's spatial conditions reference, the
// average of its classifier response P(C_m | y) (tf/classifiers.h) over the blocks of
// NmdOptions (tf/spatial_conditions.h), quantised to 8 bits and read back with trilinear
// interpolation between block centres. Block j along an axis covers voxels
// [j*s - h, j*s - h + B) clipped to the volume (s the stride, B the block size, h = (B - s) / 2
// rounded down), averaged over the finite voxels it holds; its centre is at j*s - h + (B - 1)/2
// (j*s + (s - 1)/2 when h is exact).
//
// Memory: one byte per block per material. A 256^3 grid of blocks is 16 MiB per material,
// where local histograms of 16^2 bins at the same granularity would take 4 GiB.
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "tf/spatial_conditions.h"

namespace easel {

struct NmdGrid {
  std::array<int, 3> volumeDims{0, 0, 0};
  NmdOptions options;
  std::array<int, 3> dims{0, 0, 0};  // blocks per axis: ceil(volumeDims / stride)

  static NmdGrid forVolume(const std::array<int, 3>& volumeDims, const NmdOptions& options);
  std::size_t blockCount() const;
  // Index-space coordinate of block 0's centre along each axis.
  double firstCentre() const;
  // Block coordinate (fractional, unclamped) of an index-space position.
  glm::dvec3 blockCoordinate(const glm::dvec3& index) const;
  // The voxel interval [first, last) block j covers along `axis`, clipped to the volume.
  std::array<int, 2> voxelSpan(int axis, int j) const;
  friend bool operator==(const NmdGrid&, const NmdGrid&) = default;
};

struct NmdVolume {
  NmdGrid grid;
  std::vector<std::string> materials;  // canonical labels, channel order
  // Channels per stored texel: 1, 2 or 4 (3 materials are padded to 4, as RGBA8 uploads them).
  int texelChannels = 0;
  std::vector<std::uint8_t> texels;  // blockCount * texelChannels, x fastest

  static int texelChannelsFor(int materials) { return materials <= 2 ? materials : 4; }
  std::uint8_t at(int channel, int x, int y, int z) const;
  // The NMD of every material at an index-space position, trilinear between block centres,
  // clamped at the outer centres: out[c] for c < materials.size(), in [0, 1].
  void sample(const glm::dvec3& index, double* out) const;
  // Bounds of sample() over the index-space box [lo, hi]: lo[c] <= sample <= hi[c] there (the
  // range of the block values interpolation can read), one pair per material.
  void range(const glm::dvec3& lo, const glm::dvec3& hi, double* min, double* max) const;
  std::size_t memoryBytes() const { return texels.size(); }
  // What local histograms with `bins` 8-bit bins per block would take instead.
  std::size_t histogramBytes(int bins) const { return grid.blockCount() * std::size_t(bins); }
};

}  // namespace easel
