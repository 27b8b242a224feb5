#pragma once
// How well materials can be told apart by their values, measured against a ground-truth label
// map (a phantom's): by a given transfer function's classifiers, and by the best any 1D or 2D
// transfer function could do at a given resolution. The question it answers is the one dual-energy
// CT raises: iodine contrast and bone overlap in either energy alone, so no 1D function over one
// energy separates them, while a 2D function over both energies can.
//
// Only voxels whose truth is one of the given classes count; mixed voxels (label 255, as in
// DualEnergyPhantom::sampleInteriorMaterials) and voxels with a non-finite value are skipped.
#include <array>
#include <cstddef>
#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "data/phantom/phantom_options.h"
#include "data/volume.h"
#include "tf/transfer_function.h"

namespace easel {

// A truth material and the transfer-function label meant to classify it ("contrast" for iodine).
struct MaterialLabel {
  Material material;
  std::string label;
};

struct SeparabilityReport {
  std::vector<MaterialLabel> classes;
  // confusion[t][c]: voxels of truth classes[t] classified as classes[c]; the last column
  // (c == classes.size()) counts those classified as anything else: the null class, or a label
  // that is not among the classes.
  std::vector<std::vector<std::size_t>> confusion;
  std::size_t voxels = 0;  // voxels evaluated
  std::size_t errors = 0;  // of them, classified as anything but their truth's label

  double errorRate() const { return voxels == 0 ? 0.0 : double(errors) / double(voxels); }
  std::size_t truthCount(std::size_t t) const;  // voxels of truth classes[t]
  // "error 2.10% of 1536 voxels; contrast 768: 12 as bone, 3 other; bone 768: ..."
  std::string summary() const;
};

// Classifies each voxel by MaterialClassifiers(tf).probabilities(x, y), the winner being the most
// probable class including the null class (ties go to the null class, then to the label first in
// alphabetical order).
// A two-channel function (axes TwoChannels) reads x = channel 0 and y = channel 1; a 1D function
// reads channel 0 alone. easel::Error when `classes` is empty or repeats a material or label, when
// the function has no widget with one of the labels (compared as tf/labels.h canonical labels), is
// over value-gradient axes, or is two-channel and `values` has one channel, and when the truth
// map is not a one-channel U8 volume on the values' grid.
SeparabilityReport classifierSeparability(const Volume& values, const Volume& truth,
                                          const TransferFunction& tf,
                                          const std::vector<MaterialLabel>& classes);

// The lowest error any 1D transfer function over `channel` could reach when its classifiers can
// change only every binWidth (physical units; bins are [n w, (n + 1) w)): in each bin the
// majority truth class wins (ties to the earlier class). It is Bayes-optimal per bin but
// evaluated on the voxels it was fitted to, so it is optimistic, the more so the narrower the bins
// relative to the noise: a lower bound for real functions, not an achievable figure.
SeparabilityReport bestThresholdSeparability(const Volume& values, int channel, const Volume& truth,
                                             const std::vector<MaterialLabel>& classes,
                                             double binWidth);

// The same over 2D bins of (channels[0], channels[1]) of binWidth.x by binWidth.y: the lowest
// error of any two-channel transfer function at that resolution.
SeparabilityReport bestJointSeparability(const Volume& values, std::array<int, 2> channels,
                                         const Volume& truth,
                                         const std::vector<MaterialLabel>& classes,
                                         glm::dvec2 binWidth);

}  // namespace easel
