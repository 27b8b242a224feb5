#pragma once
// Multi-channel volumes from files: one single-channel volume file (or DICOM series) per
// channel, on one grid (co-registered MR contrasts, a dual-energy pair exported as NIfTI).
#include <filesystem>
#include <string>
#include <vector>

#include "data/volume.h"

namespace easel {

struct ChannelFile {
  std::filesystem::path path;  // anything loadVolume() reads
  std::string name;            // empty: the file's stem ("T1" for "T1.nii.gz")
  std::string seriesUid;       // DICOM: the series to take from a directory of several
};

// Loads each file with loadVolume() and assembles them with assembleChannels() (data/channels.h):
// channels in the given order, each with its file's rescale; InputError naming the file for a
// file that cannot be read or is not single-channel, and naming both files for one off the
// first file's grid. 1 to 4 files, else Error (checked before anything is read).
Volume loadChannels(const std::vector<ChannelFile>& files);

}  // namespace easel
