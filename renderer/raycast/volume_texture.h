#pragma once
// A volume's first component as a 3D texture (LINEAR, CLAMP_TO_EDGE) and the map from texels
// back to physical values: value = texel * valueMap.x + valueMap.y.
#include <glm/vec2.hpp>

#include "data/volume.h"
#include "renderer/gl/objects.h"

namespace easel {

struct VolumeTexture {
  gl::Texture texture;
  glm::vec2 valueMap{1.0f, 0.0f};
};

// Throws easel::LimitError when the volume exceeds GL_MAX_3D_TEXTURE_SIZE or the GPU budget.
VolumeTexture uploadVolumeTexture(const Volume& volume);

}  // namespace easel
