#pragma once
// Small TRX files written by the tests: the entries of a valid one, and writers of the zip
// (minizip's zip.h, stored or deflated) and directory forms.
#include <cstdint>
#include <filesystem>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace easel::test {

struct TrxFileEntry {
  std::string name;  // "header.json", "dps/weight.float32"; a name ending in '/' is a folder
  std::string bytes;
};

struct TrxSample {
  std::vector<glm::vec3> rasPositions;     // as written (RAS)
  std::vector<std::uint32_t> lineLengths;  // vertices per streamline
  std::vector<TrxFileEntry> entries;
};

enum class TrxPositions { Float16, Float32, Float64 };
enum class TrxOffsets { Uint32, Uint64 };

// Three streamlines of 4, 2 and 3 vertices (values exact in float16), with a dps folder and a
// group. `sentinel` appends NB_VERTICES to the offsets as newer writers do.
TrxSample sampleTrx(TrxPositions positions = TrxPositions::Float32,
                    TrxOffsets offsets = TrxOffsets::Uint32, bool sentinel = true);
std::string trxHeader(long long vertices, long long streamlines);

// Entry of that name (throws std::out_of_range if there is none).
TrxFileEntry& entryNamed(std::vector<TrxFileEntry>& entries, const std::string& name);
void removeEntry(std::vector<TrxFileEntry>& entries, const std::string& name);

void writeTrxZip(const std::filesystem::path& path, const std::vector<TrxFileEntry>& entries,
                 bool deflate);
void writeTrxDirectory(const std::filesystem::path& path, const std::vector<TrxFileEntry>& entries);

std::string floatBytes(const std::vector<float>& values);
std::uint16_t floatToHalf(float f);  // exact for values float16 represents

}  // namespace easel::test
