#pragma once
// Computes one material's NMD channel (classify/nmd.h) from a volume and a transfer function's
// classifiers: P(C_m | y) per voxel, then normalised box sums over the blocks, separably (three
// passes of prefix sums, so the cost does not grow with the block size), multi-threaded.
#include <cstdint>
#include <string>
#include <vector>

#include "classify/nmd.h"
#include "data/volume.h"
#include "tf/classifiers.h"

namespace easel {

// P(C_m | y) of the material with this canonical label, per voxel (x fastest); NaN where the
// voxel is not finite. For classifiers over (value, gradient magnitude), y is both at the voxel;
// on a two-channel volume, y is channel 1's value (channel 0 is the value). Throws easel::Error
// when the function has no such label or the volume has more than two components.
std::vector<float> materialProbabilities(const Volume& volume,
                                         const MaterialClassifiers& classifiers,
                                         const std::string& material);
// |gradient| in value units per mm at each voxel: central differences one voxel apart, clamped
// at the faces, mapped to world by the inverse transpose (NaN next to a non-finite voxel).
std::vector<float> gradientMagnitudes(const Volume& volume);
// For integer volumes and 1D classifiers: P(C_m | value(stored)) for every stored value from the stored range's
// minimum to its maximum (the exact per-voxel answer, and the material's signature in the cache).
std::vector<float> storedValueProbabilities(const Volume& volume,
                                            const MaterialClassifiers& classifiers,
                                            const std::string& material);
// The per-voxel probabilities that table gives (what materialProbabilities returns for integer
// volumes and 1D classifiers).
std::vector<float> probabilitiesFromStoredValues(const Volume& volume,
                                                 const std::vector<float>& table);

// Block averages of `perVoxel` (NaN entries excluded from both sums and counts; a block with no
// finite voxel averages 0), in [0, 1], blockCount() of them, x fastest. `threads` <= 0: all cores.
std::vector<double> blockAverages(const std::vector<float>& perVoxel, const NmdGrid& grid,
                                  int threads = 0);
// round(255 * average): the stored form (error at most 0.5 / 255 per block).
std::vector<std::uint8_t> quantiseNmd(const std::vector<double>& averages);

}  // namespace easel
