#include "data/histogram_format.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace easel {

std::string formatHistogram(const Histogram& h, HistogramScale scale, int width) {
  std::ostringstream out;
  const std::vector<double> heights = h.heights(scale);
  char line[160];
  for (std::size_t b = 0; b < h.counts.size(); ++b) {
    // A non-empty bin always shows one character, however small beside the peak.
    const int bar = h.counts[b] > 0 ? std::max(1, int(width * heights[b])) : 0;
    const ValueRange r = h.bins.binRange(int(b));
    std::snprintf(line, sizeof line, "  %11.6g .. %11.6g %12llu ", r.min, r.max,
                  static_cast<unsigned long long>(h.counts[b]));
    out << line << std::string(std::size_t(bar), '#') << "\n";
  }
  if (h.nonFinite > 0)
    out << "  non-finite (NaN/Inf, not binned) " << h.nonFinite << "\n";
  return out.str();
}

}  // namespace easel
