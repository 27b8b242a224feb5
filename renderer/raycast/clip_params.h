#pragma once
// The clipping uniforms of shaders/common/clip.glsl, shared by every parameter block that holds
// them (renderer/raycast/raycast_params.h, fusion/render/fused_params.h), and the defines that
// compile the clip code into a frame only when its scene clips.
#include <compare>
#include <map>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "data/scene/clipping.h"

namespace easel {

template <class Params>
void setClipParams(const Clipping& c, Params& p) {
  if (c.cropBox) {
    p.clipBoxMin = glm::vec4(glm::vec3(c.cropBox->min), 0.0f);
    p.clipBoxMax = glm::vec4(glm::vec3(c.cropBox->max), 0.0f);
  }
  for (std::size_t i = 0; i < c.planes.size() && i < std::size_t(kMaxClipPlanes); ++i) {
    // The offset in double: float rounding of the point would move the plane twice.
    const glm::dvec3 n = c.planes[i].normal;
    p.clipPlanes[i] = glm::vec4(glm::vec3(n), float(glm::dot(n, c.planes[i].point)));
  }
}

// What a program's clip code depends on: whether there is a crop box, and how many planes (the
// box and planes themselves are uniforms, so moving them compiles nothing). Part of every shader
// key whose frames clip (ShaderKey, FusedShaderKey, ResolveShaderKey).
struct ClipKey {
  bool box = false;
  int planes = 0;

  static ClipKey of(const Clipping& c) {
    return {c.cropBox.has_value(), int(c.planes.size())};
  }
  void addDefines(std::map<std::string, std::string>& d) const {
    if (!box && planes == 0) return;
    d["EASEL_CLIP"] = "1";
    if (box) d["EASEL_CLIP_BOX"] = "1";
    d["EASEL_CLIP_PLANES"] = std::to_string(planes);
  }
  std::string name() const {  // "-cropbox-clip2", "" without clipping
    std::string n;
    if (box) n += "-cropbox";
    if (planes > 0) n += "-clip" + std::to_string(planes);
    return n;
  }
  auto operator<=>(const ClipKey&) const = default;
};

}  // namespace easel
