#pragma once
// Slice geometry of a DICOM series, decided from the per-file headers alone (no VTK here): the
// order of the slices along the slice normal, the voxel-to-LPS matrix, and the refusals of
// stacks that would render distorted (gaps, duplicates, uneven spacing, mixed orientations).
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace easel::dicom {

// What the geometry check needs from one file's header.
struct SliceHeader {
  std::string path;
  std::string sopInstanceUid;
  std::optional<glm::dvec3> position;  // ImagePositionPatient: centre of the first pixel
  std::optional<glm::dvec3> rowDir;    // ImageOrientationPatient[0..2]: along a row
  std::optional<glm::dvec3> colDir;    // ImageOrientationPatient[3..5]: down a column
  std::optional<double> rowSpacing;    // PixelSpacing[0]: between rows
  std::optional<double> colSpacing;    // PixelSpacing[1]: between columns
  std::optional<double> sliceThickness;
  std::optional<double> spacingBetweenSlices;
  int rows = 0;
  int columns = 0;
};

struct SliceStack {
  std::vector<int> order;  // indices into the headers, first slice (k = 0) first
  glm::dmat4 voxelToWorld{1.0};
  std::vector<std::string> warnings;
};

// Relative tolerance on slice spacing: successive steps differing by more are refused.
inline constexpr double kSpacingTolerance = 0.01;

// Orders and validates the slices of one series. `where` names the series in messages (the
// directory). Exact duplicates (same SOPInstanceUID at the same position) are dropped with a
// warning; anything else that does not form one regular grid throws InputError(where, ...).
SliceStack arrangeSlices(const std::vector<SliceHeader>& slices, const std::string& where);

}  // namespace easel::dicom
