#pragma once
// Wall-clock timing shared by the benchmarks: milliseconds since a time point, and the median of
// repeated runs (robust to the odd slow run on a shared machine).
#include <algorithm>
#include <chrono>
#include <utility>
#include <vector>

#include "data/statistics.h"

namespace easel::bench {

using Clock = std::chrono::steady_clock;

inline double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The median time of max(1, frames) calls of f.
template <class F>
double medianMs(int frames, const F& f) {
  std::vector<double> t;
  for (int i = 0; i < std::max(1, frames); ++i) {
    const auto t0 = Clock::now();
    f();
    t.push_back(msSince(t0));
  }
  return median(std::move(t));
}

}  // namespace easel::bench
