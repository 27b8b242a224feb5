#pragma once
// Air touching bone with no soft tissue between them, as sinus air does against the skull: the
// test scene for boundary-aware reconstruction. Under trilinear interpolation the value ramps
// from -1000 to 1000 HU across an air-bone edge and passes through soft-tissue values on the
// way, so a soft-tissue widget paints a false shell there although no soft tissue exists.
//
// Concentric spheres centred at the origin, radii in units of m (the smallest half extent):
// air core r < R1 = 0.3 m (the "sinus"), bone shell R1 <= r < R2 = 0.55 m, soft tissue shell
// R2 <= r < R3 = 0.8 m, air outside r >= R3. material() reports these unblurred shells.
//
// hu() is the noise-free picture blurred by an isotropic Gaussian PSF of sigma = psfSigma mm
// (0: hard edges), in closed form. The blurred indicator of a ball of radius R, at distance r
// from its centre, is
//   B(r; R, s) = Phi((R - r)/s) - Phi((-R - r)/s)
//                - s / (r sqrt(2 pi)) [exp(-(r - R)^2 / (2 s^2)) - exp(-(r + R)^2 / (2 s^2))],
// with the limit B(0) = erf(R / (s sqrt 2)) - sqrt(2 / pi) (R / s) exp(-R^2 / (2 s^2)), and the
// shells are differences of balls:
//   hu = air + (soft - air) B(R3) + (bone - soft) B(R2) + (air - bone) B(R1).
// The geometry is fixed; the seed only drives the noise.
#include "data/phantom/phantom.h"

namespace easel {

class SinusPhantom : public PhantomTruth {
 public:
  static constexpr double kAirHU = -1000.0;
  static constexpr double kSoftTissueHU = 40.0;
  static constexpr double kBoneHU = 1000.0;

  explicit SinusPhantom(const PhantomOptions& options);

  std::string name() const override { return "sinus"; }
  Material material(glm::dvec3 p) const override;
  double hu(glm::dvec3 p) const override;

  double r1() const { return r1_; }  // air core / bone, mm
  double r2() const { return r2_; }  // bone / soft tissue, mm
  double r3() const { return r3_; }  // soft tissue / outside air, mm

  // The unblurred HU of a material of this phantom (air, soft tissue, bone), e.g. as the true
  // value for renderer/reference/truth_render.h. Throws easel::Error for the others.
  static double nominalHU(Material m);

  // B(r; R, sigma) above: the fraction of a ball of radius R seen at distance r >= 0 from its
  // centre through a Gaussian PSF of sigma (0: the hard indicator r < R).
  static double blurredBall(double r, double radius, double sigma);

 private:
  double r1_, r2_, r3_;
};

}  // namespace easel
