#pragma once
// Helpers for the reader tests: a self-removing temp folder, byte-level file writers (NIfTI-1,
// gzip/zlib streams) and checks that a loaded volume puts each file voxel where the file says.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

#include "data/volume.h"

namespace easel::test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

void writeBytes(const std::filesystem::path& path, const std::string& bytes);
// Writes `text` to dir/name and expects loadVolume to refuse it with an InputError naming that
// path and containing `part`.
void expectLoadRefused(const TempDir& dir, const std::string& name, const std::string& text,
                       const std::string& part);
std::string readBytes(const std::filesystem::path& path);
void truncateFile(const std::filesystem::path& path, std::uintmax_t size);
std::string gzipBytes(const std::string& raw);  // gzip container (NIfTI .gz, NRRD gzip)
std::string zlibBytes(const std::string& raw);  // zlib container (MetaImage CompressedData)

template <class T>
std::string asBytes(const std::vector<T>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// Value of file voxel (i,j,k): its linear index in the file, unique and exact in float32/int16.
inline double voxelCode(const std::array<int, 3>& dims, int i, int j, int k) {
  return double(i + dims[0] * (j + dims[1] * k));
}
template <class T>
std::vector<T> codedVoxels(const std::array<int, 3>& dims) {
  const std::size_t count = std::size_t(dims[0]) * dims[1] * dims[2];
  std::vector<T> v(count);
  for (std::size_t n = 0; n < v.size(); ++n) v[n] = T(n);
  return v;
}

// Every voxel of `v` must hold a code of `fileDims`; the voxel with code of file index (i,j,k)
// must sit at fileIndexToWorld * (i,j,k) within `tol` mm.
::testing::AssertionResult voxelsAtFileWorld(const Volume& v, const std::array<int, 3>& fileDims,
                                             const glm::dmat4& fileIndexToWorld, double tol = 1e-9);
::testing::AssertionResult matricesNear(const glm::dmat4& actual, const glm::dmat4& expected,
                                        double tol);

glm::dmat4 affine(const glm::dmat3& linear, const glm::dvec3& translation);

// A NIfTI-1 single file written byte by byte from the standard's field offsets.
struct NiftiSpec {
  std::array<int, 3> dims{4, 5, 6};
  short datatype = 16;  // NIFTI_TYPE_FLOAT32
  short bitpix = 32;
  float pixdim[4] = {1, 1, 1, 1};  // pixdim[0] = qfac
  short qformCode = 0;
  short sformCode = 0;
  float quatern[3] = {0, 0, 0};
  float qoffset[3] = {0, 0, 0};
  float srow[3][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
  float sclSlope = 0.0f;
  float sclInter = 0.0f;
  short dim0 = 3;
  short dim4 = 1;
  std::string voxels;  // raw little-endian voxel bytes
};
std::string niftiBytes(const NiftiSpec& spec);

}  // namespace easel::test
