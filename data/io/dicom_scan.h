#pragma once
// Which DICOM series a directory holds, and which of its files are not part of any (VTK-free
// interface over vtkDICOMDirectory).
#include <filesystem>
#include <string>
#include <vector>

#include "data/io/dicom_series.h"

namespace easel::dicom {

struct ScannedSeries {
  DicomSeriesInfo info;
  std::vector<std::string> files;  // as vtkDICOMDirectory names them
};

struct DirectoryScan {
  std::vector<ScannedSeries> series;
  // Parser messages for files that looked like DICOM but could not be read (they name the file).
  std::vector<std::string> unreadable;
  // Regular files of the directory itself that are in no series: not DICOM, or DICOM without
  // pixel data (DICOMDIR is not counted).
  std::vector<std::string> ignored;
  // What GDCM printed while the directory was scanned (a loaded series reports it as warnings).
  std::vector<std::string> libraryMessages;
};

// Throws InputError if `dir` is not a readable directory; an empty result is not an error here.
DirectoryScan scanDicomDirectory(const std::filesystem::path& dir);

// For comparing the scanner's file names with a user's path.
std::string canonicalPath(const std::filesystem::path& p);

// "1.2.3 "Head CT" (90 slices)", or "(empty SeriesInstanceUID)" in place of an empty UID.
std::string describeSeries(const DicomSeriesInfo& info);

}  // namespace easel::dicom
