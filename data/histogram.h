#pragma once
// Histograms of physical voxel values (stored * slope + intercept): the bin layout a volume's
// global and local histograms share, and the heights an editor draws from the counts.
#include <cmath>
#include <cstdint>
#include <vector>

#include "data/volume.h"

namespace easel {

// 2^20 bins of 64-bit counts is 8 MiB per histogram; no editor shows more than a few thousand.
constexpr int kMaxHistogramBins = 1 << 20;

// Bin i holds the values in the half-open interval [lo + i*width, lo + (i+1)*width), i < count.
// Values outside are clamped into the first or last bin, so the maximum of float data, which
// sits exactly on hi(), belongs to the last bin.
struct HistogramBins {
  double lo = -0.5;
  double width = 1.0;
  int count = 1;

  double hi() const { return lo + count * width; }
  ValueRange binRange(int bin) const { return {lo + bin * width, lo + (bin + 1) * width}; }
  // NaN gives -1; +-Inf clamp like any other value outside [lo, hi).
  int binOf(double value) const {
    if (std::isnan(value)) return -1;
    // Truncation is floor for t >= 1; std::floor would be a libm call per voxel without SSE4.1.
    const double t = (value - lo) / width;
    if (!(t >= 1.0)) return 0;
    return t >= double(count) ? count - 1 : int(t);
  }
  bool operator==(const HistogramBins&) const = default;
};

// Bins for component values of `type` whose finite stored values span `stored`.
// Integer types: the edges sit half-way between adjacent stored values and every bin spans the
// same whole number of stored values, so neighbouring bins never differ by one value's worth
// (the comb a histogram of integers otherwise shows), and with bins >= the number of stored
// values in the range each value has a bin of its own, centred on it. `count` is then at most
// that number, and may be a little below `bins` when the values do not divide evenly.
// Float: `bins` equal bins from the minimum to the maximum value.
// A single value v (constant volume; all non-finite gives v = the rescaled 0): one bin centred
// on v, of width one stored step (one unit for float data).
// Throws easel::Error when bins is outside 1..kMaxHistogramBins or the rescale is not finite.
HistogramBins chooseHistogramBins(ValueRange stored, VoxelType type, double slope,
                                  double intercept, int bins);

enum class HistogramScale { Linear, Log };
const char* histogramScaleName(HistogramScale s);

struct Histogram {
  HistogramBins bins;
  std::vector<std::uint64_t> counts;  // finite voxels, counts.size() == bins.count
  std::uint64_t nonFinite = 0;        // NaN/Inf voxels: never binned

  std::uint64_t total() const;  // finite voxels
  std::uint64_t peak() const;
  // Bar heights in [0, 1] relative to the tallest bin: count / peak, or
  // log1p(count) / log1p(peak) so that sparse tissue stays visible beside air. All zero when
  // every bin is empty.
  std::vector<double> heights(HistogramScale scale) const;
};

}  // namespace easel
