#pragma once
// DICOM series directories through vtk-dicom (GDCM decodes compressed transfer syntaxes).
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "data/volume.h"

namespace easel {

struct DicomSeriesInfo {
  std::string seriesUid;
  std::string description;
  std::string modality;
  std::string patientName;
  std::string studyDescription;
  int sliceCount = 0;
  // What says whether two series can be channels of one study (dual energy): the study, the
  // patient frame their positions are in, and the tube voltage (KVP, 0018,0060; NaN when the
  // header has none). Read from the series' first file.
  std::string studyUid;
  std::string frameOfReferenceUid;
  double kvp = std::numeric_limits<double>::quiet_NaN();
};

// Every series found under `dir` (not recursive beyond what vtkDICOMDirectory scans).
std::vector<DicomSeriesInfo> listDicomSeries(const std::filesystem::path& dir);

// Loads one series: slices ordered by ImagePositionPatient along the slice normal, stored values
// kept (never masked to BitsStored; values above it are reported in warnings), RescaleSlope and
// Intercept in Volume::rescaleSlope/Intercept, gantry tilt as a sheared voxelToWorld, and
// non-uniform spacing / missing or duplicated slices refused with a message naming the gap.
// With several series and an empty `seriesUid`, the one with most slices is taken and a warning
// names the others.
Volume loadDicomSeries(const std::filesystem::path& dir, const std::string& seriesUid = {});

namespace dicom {
struct DirectoryScan;
struct ScannedSeries;
// loadDicomSeries() once the series is chosen, for loaders that take several series of one
// directory (dual energy) and so scan it once: `series` is one of `scan`'s, made of `dir`.
// Warnings about the directory's files that are in no series come first; the other series of
// the directory are the caller's to mention.
Volume loadScannedSeries(const DirectoryScan& scan, const ScannedSeries& series,
                         const std::filesystem::path& dir);
}  // namespace dicom

}  // namespace easel
