#pragma once
// Text bars of a histogram, for `easel info`.
#include <string>

#include "data/histogram.h"

namespace easel {

// One line per bin: its value interval, count and a bar of up to `width` characters; a last line
// counts the non-finite voxels when there are any.
std::string formatHistogram(const Histogram& h, HistogramScale scale = HistogramScale::Log,
                            int width = 50);

}  // namespace easel
