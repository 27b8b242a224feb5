#include "fusion/render/fused_shader_key.h"

#include <algorithm>

#include "data/error.h"

namespace easel {

std::map<std::string, std::string> FusedShaderKey::defines() const {
  std::map<std::string, std::string> d;
  d["FUSION_VOLUMES"] = std::to_string(volumes);
  d["FUSION_COMBOS"] = std::to_string(combos.size());
  for (std::size_t i = 0; i < combos.size(); ++i)
    d["FUSION_COMBO_" + std::to_string(i)] = std::to_string(combos[i]) + "u";
  if (generic) d["FUSION_GENERIC"] = "1";
  if (bruteForce) d["FUSION_BRUTE_FORCE"] = "1";
  switch (kernel) {
    case Kernel::Nearest: d["KERNEL_NEAREST"] = "1"; break;
    case Kernel::Trilinear: d["KERNEL_TRILINEAR"] = "1"; break;
    case Kernel::TricubicBSpline: d["KERNEL_TRICUBIC"] = "1"; break;
  }
  if (shading) d["SHADING"] = "1";
  if (opacityPerSample) d["OPACITY_PER_SAMPLE"] = "1";
  if (meshes) d["MESH_DEPTH"] = "1";
  clip.addDefines(d);
  return d;
}

std::string FusedShaderKey::name() const {
  std::string n = std::string("fused-") + kernelName(kernel) + "-" + std::to_string(volumes) + "v";
  if (bruteForce) n += "-brute-force";
  if (!combos.empty()) {
    n += "-m";
    for (std::size_t i = 0; i < combos.size(); ++i)
      n += (i ? "." : "") + std::to_string(combos[i]);
  }
  if (generic) n += "-generic";
  if (shading) n += "-shaded";
  if (opacityPerSample) n += "-persample";
  if (meshes) n += "-meshes";
  n += clip.name();
  return n;
}

FusedShaderKey fusedShaderKey(const RenderSettings& s, int volumes, bool meshes,
                              const std::vector<std::uint32_t>& regionMasks,
                              const std::vector<double>& regionShares, int maxSpecialised,
                              std::map<std::uint32_t, std::uint32_t>* caseOf) {
  if (regionShares.size() != regionMasks.size())
    throw Error("fusedShaderKey: " + std::to_string(regionMasks.size()) + " masks but " +
                std::to_string(regionShares.size()) + " shares");
  maxSpecialised = std::clamp(maxSpecialised, 0, kMaxSpecialisedCombos);
  FusedShaderKey k;
  k.volumes = volumes;
  k.kernel = s.kernel;
  k.shading = s.shading;
  k.opacityPerSample = s.opacityCorrection == OpacityCorrection::PerSample;
  k.meshes = meshes;
  k.clip = ClipKey::of(s.clipping);
  std::map<std::uint32_t, double> share;
  for (std::size_t i = 0; i < regionMasks.size(); ++i) share[regionMasks[i]] += regionShares[i];
  std::vector<std::pair<double, std::uint32_t>> order;
  for (const auto& [mask, w] : share) order.push_back({-w, mask});
  std::sort(order.begin(), order.end());  // largest share first, then by mask: deterministic
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::uint32_t mask = order[i].second;
    if (int(i) < maxSpecialised) k.combos.push_back(mask);
    else k.generic = true;
    if (caseOf) (*caseOf)[mask] = std::uint32_t(i);
  }
  return k;
}

}  // namespace easel
