#pragma once
// MetaImage (.mha/.mhd) header fields, parsed without VTK: vtkMetaImageReader 9.1 reads origin
// and spacing but drops TransformMatrix, so rotated images would land axis-aligned; and it
// fails on compressed LOCAL data without CompressedDataSize (printing "Uncompress failed" and
// returning garbage), so Easel inflates compressed data itself.
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

namespace easel::io {

struct MetaImageHeader {
  std::array<long long, 3> dims{1, 1, 1};
  int components = 1;
  std::string elementType;  // "MET_SHORT" etc.
  int bytesPerValue = 0;
  bool compressed = false;
  bool bigEndian = false;         // BinaryDataByteOrderMSB / ElementByteOrderMSB
  long long compressedSize = -1;  // CompressedDataSize, or -1 when absent
  glm::dmat4 voxelToWorld{1.0};   // ITK physical space, which is LPS
  std::string anatomicalOrientation;
  std::vector<std::string> warnings;
  std::filesystem::path dataFile;  // absolute; empty for LOCAL (data follows the header)
  std::size_t dataOffset = 0;      // LOCAL: first byte after the header
  long long headerSize = 0;        // HeaderSize of a detached file; -1 means "data at the end"
};

// `text` is the start of the file. Throws InputError naming `file` for malformed or unsupported
// headers.
MetaImageHeader parseMetaImageHeader(const std::string& text, const std::filesystem::path& file);

// The ITK-style orientation code of a direction matrix ("RAI" for identity in LPS).
std::string itkOrientationCode(const glm::dmat4& voxelToWorld);

}  // namespace easel::io
