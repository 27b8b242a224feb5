#include "data/phantom/sinus_phantom.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "data/error.h"

namespace easel {

namespace {
constexpr double kR1 = 0.30, kR2 = 0.55, kR3 = 0.80;  // in units of the smallest half extent
constexpr double kSqrt2Pi = 2.5066282746310002;       // sqrt(2 pi)
// Below this r / sigma, B(r) differs from B(0) by O((r / sigma)^2) < 1e-12 relative, and the
// 1/r factor would only add rounding.
constexpr double kCentreFraction = 1e-6;
}  // namespace

SinusPhantom::SinusPhantom(const PhantomOptions& options) : PhantomTruth(options) {
  const glm::dvec3 h = halfExtent();
  const double m = std::min({h.x, h.y, h.z});
  r1_ = kR1 * m;
  r2_ = kR2 * m;
  r3_ = kR3 * m;
}

Material SinusPhantom::material(glm::dvec3 p) const {
  const double r = glm::length(p);
  if (r < r1_) return Material::Air;
  if (r < r2_) return Material::Bone;
  if (r < r3_) return Material::SoftTissue;
  return Material::Air;
}

double SinusPhantom::blurredBall(double r, double radius, double sigma) {
  if (sigma == 0.0) return r < radius ? 1.0 : 0.0;
  const double u = radius / sigma;
  if (r < kCentreFraction * sigma)
    return std::erf(u / M_SQRT2) - 2.0 / kSqrt2Pi * u * std::exp(-0.5 * u * u);
  const double v = r / sigma;
  // Phi(u - v) - Phi(-u - v), written so that neither side cancels: with erf where the point is
  // inside the ball (both arguments straddle 0), with erfc tails where it is outside.
  const double inBall = r <= radius
                            ? 0.5 * (std::erf((u - v) / M_SQRT2) + std::erf((u + v) / M_SQRT2))
                            : 0.5 * (std::erfc((v - u) / M_SQRT2) - std::erfc((v + u) / M_SQRT2));
  // exp(-(v - u)^2 / 2) - exp(-(v + u)^2 / 2) = exp(-(v - u)^2 / 2) (1 - exp(-2 u v)): expm1
  // keeps it exact for small r, and no sinh overflows for large u v.
  const double shell = std::exp(-0.5 * (v - u) * (v - u)) * -std::expm1(-2.0 * u * v);
  return inBall - shell / (v * kSqrt2Pi);
}

double SinusPhantom::hu(glm::dvec3 p) const {
  const double r = glm::length(p);
  const double s = options().psfSigma;
  return kAirHU + (kSoftTissueHU - kAirHU) * blurredBall(r, r3_, s) +
         (kBoneHU - kSoftTissueHU) * blurredBall(r, r2_, s) +
         (kAirHU - kBoneHU) * blurredBall(r, r1_, s);
}

double SinusPhantom::nominalHU(Material m) {
  switch (m) {
    case Material::Air: return kAirHU;
    case Material::SoftTissue: return kSoftTissueHU;
    case Material::Bone: return kBoneHU;
    default: break;
  }
  throw Error(std::string("the sinus phantom has no ") + materialName(m) +
              "; its materials are air, soft tissue and bone");
}

}  // namespace easel
