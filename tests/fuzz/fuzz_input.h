#pragma once
// What every fuzz target shares. The contract under test: a parser either accepts its input or
// throws easel::Error (the clear-message error every boundary throws). Anything else — a crash,
// a sanitizer report, another exception escaping — is a bug, and libFuzzer reports it (an
// exception that escapes LLVMFuzzerTestOneInput ends the process through std::terminate).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "data/error.h"
#include "data/volume.h"

namespace easel::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A property that must hold for every input: reported like a crash.
inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

// A volume that loaded must be what it says: positive dimensions and exactly the bytes its
// dimensions, type and channels need.
inline void requireConsistentVolume(const Volume& v) {
  for (int d : v.dims()) require(d > 0, "positive dimensions");
  require(v.byteSize() == v.voxelCount() * std::size_t(v.components()) * voxelTypeSize(v.type()),
          "the voxel buffer matches the dimensions");
}

// A scratch file of this process for the file-based readers, with the given extension.
inline std::filesystem::path scratchFile(const std::string& extension) {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("easel-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir / ("input" + extension);
}

inline std::filesystem::path writeScratch(const std::uint8_t* data, std::size_t size,
                                          const std::string& extension) {
  const std::filesystem::path p = scratchFile(extension);
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return p;
}

}  // namespace easel::fuzz
