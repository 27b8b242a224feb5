// The sinus phantom: shells at the stated radii, hard edges at psfSigma 0, and the closed-form
// blur against an independent quadrature of the same convolution.
#include "data/phantom/sinus_phantom.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "data/error.h"

namespace easel {
namespace {

using S = SinusPhantom;

PhantomOptions box(double sigma, std::array<int, 3> dims = {100, 120, 140}) {
  PhantomOptions o;
  o.dims = dims;
  o.spacing = {1.0, 1.0, 1.0};
  o.psfSigma = sigma;
  return o;
}

// The blurred indicator of a ball of radius R at (0, 0, r), computed without the closed form:
// slice the ball across the axis; the slice at height z is a disc of radius sqrt(R^2 - z^2),
// which a 2D Gaussian of sigma s holds with probability 1 - exp(-(R^2 - z^2) / (2 s^2)). So
//   B(r) = integral over |z| < R of phi_s(z - r) (1 - exp(-(R^2 - z^2) / (2 s^2))) dz.
// The integrand is smooth but, near z = R, bends within s^2 / R: composite Simpson over only
// where phi_s is not negligible (|z - r| < 12 s, the tails below 1e-31) with panels of s / 2000
// resolves that for R / s up to ~60, as used here.
double ballByQuadrature(double r, double radius, double s) {
  const double a = std::max(-radius, r - 12.0 * s), b = std::min(radius, r + 12.0 * s);
  if (b <= a) return 0.0;
  const int n = 48000;  // even
  const double h = (b - a) / n;
  auto f = [&](double z) {
    const double g = std::exp(-0.5 * (z - r) * (z - r) / (s * s)) / (s * std::sqrt(2.0 * M_PI));
    return g * -std::expm1(-(radius * radius - z * z) / (2.0 * s * s));
  };
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

double huByQuadrature(const S& p, double r) {
  const double s = p.options().psfSigma;
  return S::kAirHU + (S::kSoftTissueHU - S::kAirHU) * ballByQuadrature(r, p.r3(), s) +
         (S::kBoneHU - S::kSoftTissueHU) * ballByQuadrature(r, p.r2(), s) +
         (S::kAirHU - S::kBoneHU) * ballByQuadrature(r, p.r1(), s);
}

TEST(SinusPhantom, RadiiScaleWithTheSmallestHalfExtent) {
  const S p(box(1.0));  // half extents 50, 60, 70 mm
  EXPECT_DOUBLE_EQ(p.r1(), 15.0);
  EXPECT_DOUBLE_EQ(p.r2(), 27.5);
  EXPECT_DOUBLE_EQ(p.r3(), 40.0);
  EXPECT_EQ(p.name(), "sinus");
}

TEST(SinusPhantom, MaterialsAreTheUnblurredShells) {
  const S p(box(1.0));
  const glm::dvec3 dir = glm::normalize(glm::dvec3(1.0, -2.0, 0.5));
  auto at = [&](double r) { return p.material(r * dir); };
  EXPECT_EQ(at(0.0), Material::Air);
  EXPECT_EQ(at(14.999), Material::Air);
  EXPECT_EQ(at(15.0), Material::Bone);  // a radius belongs to the shell outside it
  EXPECT_EQ(at(27.499), Material::Bone);
  EXPECT_EQ(at(27.5), Material::SoftTissue);
  EXPECT_EQ(at(39.999), Material::SoftTissue);
  EXPECT_EQ(at(40.0), Material::Air);
  EXPECT_EQ(at(60.0), Material::Air);
}

TEST(SinusPhantom, ZeroSigmaGivesNominalValuesExactly) {
  const S p(box(0.0));
  for (double r : {0.0, 5.0, 14.9, 15.0, 20.0, 27.4, 27.5, 35.0, 39.9, 40.0, 55.0}) {
    const glm::dvec3 q(0.0, r, 0.0);
    EXPECT_EQ(p.hu(q), S::nominalHU(p.material(q))) << r;
  }
}

TEST(SinusPhantom, BlurredValuesAwayFromEdgesAreNominal) {
  const S p(box(1.0));
  // 6 sigma or more from every edge: the blur moves them by less than 1e-6 HU.
  for (double r : {0.0, 7.0, 21.0, 33.5, 48.0}) {
    const glm::dvec3 q(r, 0.0, 0.0);
    EXPECT_NEAR(p.hu(q), S::nominalHU(p.material(q)), 1e-5) << r;
  }
}

TEST(SinusPhantom, ClosedFormMatchesAQuadratureOfTheConvolution) {
  for (double sigma : {0.7, 2.0, 6.0}) {
    const S p(box(sigma));
    for (double r :
         {0.0, 0.5, 3.0, 14.0, 15.0, 16.0, 21.0, 27.0, 27.5, 28.3, 39.0, 40.0, 41.5, 46.0}) {
      // They agree to about 1e-10 HU here; 1e-7 leaves room for other libraries' erf and exp.
      EXPECT_NEAR(p.hu({0.0, 0.0, r}), huByQuadrature(p, r), 1e-7) << sigma << " " << r;
    }
  }
}

TEST(SinusPhantom, BlurredBallIsOneHalfOnTheSurfaceOfALargeBall) {
  // Far larger than sigma the surface is locally a plane: B -> 1/2, less the curvature term.
  const double b = S::blurredBall(1000.0, 1000.0, 1.0);
  EXPECT_NEAR(b, 0.5 - 1.0 / (1000.0 * std::sqrt(2.0 * M_PI)), 1e-9);
  EXPECT_EQ(S::blurredBall(3.0, 2.0, 0.0), 0.0);
  EXPECT_EQ(S::blurredBall(1.0, 2.0, 0.0), 1.0);
}

TEST(SinusPhantom, ValueIsContinuousAtTheCentre) {
  // The closed form divides by r: the centre uses the limit, and the points around the switch
  // (1e-6 sigma) and far past it must agree with it to second order in r.
  for (double sigma : {0.5, 3.0, 8.0}) {
    const S p(box(sigma));
    const double centre = p.hu({0.0, 0.0, 0.0});
    for (double f : {1e-9, 0.99e-6, 1.01e-6, 1e-5, 1e-3}) {
      const double r = f * sigma;
      EXPECT_NEAR(p.hu({r, 0.0, 0.0}), centre, 1e-6 + 1e3 * f * f) << sigma << " " << f;
    }
  }
}

TEST(SinusPhantom, VolumeIsTheRoundedValueAtVoxelCentres) {
  const S p(box(1.5, {24, 22, 20}));
  const Volume v = p.sample();
  const auto d = v.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        ASSERT_EQ(v.value(i, j, k), std::round(p.hu(p.voxelCentre(i, j, k))))
            << i << "," << j << "," << k;
  EXPECT_NE(v.source.find("sinus"), std::string::npos);
}

TEST(SinusPhantom, NominalHuCoversOnlyItsMaterials) {
  EXPECT_EQ(S::nominalHU(Material::Air), -1000.0);
  EXPECT_EQ(S::nominalHU(Material::SoftTissue), 40.0);
  EXPECT_EQ(S::nominalHU(Material::Bone), 1000.0);
  try {
    S::nominalHU(Material::Blood);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("blood"), std::string::npos) << e.what();
  }
}

TEST(SinusPhantom, IsKnownByName) {
  const auto truth = makePhantomTruth("sinus", box(1.0, {16, 16, 16}));
  EXPECT_EQ(truth->name(), "sinus");
  EXPECT_NE(dynamic_cast<const S*>(truth.get()), nullptr);
  try {
    makePhantomTruth("sinuses", box(1.0));
    FAIL() << "no error";
  } catch (const Error& e) {
    // The list of known phantoms names it.
    const std::string m = e.what();
    const auto known = m.find("(known: ");
    ASSERT_NE(known, std::string::npos) << m;
    EXPECT_NE(m.find("sinus", known), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace easel
