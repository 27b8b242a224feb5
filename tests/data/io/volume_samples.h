#pragma once
// One small valid file of every volume format Easel reads (12x10x8 float voxels holding their
// own index), and where its header and its voxel bytes lie: the inputs of the truncation and
// byte-flip tests.
#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "tests/data/io/io_test_util.h"

namespace easel::test {

inline constexpr std::array<int, 3> kSampleDims{12, 10, 8};

struct SampleFiles {
  std::filesystem::path load;     // given to loadVolume
  std::filesystem::path header;   // holds the header
  std::filesystem::path payload;  // holds the voxel bytes (== header for one-file formats)
  // The voxel bytes in `payload` (compressed or text where the format says so); in a
  // one-file format everything outside [begin, end) is header.
  std::size_t payloadBegin = 0, payloadEnd = 0;
};

struct VolumeSample {
  std::string name;
  std::function<SampleFiles(const TempDir&)> write;
  // How the voxel bytes are stored: raw binary (a flipped byte changes one voxel), compressed
  // (the stream's checksum must catch a flip), or text (a flip changes a number or breaks it).
  enum class Payload { Raw, Compressed, Text } payload = Payload::Raw;
};

inline void PrintTo(const VolumeSample& s, std::ostream* os) { *os << s.name; }

std::vector<VolumeSample> volumeSamples();

// The sample NIfTI file's bytes (a float volume with an identity sform).
std::string sampleNiftiBytes();

// gtest parameter names from sample names ("nrrd gzip" -> "nrrd_gzip").
std::string sampleTestName(const std::string& name);

}  // namespace easel::test
