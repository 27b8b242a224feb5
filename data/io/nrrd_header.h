#pragma once
// The NRRD header fields Easel needs, parsed without VTK: vtkNrrdReader 9.1 keeps only spacing
// and origin, ignores the space (so RAS/LAS files land mirrored), guesses that a first axis of
// 9 samples or fewer holds vector components, and misreads ascii data. Easel takes the layout
// and geometry from this parse and uses VTK only to decode the voxel bytes.
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

namespace easel::io {

struct NrrdHeader {
  std::string type;           // canonical NRRD type: "int8" "uint8" "int16" ... "float" "double"
  int bytesPerValue = 0;
  std::string encoding;       // "raw", "gzip", "ascii", "hex", "bzip2"
  bool bigEndian = false;
  int components = 1;         // size of a leading non-spatial axis, else 1
  std::array<long long, 3> dims{1, 1, 1};
  glm::dmat4 voxelToWorld{1.0};  // in LPS millimetres
  std::string frameNote = "LPS";
  std::vector<std::string> warnings;
  std::filesystem::path dataFile;  // detached data (absolute); empty when attached
  std::size_t dataOffset = 0;      // start of attached data in the header file
};

// `text` is the start of the file (at least the whole header). `file` is used for messages and to
// resolve a detached "data file". Throws InputError naming `file` for anything malformed or
// unsupported.
NrrdHeader parseNrrdHeader(const std::string& text, const std::filesystem::path& file);

}  // namespace easel::io
