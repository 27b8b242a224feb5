#pragma once
// The passes over the voxels behind VolumeHistograms (internal to easel_data): templates on the
// stored type so that the inner loops read the voxels directly, without a switch per voxel.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "data/histogram.h"
#include "data/volume.h"
#include "data/volume_histograms.h"

namespace easel::histogram_scan {

// The brick edge the scans walk with: brickSize 0 (global only) makes the whole volume one brick.
int scanBrick(const Volume& v, int brickSize) {
  const auto& d = v.dims();
  return brickSize > 0 ? brickSize : std::max({d[0], d[1], d[2], 1});
}

// Calls f(brick, first voxel, voxels, stride) for every run of a row that lies in one brick.
template <class T, class F>
void forEachRun(const Volume& v, int brickSize, F&& f) {
  const auto& d = v.dims();
  const int b = scanBrick(v, brickSize);
  const std::size_t gx = std::size_t(d[0] + b - 1) / b, gy = std::size_t(d[1] + b - 1) / b;
  const std::size_t stride = std::size_t(v.components());
  const T* base = v.as<T>();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j) {
      const T* row = base + (std::size_t(k) * d[1] + j) * d[0] * stride;
      const std::size_t brickRow = (std::size_t(k / b) * gy + std::size_t(j / b)) * gx;
      for (std::size_t bx = 0; bx < gx; ++bx) {
        const std::size_t i0 = bx * b;
        f(brickRow + bx, row + i0 * stride, int(std::min<std::size_t>(b, d[0] - i0)), stride);
      }
    }
}

struct BrickRange {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  std::uint64_t finite = 0, nonFinite = 0;
};

template <class T>
void scanRanges(const Volume& v, int brickSize, std::vector<BrickRange>& out) {
  forEachRun<T>(v, brickSize, [&](std::size_t brick, const T* p, int n, std::size_t stride) {
    BrickRange& r = out[brick];
    // Locals, not r's members: through the reference every voxel would wait on a store.
    if constexpr (std::is_floating_point_v<T>) {
      double lo = r.min, hi = r.max;
      int bad = 0;
      for (int i = 0; i < n; ++i) {
        const double x = p[i * stride];
        if (!std::isfinite(x)) {
          ++bad;
          continue;
        }
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      r.min = lo;
      r.max = hi;
      r.nonFinite += std::uint64_t(bad);
      r.finite += std::uint64_t(n - bad);
    } else {
      T lo = p[0], hi = p[0];
      for (int i = 1; i < n; ++i) {
        lo = std::min(lo, p[i * stride]);
        hi = std::max(hi, p[i * stride]);
      }
      r.min = std::min(r.min, double(lo));
      r.max = std::max(r.max, double(hi));
      r.finite += std::uint64_t(n);
    }
  });
}

// Counts every voxel into the bins of its brick (brickStride = bins), or all into one histogram
// (brickStride = 0). Integer values go through a table of each stored value's bin, built with
// HistogramBins::binOf so that the region query's voxel-by-voxel path bins identically.
template <class T, class Count>
void countBins(const Volume& v, int brickSize, const HistogramBins& bins, ValueRange stored,
               Count* counts, std::size_t brickStride) {
  const double slope = v.rescaleSlope, intercept = v.rescaleIntercept;
  if constexpr (std::is_floating_point_v<T>) {
    forEachRun<T>(v, brickSize, [&](std::size_t brick, const T* p, int n, std::size_t stride) {
      Count* c = counts + brick * brickStride;
      for (int i = 0; i < n; ++i) {
        const double x = p[i * stride];
        if (std::isfinite(x)) ++c[bins.binOf(x * slope + intercept)];
      }
    });
  } else {
    const auto first = int(stored.min), last = int(stored.max);
    std::vector<std::uint32_t> binOfStored(std::size_t(last - first + 1));
    for (int s = first; s <= last; ++s)
      binOfStored[std::size_t(s - first)] = std::uint32_t(bins.binOf(s * slope + intercept));
    forEachRun<T>(v, brickSize, [&](std::size_t brick, const T* p, int n, std::size_t stride) {
      Count* c = counts + brick * brickStride;
      for (int i = 0; i < n; ++i) ++c[binOfStored[std::size_t(int(p[i * stride]) - first)]];
    });
  }
}

template <class F>
void dispatch(VoxelType t, F&& f) {
  switch (t) {
    case VoxelType::U8: f(std::uint8_t{}); break;
    case VoxelType::I16: f(std::int16_t{}); break;
    case VoxelType::U16: f(std::uint16_t{}); break;
    case VoxelType::F32: f(float{}); break;
  }
}

// The voxels of `box` one by one, with the same arithmetic as countBins: a region's partial
// bricks then agree with the whole ones bin for bin.
template <class T>
void countBox(const Volume& v, const VoxelBox& box, Histogram& h) {
  const auto& d = v.dims();
  const double slope = v.rescaleSlope, intercept = v.rescaleIntercept;
  const std::size_t stride = std::size_t(v.components());
  const int n = box.max[0] - box.min[0];
  for (int k = box.min[2]; k < box.max[2]; ++k)
    for (int j = box.min[1]; j < box.max[1]; ++j) {
      const T* p = v.as<T>() + ((std::size_t(k) * d[1] + j) * d[0] + box.min[0]) * stride;
      for (int i = 0; i < n; ++i) {
        const double x = p[i * stride];
        if (!std::isfinite(x))
          ++h.nonFinite;
        else
          ++h.counts[std::size_t(h.bins.binOf(x * slope + intercept))];
      }
    }
}

}  // namespace easel::histogram_scan
