#pragma once
// Human-readable facts about a volume, for `easel info` and error messages.
#include <string>
#include <vector>

#include "data/volume.h"

namespace easel {

// Letters of the world directions the voxel axes i, j, k point to most, in LPS terms, e.g. "LPS"
// for an axial DICOM series, "RAS"-style flips for NIfTI ("RPI" etc.). Oblique axes get the
// nearest letter.
std::string orientationCode(const Volume& v);

// The multi-line report `easel info` prints before the histograms (data/histogram_format.h).
std::string describeVolume(const Volume& v);

}  // namespace easel
