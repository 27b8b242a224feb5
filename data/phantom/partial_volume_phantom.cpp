#include "data/phantom/partial_volume_phantom.h"

#include <cmath>

namespace easel {

namespace {
// Fraction of a unit step at `edge` seen at x through a Gaussian of sigma; sigma 0 is the step
// itself (x exactly on the edge counts as past it, matching material()).
double stepFraction(double x, double edge, double sigma) {
  if (sigma == 0.0) return x >= edge ? 1.0 : 0.0;
  return 0.5 * std::erfc(-(x - edge) / (sigma * M_SQRT2));
}
}  // namespace

PartialVolumePhantom::PartialVolumePhantom(const PhantomOptions& options)
    : PhantomTruth(options), x1_(-halfExtent().x / 3.0), x2_(halfExtent().x / 3.0) {}

Material PartialVolumePhantom::material(glm::dvec3 p) const {
  if (p.x < x1_) return Material::Air;
  if (p.x < x2_) return Material::SoftTissue;
  return Material::Bone;
}

double PartialVolumePhantom::hu(glm::dvec3 p) const {
  const double s = options().psfSigma;
  return kAirHU + (kSoftTissueHU - kAirHU) * stepFraction(p.x, x1_, s) +
         (kBoneHU - kSoftTissueHU) * stepFraction(p.x, x2_, s);
}

}  // namespace easel
