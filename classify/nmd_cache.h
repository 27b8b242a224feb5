#pragma once
// Keeps each material's NMD channel between frames and recomputes only what changed: every
// channel when the volume (identity, revision, rescale) or the block grid changes, otherwise
// only the materials whose classifier response changed. For integer volumes that response is
// compared exactly, as P(C_m | value) at every stored value, so editing a widget that does not
// change P for a material (its colour, or a shape where that material's likelihood is 0 and no
// normalisation is involved) recomputes nothing for it; for float volumes and classifiers over
// (value, gradient magnitude) the labelled widgets' shapes are compared (any change to them
// recomputes every material).
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "classify/nmd.h"
#include "data/volume.h"
#include "tf/transfer_function.h"

namespace easel {

struct NmdUpdateStats {
  int materialsComputed = 0;  // channels recomputed by the last update
  double milliseconds = 0.0;  // time of the last update
};

class NmdCache {
 public:
  // The NMD of tf.conditions.materials() over `volume`; nullptr when the function has no
  // conditions. Throws easel::Error when a referenced material has no labelled widget.
  std::shared_ptr<const NmdVolume> update(const Volume& volume, const TransferFunction& tf,
                                          int threads = 0);
  const NmdUpdateStats& lastUpdate() const { return stats_; }

 private:
  struct VolumeIdentity {
    const Volume* volume = nullptr;
    const std::byte* data = nullptr;
    std::uint64_t revision = 0;
    double slope = 0.0, intercept = 0.0;
    std::string source;
    friend bool operator==(const VolumeIdentity&, const VolumeIdentity&) = default;
  };
  struct Channel {
    std::vector<float> signature;  // integer volumes: P at each stored value
    std::string widgetSignature;   // float volumes: the labelled widgets' shapes
    std::vector<std::uint8_t> values;
  };

  VolumeIdentity identity_;
  NmdGrid grid_;
  std::map<std::string, Channel> channels_;
  std::shared_ptr<const NmdVolume> last_;
  NmdUpdateStats stats_;
};

// The NMD of `materials` computed from scratch (no cache): tests and benchmarks.
NmdVolume computeNmd(const Volume& volume, const TransferFunction& tf,
                     const std::vector<std::string>& materials, const NmdOptions& options,
                     int threads = 0);
// The same from the materials' per-voxel probabilities (materialProbabilities in
// classify/nmd_encoder.h), one vector per material, for callers that need those too.
NmdVolume nmdFromProbabilities(const NmdGrid& grid, const std::vector<std::string>& materials,
                               const std::vector<std::vector<float>>& perVoxel, int threads = 0);

}  // namespace easel
