#pragma once
// A volume as 3D textures (LINEAR, CLAMP_TO_EDGE) and the map from texels back to physical
// values: value = texel * valueMap.x + valueMap.y (channel 0), texel * valueMap.z + valueMap.w
// (channel 1). A one-channel volume is one R texture. A two-channel volume is one RG texture
// (ChannelLayout::Packed) or two R textures, `texture` holding channel 0 and `second` channel 1
// (Separate). Volumes of more channels go up as their first channel: frames pick the channels
// they draw before they get here (data/channels.h).
#include <glm/vec4.hpp>

#include "data/scene/scene.h"
#include "data/volume.h"
#include "renderer/gl/objects.h"

namespace easel {

struct VolumeTexture {
  gl::Texture texture;
  gl::Texture second;  // Separate layout only
  glm::vec4 valueMap{1.0f, 0.0f, 1.0f, 0.0f};
};

// Throws easel::LimitError when the volume exceeds GL_MAX_3D_TEXTURE_SIZE or the GPU budget.
VolumeTexture uploadVolumeTexture(const Volume& volume,
                                  ChannelLayout layout = ChannelLayout::Packed);

}  // namespace easel
