#pragma once
// Multi-channel volumes: K single-channel studies on one grid as one volume of K channels (a
// dual-energy pair, T1/T2/FLAIR), and the channels a frame actually reads picked out of one.
//
// A frame draws at most two channels (a 1D function reads one, a 2D function over two channels
// reads two), so the renderers only ever see the channels they sample: "model only what the
// scene requires".
#include <string>
#include <vector>

#include "data/volume.h"

namespace easel {

// One channel to assemble: a single-channel volume, its name (unique; empty: taken from the
// file name, its stem: "T1" for "/d/T1.nii.gz") and where it came from, for messages (empty:
// the volume's `source`).
struct ChannelSource {
  Volume volume;
  std::string name;
  std::string path;
};

// The sources as one volume of sources.size() (1..4) channels, in the given order, named and
// rescaled per channel (Volume::channels). Every source must have one channel and the same grid
// as the first: equal dimensions, and voxel-to-world matrices whose spacing, origin and
// direction cosines agree within 1e-4 mm (positions) and 1e-6 (cosines). Otherwise InputError
// naming both files and listing every difference (dims, spacing, origin, direction). Storage:
// the sources' common voxel type, or float32 when they differ (stored values converted exactly,
// rescales kept per channel). Warnings of the sources are kept, prefixed by their channel.
Volume assembleChannels(std::vector<ChannelSource> sources);

// The channels `which` (indices, 1..4 of them, repeats allowed) of `v` as a new volume on the
// same grid with which.size() channels. One channel gives a plain scalar volume: its rescale in
// rescaleSlope/Intercept and no `channels` list, so everything written for scalar volumes reads
// it unchanged. Several channels keep their Volume::channels entries (a repeated channel's name
// gets " (2)", names staying unique); a volume without a list gives one without. Error naming
// the volume for an index out of range.
Volume selectChannels(const Volume& v, const std::vector<int>& which);

// The index of a channel given by name (exact, then case-insensitive) or by decimal index;
// InputError(where, ...) listing the volume's channels when there is none such (or when, case
// ignored, several match).
int channelIndex(const Volume& v, const std::string& nameOrIndex, const std::string& where);

}  // namespace easel
