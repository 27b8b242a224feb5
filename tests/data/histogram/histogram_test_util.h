#pragma once
// Small volumes and brute-force histograms for the histogram tests.
#include <cmath>
#include <cstdint>
#include <random>

#include "data/volume.h"
#include "data/volume_histograms.h"

namespace easel::test {

// Every voxel of `box` counted with binOf on Volume::value, the definition the fast paths meet.
inline Histogram bruteForce(const Volume& v, const HistogramBins& bins, const VoxelBox& box) {
  Histogram h{bins, std::vector<std::uint64_t>(std::size_t(bins.count), 0), 0};
  for (int k = box.min[2]; k < box.max[2]; ++k)
    for (int j = box.min[1]; j < box.max[1]; ++j)
      for (int i = box.min[0]; i < box.max[0]; ++i) {
        const double x = v.value(i, j, k);
        if (std::isfinite(x))
          ++h.counts[std::size_t(bins.binOf(x))];
        else
          ++h.nonFinite;
      }
  return h;
}

inline VoxelBox wholeVolume(const Volume& v) { return {{0, 0, 0}, v.dims()}; }

// Stored values uniform in [lo, hi], the same for a given seed on every platform (the engine's
// sequence is fixed by the standard; the modulo is ours).
inline Volume randomVolume(std::array<int, 3> dims, VoxelType type, int lo, int hi,
                           std::uint64_t seed) {
  Volume v(dims, type);
  std::mt19937_64 rng(seed);
  const auto span = std::uint64_t(hi - lo + 1);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.setStored(i, j, k, double(lo + int(rng() % span)));
  return v;
}

}  // namespace easel::test
