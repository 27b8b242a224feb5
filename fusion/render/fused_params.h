#pragma once
// The std140/std430 records shaders/fusion/params.glsl, volumes.glsl and regions.glsl declare,
// defined once here.
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace easel {

struct alignas(16) FusedParams {
  glm::vec4 eye;
  glm::vec4 camRight;
  glm::vec4 camUp;
  glm::vec4 camForward;
  glm::vec4 background;
  glm::vec4 march;          // dt, early termination, 0, orthographic
  glm::vec4 shadingCoeffs;
  glm::ivec4 imageSize;     // width, height, region count, volume count
  glm::ivec4 tiles;         // tile size (pixels), tiles across, tiles down
  glm::vec4 clipBoxMin;     // clipping: crop box corners, world mm
  glm::vec4 clipBoxMax;
  glm::vec4 clipPlanes[4];  // normal, dot(normal, point)
};
static_assert(sizeof(FusedParams) == 15 * 16, "std140 layout of FusedParams");

struct alignas(16) FusedVolumeRecord {
  glm::mat4 worldToIndex;
  glm::mat4 gradientToWorld;
  glm::ivec4 dims;
  glm::vec4 valueMap;
  glm::vec4 table;          // lo, (n - 1) / (hi - lo), n, row
  glm::vec4 sampling;       // weight, dt / opacity unit distance
};
static_assert(sizeof(FusedVolumeRecord) == 2 * 64 + 4 * 16, "std430 layout of FusedVolumeRecord");

struct FusedRegionRecord {
  std::uint32_t combo;
  std::uint32_t firstPlane;
  std::uint32_t planeCount;
  std::uint32_t mask;
};
static_assert(sizeof(FusedRegionRecord) == 16, "std430 layout of FusedRegion");

}  // namespace easel
