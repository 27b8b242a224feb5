#pragma once
// What one fused frame's shader needs: the volume count, the occupancy combinations its BSP
// regions contain (one specialised case each), kernel, shading, meshes. Programs are compiled
// and cached per key, so a scene compiles only the variants its regions use.
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "data/scene/scene.h"
#include "renderer/raycast/clip_params.h"

namespace easel {

// Cases the shader can specialise; combinations beyond the limit share one case with a runtime
// mask. A GPU branches over the uniform switch for free, so every combination present gets its
// case. Software rasterisers (llvmpipe) run every case of a switch with a lane mask, one loop
// iteration each, at every region a pixel visits: there few cases pay best (measured on the
// stroke and phantom scenes at 128^2: 4 cases 0.83-0.86x / 1.8-4.5x of brute force, 16 cases
// 0.67-0.93x / 1.8-2.2x), so FusedRaycaster specialises kSoftwareSpecialisedCombos there.
inline constexpr int kMaxSpecialisedCombos = 16;
inline constexpr int kSoftwareSpecialisedCombos = 4;

struct FusedShaderKey {
  int volumes = 1;
  std::vector<std::uint32_t> combos;  // volume masks, in case order (at most kMaxSpecialised...)
  bool generic = false;               // regions with masks beyond `combos` exist
  bool bruteForce = false;            // the baseline: every box tested at every sample
  Kernel kernel = Kernel::Trilinear;
  bool shading = false;
  bool opacityPerSample = false;
  bool meshes = false;
  ClipKey clip;  // clipping (data/scene/clipping.h): a crop box, this many planes

  std::map<std::string, std::string> defines() const;
  std::string name() const;  // "fused-trilinear-3v-m1.3.2-shaded"
  auto tie() const {
    return std::tie(volumes, combos, generic, bruteForce, kernel, shading, opacityPerSample,
                    meshes, clip);
  }
};

inline bool operator<(const FusedShaderKey& a, const FusedShaderKey& b) { return a.tie() < b.tie(); }
inline bool operator==(const FusedShaderKey& a, const FusedShaderKey& b) {
  return a.tie() == b.tie();
}

// The key for these regions (each region's volume mask and its share of the work, e.g. its
// cell's volume; any order, masks may repeat): the distinct masks with the largest total share
// first become the specialised cases, up to `maxSpecialised` (at most kMaxSpecialisedCombos).
// `caseOf` receives each distinct mask's case index (maxSpecialised and up: the generic case).
FusedShaderKey fusedShaderKey(const RenderSettings& settings, int volumes, bool meshes,
                              const std::vector<std::uint32_t>& regionMasks,
                              const std::vector<double>& regionShares,
                              int maxSpecialised = kMaxSpecialisedCombos,
                              std::map<std::uint32_t, std::uint32_t>* caseOf = nullptr);

}  // namespace easel
