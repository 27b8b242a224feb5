#include "data/histogram.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "data/error.h"

namespace easel {

namespace {

HistogramBins singleValue(double v, double width) { return {v - 0.5 * width, width, 1}; }

}  // namespace

HistogramBins chooseHistogramBins(ValueRange stored, VoxelType type, double slope,
                                  double intercept, int bins) {
  if (bins < 1 || bins > kMaxHistogramBins)
    throw Error("histogram bins must be 1.." + std::to_string(kMaxHistogramBins) + ", got " +
                std::to_string(bins));
  if (!std::isfinite(slope) || !std::isfinite(intercept))
    throw Error("histogram of a volume whose rescale is not finite (slope " +
                std::to_string(slope) + ", intercept " + std::to_string(intercept) + ")");
  const double a = stored.min * slope + intercept, b = stored.max * slope + intercept;
  const double lo = std::min(a, b), hi = std::max(a, b);
  const double step = std::abs(slope);
  if (!(hi > lo)) return singleValue(lo, type == VoxelType::F32 || step == 0.0 ? 1.0 : step);
  if (type == VoxelType::F32) {
    const double width = (hi - lo) / bins;
    if (!(width > 0.0) || !std::isfinite(width))
      throw Error("histogram of values " + std::to_string(lo) + ".." + std::to_string(hi) +
                  " cannot be split into " + std::to_string(bins) + " bins");
    return {lo, width, bins};
  }
  // Stored integer values: at most 65536 of them, so the arithmetic below is exact.
  const auto values = std::int64_t(stored.max) - std::int64_t(stored.min) + 1;
  const std::int64_t perBin = (values + bins - 1) / bins;
  const auto count = int((values + perBin - 1) / perBin);
  return {lo - 0.5 * step, double(perBin) * step, count};
}

const char* histogramScaleName(HistogramScale s) {
  return s == HistogramScale::Log ? "log" : "linear";
}

std::uint64_t Histogram::total() const {
  return std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
}

std::uint64_t Histogram::peak() const {
  return counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
}

std::vector<double> Histogram::heights(HistogramScale scale) const {
  std::vector<double> h(counts.size(), 0.0);
  const double top = double(peak());
  if (top == 0.0) return h;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double c = double(counts[i]);
    h[i] = scale == HistogramScale::Log ? std::log1p(c) / std::log1p(top) : c / top;
  }
  return h;
}

}  // namespace easel
