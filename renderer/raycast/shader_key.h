#pragma once
// What one raycast frame needs, and nothing more: each bit becomes a #define, and programs are
// compiled and cached per key, so a scene only ever compiles the variants it uses.
#include <map>
#include <string>
#include <tuple>

#include "data/scene/scene.h"

namespace easel {

struct ShaderKey {
  Kernel kernel = Kernel::Trilinear;
  bool shading = false;
  bool emptySpaceSkipping = false;
  bool opacityPerSample = false;

  std::map<std::string, std::string> defines() const;
  std::string name() const;  // "raycast-trilinear-shaded-skip"
  friend bool operator<(const ShaderKey& a, const ShaderKey& b) {
    return std::tie(a.kernel, a.shading, a.emptySpaceSkipping, a.opacityPerSample) <
           std::tie(b.kernel, b.shading, b.emptySpaceSkipping, b.opacityPerSample);
  }
  friend bool operator==(const ShaderKey& a, const ShaderKey& b) = default;
};

ShaderKey shaderKeyFor(const RenderSettings& settings);

}  // namespace easel
