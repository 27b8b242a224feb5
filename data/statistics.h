#pragma once
// Small summary statistics: medians of timings, percentiles of image values.
#include <algorithm>
#include <vector>

namespace easel {

// The middle element (the upper one of an even count), 0 for none: robust to the odd slow frame.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The value at fraction p in [0, 1] of v's sorted order (index floor(p (n - 1))), found by
// partial sorting, which reorders v; 0 for none.
inline double percentileInPlace(std::vector<float>& v, double p) {
  if (v.empty()) return 0.0;
  const std::size_t k = std::size_t(p * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return double(v[k]);
}

}  // namespace easel
