#include "renderer/raycast/shader_key.h"

namespace easel {

std::map<std::string, std::string> ShaderKey::defines() const {
  std::map<std::string, std::string> d;
  switch (kernel) {
    case Kernel::Nearest: d["KERNEL_NEAREST"] = "1"; break;
    case Kernel::Trilinear: d["KERNEL_TRILINEAR"] = "1"; break;
    case Kernel::TricubicBSpline: d["KERNEL_TRICUBIC"] = "1"; break;
  }
  if (shading) d["SHADING"] = "1";
  if (emptySpaceSkipping) d["EMPTY_SPACE_SKIPPING"] = "1";
  if (opacityPerSample) d["OPACITY_PER_SAMPLE"] = "1";
  return d;
}

std::string ShaderKey::name() const {
  std::string n = std::string("raycast-") + kernelName(kernel);
  if (shading) n += "-shaded";
  if (emptySpaceSkipping) n += "-skip";
  if (opacityPerSample) n += "-persample";
  return n;
}

ShaderKey shaderKeyFor(const RenderSettings& s) {
  return {s.kernel, s.shading, s.emptySpaceSkipping,
          s.opacityCorrection == OpacityCorrection::PerSample};
}

}  // namespace easel
