#pragma once
// A volume's global histogram and its local (per-brick) histograms over the same bins, with an
// exact query for any voxel box. Built once per volume state and cached by Volume::histograms().
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "data/histogram.h"
#include "data/histogram_options.h"
#include "data/volume.h"

namespace easel {

// Half-open voxel box: min[a] <= index[a] < max[a] on each axis.
struct VoxelBox {
  std::array<int, 3> min{0, 0, 0};
  std::array<int, 3> max{0, 0, 0};
  std::size_t voxelCount() const;
  bool operator==(const VoxelBox&) const = default;
};
// Throws easel::Error naming the box, the axis and the dimensions unless the box is non-empty
// and inside a volume of `dims`.
void checkVoxelBox(const VoxelBox& box, const std::array<int, 3>& dims);

struct BrickSummary {
  VoxelBox box;                  // bricks of the last row/column/slice may be smaller
  ValueRange range;              // of the finite physical values; {0, 0} when finite == 0
  std::uint32_t finite = 0;
  std::uint32_t nonFinite = 0;
};

// Histograms of component 0. The voxels are read twice: a min/max pass (global and per brick)
// and a counting pass that fills every brick's bins; the global counts are the sum of the
// bricks', so the two agree exactly by construction.
class VolumeHistograms {
 public:
  // Throws easel::Error for bins or brick sizes out of range, LimitError when the bricks'
  // counts would need more than kMaxLocalHistogramBytes.
  VolumeHistograms(const Volume& v, const HistogramOptions& options);

  static constexpr std::size_t kMaxLocalHistogramBytes = std::size_t{1} << 30;
  static constexpr int kMaxBrickSize = 1024;  // 1024^3 voxels still fit the 32-bit brick counts

  const HistogramOptions& options() const { return options_; }
  const HistogramBins& bins() const { return global_.bins; }
  const Histogram& global() const { return global_; }

  // Bricks in x-fastest order; empty when options().brickSize == 0.
  const std::array<int, 3>& brickGrid() const { return grid_; }
  const std::vector<BrickSummary>& bricks() const { return bricks_; }
  std::span<const std::uint32_t> brickCounts(std::size_t brick) const;
  Histogram brickHistogram(std::size_t brick) const;

  // Exact histogram of the voxels in `box` of `v`, which must be the volume these histograms
  // were computed from (same dimensions, rescale and revision, else easel::Error): bricks
  // wholly inside contribute their counts, the others are counted voxel by voxel.
  Histogram region(const Volume& v, const VoxelBox& box) const;

 private:
  void checkSameVolume(const Volume& v) const;
  void addVoxels(const Volume& v, const VoxelBox& box, Histogram& h) const;

  HistogramOptions options_;
  std::array<int, 3> dims_{0, 0, 0};
  double slope_ = 1.0, intercept_ = 0.0;
  std::uint64_t revision_ = 0;
  Histogram global_;
  std::array<int, 3> grid_{0, 0, 0};
  std::vector<BrickSummary> bricks_;
  std::vector<std::uint32_t> brickCounts_;  // bricks_.size() x bins().count
};

// Volume::histograms(options)->region(v, box): the cached histograms are built on first use.
Histogram regionHistogram(const Volume& v, const VoxelBox& box,
                          const HistogramOptions& options = {});

}  // namespace easel
