#pragma once
// What one A-buffer resolve program is compiled for (shaders/abuffer/resolve.comp.glsl): the
// bucket's array size and whether it peels, and what the scene's volumes need. A frame compiles
// one program per non-empty bucket, and only the volume code its scene has.
#include <map>
#include <string>
#include <tuple>

#include "data/scene/scene.h"
#include "renderer/raycast/clip_params.h"

namespace easel {

// Invocations per work group of the resolve (a 1D dispatch over a bucket's pixel list).
inline constexpr int kResolveGroup = 64;

struct ResolveShaderKey {
  int arraySize = 64;
  bool peel = false;
  int volumes = 0;  // 0: meshes only, no volume code
  Kernel kernel = Kernel::Trilinear;
  bool shading = false;
  bool opacityPerSample = false;
  ClipKey clip;  // clipping of the volumes (data/scene/clipping.h): box, plane count

  std::map<std::string, std::string> defines() const;
  std::string name() const;  // "abuffer-a16", "abuffer-peel8-2v-trilinear-shaded"
  auto tie() const {
    return std::tie(arraySize, peel, volumes, kernel, shading, opacityPerSample, clip);
  }
};

inline bool operator<(const ResolveShaderKey& a, const ResolveShaderKey& b) {
  return a.tie() < b.tie();
}

}  // namespace easel
