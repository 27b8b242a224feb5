#pragma once
// Small summary statistics for timings.
#include <algorithm>
#include <vector>

namespace easel {

// The middle element (the upper one of an even count), 0 for none: robust to the odd slow frame.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace easel
