#pragma once
// Dual-energy CT studies: two series of one study taken at two tube voltages (KVP, 0018,0060)
// in one patient frame (FrameOfReferenceUID, 0020,0052), loaded as one volume of two channels,
// low kV first, so that a 2D transfer function can read both energies at each voxel.
#include <filesystem>
#include <string>
#include <vector>

#include "data/io/dicom_series.h"
#include "data/volume.h"

namespace easel {

struct DualEnergyPair {
  DicomSeriesInfo low, high;  // low.kvp < high.kvp
};

// Every pair of series under `dir` that can be one dual-energy volume: one StudyInstanceUID,
// one non-empty FrameOfReferenceUID, the same number of slices, and KVPs that are both present
// and differ. Low kV first in each pair; pairs ordered by study, frame of reference and kV. A
// study with three such series (80, 100, 140 kV) gives three pairs. Throws InputError only if
// `dir` cannot be scanned.
std::vector<DualEnergyPair> findDualEnergyPairs(const std::filesystem::path& dir);

// The pair as a two-channel volume (data/channels.h), channels named from KVP ("80 kV",
// "140 kV"; no trailing zeros), low kV first, each with its series' rescale; the grids must
// agree as assembleChannels() requires, else InputError naming both series.
//
// Without UIDs the directory must hold exactly one pair (findDualEnergyPairs): none is an
// InputError listing every series with its kV and frame of reference; several list the pairs
// and say to give the two SeriesInstanceUIDs. With UIDs (both, or neither), those two series:
// InputError when either is missing, when they are the same, or when they differ in study or
// frame of reference (saying which, with both values), and when their KVPs are equal. Series
// given explicitly may lack KVP: the channels are then named "low energy" and "high energy" in
// the order given, with a warning saying so. When both KVPs are known the channels are ordered
// by kV, whichever UID was given as low (a warning says when they were given the other way).
Volume loadDualEnergyStudy(const std::filesystem::path& dir, const std::string& lowSeriesUid = {},
                           const std::string& highSeriesUid = {});

}  // namespace easel
