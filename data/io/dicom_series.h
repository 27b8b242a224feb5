#pragma once
// DICOM series directories through vtk-dicom (GDCM decodes compressed transfer syntaxes).
#include <filesystem>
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

}  // namespace easel
