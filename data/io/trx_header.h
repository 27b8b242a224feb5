#pragma once
// header.json of a TRX file: the counts the binary entries are checked against.
#include <array>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <string>

namespace easel::io {

// Largest NB_VERTICES (and NB_STREAMLINES) accepted: Mesh indexes vertices with uint32.
inline constexpr std::int64_t kMaxTrxCount = std::int64_t{1} << 31;

struct TrxHeader {
  std::array<int, 3> dimensions{0, 0, 0};  // DIMENSIONS of the reference grid
  glm::dmat4 voxelToRasmm{1.0};            // VOXEL_TO_RASMM (rows in the file)
  std::int64_t vertices = 0;               // NB_VERTICES
  std::int64_t streamlines = 0;            // NB_STREAMLINES
};

// Parses the text of header.json. Every key above is required: DIMENSIONS three integers in
// [1, 2^31), VOXEL_TO_RASMM four rows of four finite numbers, the counts integers in
// [0, kMaxTrxCount]. Other keys are ignored. Throws InputError(trxPath, "header.json:LINE: ...").
TrxHeader parseTrxHeader(const std::string& text, const std::string& trxPath);

}  // namespace easel::io
