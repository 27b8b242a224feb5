#include "fusion/abuffer/resolve_shader_key.h"


namespace easel {

std::map<std::string, std::string> ResolveShaderKey::defines() const {
  std::map<std::string, std::string> d;
  d["ABUFFER_GROUP"] = std::to_string(kResolveGroup);
  d["ARRAY_SIZE"] = std::to_string(arraySize);
  if (peel) d["PEEL"] = "1";
  d["FUSION_VOLUMES"] = std::to_string(volumes);
  if (volumes == 0) return d;
  d["FUSION_BOX_TEST"] = "1";
  switch (kernel) {
    case Kernel::Nearest:
      d["KERNEL_NEAREST"] = "1";
      break;
    case Kernel::Trilinear:
      d["KERNEL_TRILINEAR"] = "1";
      break;
    case Kernel::TricubicBSpline:
      d["KERNEL_TRICUBIC"] = "1";
      break;
  }
  if (shading) d["SHADING"] = "1";
  if (opacityPerSample) d["OPACITY_PER_SAMPLE"] = "1";
  clip.addDefines(d);
  return d;
}

std::string ResolveShaderKey::name() const {
  std::string n = std::string("abuffer-") + (peel ? "peel" : "a") + std::to_string(arraySize);
  if (volumes == 0) return n;
  n += "-" + std::to_string(volumes) + "v-" + kernelName(kernel);
  if (shading) n += "-shaded";
  if (opacityPerSample) n += "-per-sample";
  n += clip.name();
  return n;
}

}  // namespace easel
