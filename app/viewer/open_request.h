#pragma once
// What the viewer opens: an input as the command line takes it (scene, study, DICOM folder,
// phantom:NAME) and, for a DICOM folder holding several series, the SeriesInstanceUID picked.
#include <string>

namespace easel {

struct OpenRequest {
  std::string input;
  std::string series;  // empty: the loader's choice (the series with most slices)
  bool operator==(const OpenRequest&) const = default;
  // "DIR (series UID)" for titles, menus and messages; the input alone without a series.
  std::string label() const { return series.empty() ? input : input + " (series " + series + ")"; }
};

}  // namespace easel
