#pragma once
// Human-readable facts about a volume, for `easel info` and error messages.
#include <string>
#include <vector>

#include "data/volume.h"

namespace easel {

struct Histogram {
  double lo = 0.0, hi = 1.0;          // physical values
  std::vector<std::uint64_t> counts;  // finite voxels only
};
Histogram computeHistogram(const Volume& v, int bins);

// Letters of the world directions the voxel axes i, j, k point to most, in LPS terms, e.g. "LPS"
// for an axial DICOM series, "RAS"-style flips for NIfTI ("RPI" etc.). Oblique axes get the
// nearest letter.
std::string orientationCode(const Volume& v);

// Text histogram with a log-scaled bar per bin.
std::string formatHistogram(const Histogram& h, int width = 50);

// The multi-line report `easel info` prints.
std::string describeVolume(const Volume& v);

}  // namespace easel
