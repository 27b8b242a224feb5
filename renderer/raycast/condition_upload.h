#pragma once
// Spatial conditions on the GPU (shaders/classify/conditions.glsl): the NMD texture, the rules
// flattened by tf/condition_program.h and each widget's rule. Uploaded only when they change;
// freed when a frame has no conditions.
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "classify/nmd.h"
#include "renderer/gl/objects.h"
#include "renderer/raycast/raycast_params.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/render_job.h"
#include "tf/condition_program.h"
#include "tf/condition_tables.h"

namespace easel {

// 8-bit texels (1, 2 or 4 channels) as a NEAREST 3D texture, fetched by texelFetch; `what`
// names it in the texture's label and in errors.
gl::Texture byteTexture3D(const std::array<int, 3>& dims, int channels,
                          const std::vector<std::uint8_t>& texels, const std::string& what);
// An NMD (or a boundary-aware support volume) as such a texture.
gl::Texture nmdTexture(const NmdVolume& nmd, const std::string& what);
// The NMD grid's mapping in the parameters (nmdMap.xy, nmdDims), as shaders/classify/nmd.glsl
// reads it.
void setNmdGrid(const NmdGrid& grid, RaycastParams& params);

// What a conditioned frame derives from its function, once per frame: the flattened rules and,
// when the key samples them, the group tables. The occupancy and both uploads read them.
struct FrameConditions {
  ConditionProgram program;
  ConditionTables tables;
  static FrameConditions of(const RenderJob& job, const ShaderKey& key);
};

class ConditionUpload {
 public:
  // Uploads what `key` needs and fills params.nmdMap / nmdDims / conditionSpan.
  void prepare(const RenderJob& job, const ShaderKey& key, const FrameConditions& conditions,
               RaycastParams& params);
  void bind(const ShaderKey& key) const;

 private:
  std::shared_ptr<const NmdVolume> nmd_;  // what the texture holds
  gl::Texture texture_;
  gl::Buffer terms_, spans_, widgetRules_;
  std::vector<glm::vec4> termContents_;
  std::vector<glm::ivec2> spanContents_;
  std::vector<int> widgetRuleContents_;
};

}  // namespace easel
