#pragma once
// The joint histogram of two channels of a multi-channel volume: what a 2D transfer function over
// (channel a, channel b) is drawn against (dual-energy CT: iodine and bone lie on different lines
// through the soft-tissue cluster, which neither channel's own histogram shows).
#include <cstdint>
#include <string>
#include <vector>

#include "data/histogram.h"
#include "data/volume.h"

namespace easel {

struct JointHistogram {
  int channelX = 0, channelY = 1;
  std::string nameX, nameY;
  HistogramBins x, y;                 // over each channel's physical value range
  std::vector<std::uint64_t> counts;  // x.count * y.count, x fastest
  std::uint64_t nonFinite = 0;        // voxels where either channel is NaN/Inf (not counted)

  std::uint64_t at(int ix, int iy) const {
    return counts[std::size_t(iy) * std::size_t(x.count) + std::size_t(ix)];
  }
  std::uint64_t total() const;
};

// Physical values of channels cx and cy, bins per axis over each channel's range (the last bin
// closed). Error for a channel out of range, the same channel twice, or bins outside
// 1..kMaxJointHistogramBins.
inline constexpr int kMaxJointHistogramBins = 4096;
JointHistogram jointHistogram(const Volume& v, int cx, int cy, int binsX, int binsY);

// A text density map, rows from high y at the top to low y, one character per bin: ' ' empty,
// then ".:-=+*#%@" by log(count) (or count, linear) relative to the fullest bin; axis labels on
// the left and below.
std::string formatJointHistogram(const JointHistogram& h, HistogramScale scale);

}  // namespace easel
