#pragma once
// Small CT series written with vtk-dicom's own writer (vtkDICOMWriter + vtkDICOMCTGenerator),
// so that the loader is tested against geometry that an independent implementation produced.
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace easel::test {

struct SyntheticSeries {
  int nx = 32, ny = 24, nz = 8;
  glm::dvec3 spacing{0.8, 0.6, 2.5};  // between columns, between rows, between slices (mm)
  // vtk-dicom's patient matrix: VTK data coordinates (index * spacing) -> LPS mm. Its third
  // column may be sheared (gantry tilt); the first two must be orthonormal.
  glm::dmat4 patientMatrix{1.0};
  bool fileNativeRows = true;  // false: the writer's default bottom-up memory rows
  int firstSlice = 0;          // writes slices firstSlice .. firstSlice+nz-1 of the grid
  double slope = 1.0;
  double intercept = -1024.0;
  int valueOffset = 0;  // added to every stored value (series that differ in their voxels)
  std::string filePrefix = "IM";
  std::string description = "synthetic";
  // Empty: the writer generates new UIDs. Set both to write parts of one series in two calls.
  std::string studyUid, seriesUid;
  double kvp = 0.0;                 // KVP (0018,0060); 0: not written
  std::string frameOfReferenceUid;  // empty: the writer generates one
};

// Stored value of voxel (i,j,k): unique per voxel (and, through valueOffset, per series), so a
// loaded voxel tells where it came from.
int syntheticValue(const SyntheticSeries& s, int i, int j, int k);
// Inverts syntheticValue: {i, j, k}.
glm::ivec3 syntheticIndex(const SyntheticSeries& s, int value);
// Where vtk-dicom places voxel (i,j,k) of the written grid, in LPS mm.
glm::dvec3 syntheticWorld(const SyntheticSeries& s, glm::dvec3 ijk);

// Writes the series into `dir` (created if needed); returns the files written.
std::vector<std::filesystem::path> writeSynthetic(const std::filesystem::path& dir,
                                                  const SyntheticSeries& s);

// A fresh empty directory under the temp dir, named after the running test.
std::filesystem::path freshTempDir(const std::string& tag);

}  // namespace easel::test
