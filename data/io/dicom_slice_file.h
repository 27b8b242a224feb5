#pragma once
// One file of a DICOM series read through vtkDICOMReader: the header first (for the geometry
// check), the pixels later, so that each file is parsed once and every error names its file.
#include <vtkDICOMReader.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "data/io/dicom_errors.h"
#include "data/io/dicom_geometry.h"
#include "data/io/dicom_pixels.h"
#include "data/volume.h"

namespace easel::dicom {

struct SliceFile {
  vtkSmartPointer<vtkDICOMReader> reader;  // kept from the header pass to the pixel pass
  vtkSmartPointer<ErrorCollector> errors;
  vtkSmartPointer<ErrorCollector> pipelineErrors;
  SliceHeader header;
  PixelKind kind = PixelKind::U16;
  int components = 1;
  int bitsAllocated = 0;
  int bitsStored = 0;
  bool isSigned = false;
  double slope = 1.0;
  double intercept = 0.0;
  std::string photometric;
};

// Parses the header; throws InputError(path, ...) for an unreadable or unsupported file.
SliceFile readSliceHeader(const std::string& path);

// All slices must share one pixel format, or they cannot be one volume.
void checkPixelFormat(const std::vector<SliceFile>& files, const std::string& where);

// Decodes the file into slice k of `v` (stored values, or rescaled ones when `applyRescale`),
// checking values against `bitsStored` (0: no check); frees the decoded image afterwards.
// Reader warnings are appended to `warnings`, prefixed with the file name.
OutOfRange readSlicePixels(SliceFile& f, Volume& v, int k, int bitsStored, bool applyRescale,
                           std::vector<std::string>& warnings);

}  // namespace easel::dicom
