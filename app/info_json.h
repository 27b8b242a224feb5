#pragma once
// `easel info --json`: the facts of the text report, and the histograms with their bin edges.
#include <optional>
#include <string>
#include <vector>

#include "data/histogram.h"
#include "data/io/dicom_series.h"
#include "data/joint_histogram.h"
#include "data/volume.h"
#include "data/volume_histograms.h"

namespace easel::app {

struct InfoRegion {
  VoxelBox box;
  Histogram histogram;
};

// One JSON document (pretty-printed, newline-terminated).
std::string infoJson(const Volume& v, const std::vector<DicomSeriesInfo>& series,
                     const Histogram& global, const std::optional<InfoRegion>& region,
                     const std::optional<JointHistogram>& joint, HistogramScale scale);

}  // namespace easel::app
