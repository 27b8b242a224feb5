#pragma once
// Air | soft tissue | bone slabs along x, blurred by an isotropic Gaussian PSF of sigma mm.
// The slab boundaries sit at x = -hx/3 and x = +hx/3 (hx: half the box along x), so every slab
// spans a third of the box. Blurring a step by a Gaussian gives an erf ramp, so the analytic
// value is  air + (soft - air) Phi((x - x1)/sigma) + (bone - soft) Phi((x - x2)/sigma),
// Phi(u) = (1 + erf(u / sqrt 2)) / 2; material() reports the unblurred slab.
#include "data/phantom/phantom.h"

namespace easel {

class PartialVolumePhantom : public PhantomTruth {
 public:
  static constexpr double kAirHU = -1000.0;
  static constexpr double kSoftTissueHU = 40.0;
  static constexpr double kBoneHU = 1000.0;

  explicit PartialVolumePhantom(const PhantomOptions& options);

  std::string name() const override { return "partial-volume"; }
  Material material(glm::dvec3 p) const override;
  double hu(glm::dvec3 p) const override;

  double airSoftBoundary() const { return x1_; }   // mm
  double softBoneBoundary() const { return x2_; }  // mm

 private:
  double x1_, x2_;
};

}  // namespace easel
