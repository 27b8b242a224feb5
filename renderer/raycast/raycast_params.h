#pragma once
// The std140 block shaders/raycast/params.glsl declares, defined once here.
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace easel {

struct alignas(16) RaycastParams {
  glm::mat4 worldToIndex;
  glm::mat4 gradientToWorld;
  glm::vec4 eye;
  glm::vec4 camRight;
  glm::vec4 camUp;
  glm::vec4 camForward;
  glm::vec4 background;
  glm::vec4 tfRange;
  glm::vec4 tfRangeY;
  glm::vec4 preRange;
  glm::vec4 valueMap;
  glm::vec4 march;
  glm::vec4 shadingCoeffs;
  glm::ivec4 dims;
  glm::ivec4 imageSize;
  glm::ivec4 skipDims;
  glm::ivec4 tfInfo;
  glm::vec4 nmdMap;
  glm::ivec4 nmdDims;
  glm::vec4 conditionSpan;
  glm::vec4 boundaryKernel;
  glm::vec4 boundaryBands;
  glm::mat4 shiftMap;
  glm::vec4 shiftParams;
  glm::mat4 roiMap;
  glm::vec4 roiParams;
  glm::vec4 clipBoxMin;
  glm::vec4 clipBoxMax;
  glm::vec4 clipPlanes[4];  // kMaxClipPlanes
};
// 4 mat4 + 23 vec4 + 5 ivec4, all 16-byte aligned: any change here must change params.glsl.
static_assert(sizeof(RaycastParams) == 4 * 64 + 28 * 16, "std140 layout of RaycastParams");

}  // namespace easel
