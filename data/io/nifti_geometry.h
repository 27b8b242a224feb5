#pragma once
// The NIfTI-1/2 voxel-index -> RAS transform from header fields, as the NIfTI-1 standard defines
// it (method 3 sform if sform_code > 0, else method 2 qform, else method 1 pixdim scaling).
// Pure arithmetic, tested against hand-made headers independently of VTK's reader.
#include <filesystem>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

namespace easel::io {

struct NiftiOrientationFields {
  int qformCode = 0;
  int sformCode = 0;
  double quatern[3] = {0, 0, 0};  // b, c, d
  double qoffset[3] = {0, 0, 0};
  double pixdim[4] = {1, 1, 1, 1};  // pixdim[0] is qfac
  double srow[3][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
};

struct NiftiFrame {
  glm::dmat4 indexToRas{1.0};  // file voxel index (i,j,k,1) -> RAS mm
  std::string note;            // "RAS (NIfTI sform), converted to LPS" etc.
  std::vector<std::string> warnings;
};

// Throws InputError naming `path` for zero/negative/non-finite spacing or a degenerate matrix.
NiftiFrame niftiIndexToRas(const NiftiOrientationFields& f, const std::filesystem::path& path);

// The qform rotation and scaling alone (method 2), exposed for tests.
glm::dmat4 niftiQform(const NiftiOrientationFields& f);

}  // namespace easel::io
