#include "data/scene/reconstruction.h"

#include <cmath>

#include "data/enum_names.h"
#include "data/error.h"

namespace easel {

const char* reconstructionName(Reconstruction r) {
  return r == Reconstruction::Standard ? "standard" : "boundary-aware";
}

std::optional<Reconstruction> reconstructionFromName(const std::string& name) {
  return enumFromName(name, {Reconstruction::Standard, Reconstruction::BoundaryAware},
                      reconstructionName);
}

const char* wideKernelName(WideKernel k) { return k == WideKernel::Gaussian ? "gaussian" : "tent"; }

std::optional<WideKernel> wideKernelFromName(const std::string& name) {
  return enumFromName(name, {WideKernel::Gaussian, WideKernel::Tent}, wideKernelName);
}

std::string BoundaryAwareSettings::problem() const {
  auto text = [](double v) { return std::to_string(v); };
  if (!(sigma > 0.0 && sigma <= 4.0))
    return "boundary-aware sigma " + text(sigma) +
           " must lie in (0, 4] voxels (the wide kernel spans 4 voxels)";
  if (footprint != 3 && footprint != 4)
    return "boundary-aware footprint " + std::to_string(footprint) + " must be 3 or 4 voxels";
  if (!(solidLow >= 0.0 && solidLow < solidHigh && solidHigh <= 1.0))
    return "boundary-aware solid support band [" + text(solidLow) + ", " + text(solidHigh) +
           "] must be increasing inside [0, 1]";
  if (!(validityLow >= kMinValidityLow && validityLow < validityHigh && validityHigh <= 1.0))
    return "boundary-aware validity band [" + text(validityLow) + ", " + text(validityHigh) +
           "] must be increasing inside [" + text(kMinValidityLow) +
           ", 1]: below that a feature would be drawn from partial volume of other materials";
  return {};
}

void BoundaryAwareSettings::validate(const std::string& where) const {
  if (const std::string p = problem(); !p.empty()) throw Error(where + ": " + p);
}

}  // namespace easel
