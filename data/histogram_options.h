#pragma once
// What a volume's histograms are computed with; kept apart so that volume.h can name it without
// pulling in the histogram code.
namespace easel {

struct HistogramOptions {
  int bins = 256;       // requested; see chooseHistogramBins for the count integer data gets
  int brickSize = 32;   // edge of the local-histogram bricks in voxels; 0: global only
  bool operator==(const HistogramOptions&) const = default;
};

}  // namespace easel
