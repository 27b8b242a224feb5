#include "data/joint_histogram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "data/error.h"

namespace easel {

std::uint64_t JointHistogram::total() const {
  return std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
}

JointHistogram jointHistogram(const Volume& v, int cx, int cy, int binsX, int binsY) {
  const std::string name = v.source.empty() ? "the volume" : "'" + v.source + "'";
  for (int c : {cx, cy})
    if (c < 0 || c >= v.components())
      throw Error("joint histogram: " + name + " has no channel " + std::to_string(c) +
                  " (it has " + std::to_string(v.components()) + ")");
  if (cx == cy)
    throw Error("joint histogram: needs two different channels, got '" + v.channelName(cx) +
                "' twice");
  for (int b : {binsX, binsY})
    if (b < 1 || b > kMaxJointHistogramBins)
      throw Error("joint histogram: " + std::to_string(b) + " bins per axis; allowed 1.." +
                  std::to_string(kMaxJointHistogramBins));
  JointHistogram h;
  h.channelX = cx, h.channelY = cy;
  h.nameX = v.channelName(cx), h.nameY = v.channelName(cy);
  h.x = chooseHistogramBins(v.storedChannelRange(cx), v.type(), v.slopeOf(cx), v.interceptOf(cx),
                            binsX);
  h.y = chooseHistogramBins(v.storedChannelRange(cy), v.type(), v.slopeOf(cy), v.interceptOf(cy),
                            binsY);
  h.counts.assign(std::size_t(h.x.count) * std::size_t(h.y.count), 0);
  const auto& d = v.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const double a = v.value(i, j, k, cx), b = v.value(i, j, k, cy);
        if (!std::isfinite(a) || !std::isfinite(b)) {
          ++h.nonFinite;
          continue;
        }
        ++h.counts[std::size_t(h.y.binOf(b)) * std::size_t(h.x.count) + std::size_t(h.x.binOf(a))];
      }
  return h;
}

std::string formatJointHistogram(const JointHistogram& h, HistogramScale scale) {
  static const char levels[] = ".:-=+*#%@";
  const int nLevels = int(sizeof levels) - 1;
  const std::uint64_t peak = *std::max_element(h.counts.begin(), h.counts.end());
  std::string out;
  char buf[64];
  for (int iy = h.y.count - 1; iy >= 0; --iy) {
    std::snprintf(buf, sizeof buf, "%10.4g |", h.y.binRange(iy).min);
    out += buf;
    for (int ix = 0; ix < h.x.count; ++ix) {
      const std::uint64_t n = h.at(ix, iy);
      if (n == 0 || peak == 0) {
        out += ' ';
        continue;
      }
      const double t = scale == HistogramScale::Log
                           ? std::log1p(double(n)) / std::log1p(double(peak))
                           : double(n) / double(peak);
      out += levels[std::clamp(int(std::ceil(t * nLevels)) - 1, 0, nLevels - 1)];
    }
    out += "\n";
  }
  out += std::string(11, ' ') + "+" + std::string(std::size_t(h.x.count), '-') + "\n";
  std::snprintf(buf, sizeof buf, "%12s%-.6g", "", h.x.lo);
  out += buf;
  std::snprintf(buf, sizeof buf, " .. %.6g", h.x.hi());
  out += buf;
  out += "  (x: " + h.nameX + ", y: " + h.nameY + ", " + histogramScaleName(scale) +
         "-scaled density, " + std::to_string(h.total()) + " voxels)\n";
  return out;
}

}  // namespace easel
