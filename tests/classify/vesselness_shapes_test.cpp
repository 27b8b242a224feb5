// Vesselness on analytic shapes with known Hessians: a cylinder with a Gaussian cross-section
// (std s, amplitude A) has on its axis, after Gaussian smoothing with sigma and sigma^2
// normalisation, l1 = l2 = -A s^2 sigma^2 / (s^2 + sigma^2)^2 and l3 = 0. That is largest at
// sigma = s (A / 4), which is what makes the multi-scale maximum pick the vessel's width.
// Sheets (a Gaussian slab) and blobs (a Gaussian ball) of the same s, rotation, polarity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "classify/vesselness.h"

namespace easel {
namespace {

constexpr double kAmplitude = 100.0;

glm::dmat4 centredLattice(std::array<int, 3> dims, glm::dvec3 spacing) {
  glm::dmat4 m(1.0);
  for (int a = 0; a < 3; ++a) {
    m[a][a] = spacing[a];
    m[3][a] = -0.5 * (dims[a] - 1) * spacing[a];
  }
  return m;
}

// Odd dims, so the centre voxel sits at the world origin.
template <class F>
ScalarGrid sampled(std::array<int, 3> dims, glm::dvec3 spacing, const F& f) {
  ScalarGrid g = makeGrid(dims, centredLattice(dims, spacing));
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        g.at(i, j, k) = float(f(glm::dvec3(g.voxelToWorld * glm::dvec4(i, j, k, 1.0))));
  return g;
}

// A cylinder through the origin along `axis` (unit).
ScalarGrid cylinder(std::array<int, 3> dims, glm::dvec3 spacing, glm::dvec3 axis, double s,
                    double amplitude = kAmplitude) {
  return sampled(dims, spacing, [&](glm::dvec3 p) {
    const glm::dvec3 across = p - glm::dot(p, axis) * axis;
    return amplitude * std::exp(-glm::dot(across, across) / (2 * s * s));
  });
}

glm::dvec3 eigenvaluesAt(const HessianGrids& h, int i, int j, int k) {
  return symmetricEigenvalues(h.xx.at(i, j, k), h.yy.at(i, j, k), h.zz.at(i, j, k),
                              h.xy.at(i, j, k), h.xz.at(i, j, k), h.yz.at(i, j, k));
}

glm::ivec3 centre(const ScalarGrid& g) { return {g.dims[0] / 2, g.dims[1] / 2, g.dims[2] / 2}; }

double onAxisAnalytic(double s, double sigma) {
  return kAmplitude * s * s * sigma * sigma / std::pow(s * s + sigma * sigma, 2);
}

// Scans sigma 1.0 .. 3.5 mm in steps of 0.1 on a cylinder of s = 2 mm: the on-axis response
// peaks at s. Tolerance: the response is flat at its peak (ln R drops by (dsigma / s)^2, 0.56%
// at 0.15 mm), and the 4-sigma cut with the quadratic-exact normalisation biases it by up to
// +0.4% with a sawtooth in sigma as the radius steps (measured in 1-D), which may move the
// argmax by up to ~0.13 mm: hence +-0.15 mm. Eigenvalues: within 1% of the analytic values
// (that bias, plus float storage), l3 within 1e-3 of |l1|.
void expectPeakAtWidth(std::array<int, 3> dims, glm::dvec3 spacing, glm::dvec3 axis,
                       const char* what) {
  const double s = 2.0;
  const ScalarGrid g = cylinder(dims, spacing, axis, s);
  const glm::ivec3 c = centre(g);
  double best = -1.0, bestSigma = 0.0, worstEig = 0.0;
  for (int n = 0; n <= 25; ++n) {
    const double sigma = 1.0 + 0.1 * n;
    const HessianGrids h = hessian(g, sigma, 2);
    const glm::dvec3 e = eigenvaluesAt(h, c.x, c.y, c.z);
    const double expected = onAxisAnalytic(s, sigma);
    worstEig =
        std::max({worstEig, std::abs(-e[0] / expected - 1.0), std::abs(-e[1] / expected - 1.0)});
    EXPECT_LT(std::abs(e[2]), 1e-3 * std::abs(e[0])) << what << " sigma " << sigma;
    const double r = satoItk(e);
    EXPECT_NEAR(r, -e[1], 1e-6 * -e[1]);  // l3 = 0: the response is lc itself
    if (r > best) best = r, bestSigma = sigma;
  }
  std::printf("%s: argmax sigma %.2f mm (s = %.2f), largest eigenvalue error %.3f%%\n", what,
              bestSigma, s, 100 * worstEig);
  EXPECT_NEAR(bestSigma, s, 0.15 + 1e-9) << what;
  EXPECT_LT(worstEig, 0.01) << what;
  EXPECT_NEAR(best, kAmplitude / 4, 0.01 * kAmplitude / 4) << what;
}

TEST(VesselnessShapes, CylinderResponsePeaksAtItsWidth) {
  // Along z, 1 mm voxels; the cylinder is constant along z so three slices suffice.
  expectPeakAtWidth({45, 45, 3}, {1.0, 1.0, 1.0}, {0, 0, 1}, "isotropic, along z");
}

TEST(VesselnessShapes, CylinderResponsePeaksAtItsWidthWithAnisotropicSpacing) {
  // Along y; across it 0.6 mm (x) and 0.9 mm (z) voxels, so sigma is 1.1-5.8 voxels on x and
  // 1.1-3.9 on z, and 1.5 mm along the axis.
  expectPeakAtWidth({75, 3, 51}, {0.6, 1.5, 0.9}, {0, 1, 0}, "anisotropic, along y");
}

double peakResponse(const ScalarGrid& v) {
  double m = 0.0;
  for (float x : v.v) m = std::max(m, double(x));
  return m;
}

double responseAtCentre(const ScalarGrid& v) {
  const glm::ivec3 c = centre(v);
  return v.at(c.x, c.y, c.z);
}

TEST(VesselnessShapes, SheetsAndBlobsRespondLittleBesideACylinder) {
  const double s = 2.0;
  VesselnessOptions o;
  o.threads = 2;
  const ScalarGrid tube = cylinder({33, 33, 33}, {1, 1, 1}, {0, 0, 1}, s);
  const ScalarGrid sheet = sampled({33, 33, 33}, {1, 1, 1}, [&](glm::dvec3 p) {
    return kAmplitude * std::exp(-p.z * p.z / (2 * s * s));
  });
  const ScalarGrid ball = sampled({33, 33, 33}, {1, 1, 1}, [&](glm::dvec3 p) {
    return kAmplitude * std::exp(-glm::dot(p, p) / (2 * s * s));
  });
  for (VesselnessMeasure m : {VesselnessMeasure::SatoItk, VesselnessMeasure::SatoGamma}) {
    o.measure = m;
    const double t = peakResponse(vesselnessAtScale(tube, s, o));
    const ScalarGrid sv = vesselnessAtScale(sheet, s, o), bv = vesselnessAtScale(ball, s, o);
    const double sheetRatio = peakResponse(sv) / t, ballPeak = peakResponse(bv) / t,
                 ballCentre = responseAtCentre(bv) / t;
    std::printf(
        "%s: cylinder %.3f; sheet/cylinder %.2e; ball centre/cylinder %.4f, ball "
        "peak/cylinder %.4f\n",
        vesselnessMeasureName(m), t, sheetRatio, ballCentre, ballPeak);
    EXPECT_NEAR(t, kAmplitude / 4, 0.01 * kAmplitude / 4);
    // A sheet has l2 = l3 = 0 (rounding only): both measures need l2 < 0.
    EXPECT_LT(sheetRatio, 1e-3);
    // A ball of the same s at sigma = s: S^2 = s^2 + sigma^2, lc(r) = L0 exp(-u/2) with
    // u = r^2 / S^2 and L0 = A 2^(-3/2) / 2, the radial l3 = lc (u - 1). SatoItk at the centre
    // (l3 = -lc): L0 exp(-2), 0.0957 of the cylinder's A / 4; its peak is a shell at u = 7/8
    // where L0 exp(-7/16 - 1/32) is 0.443 of it: Sato's line measure does not reject a blob's
    // rim. SatoGamma: 0 at the centre (1 + l3/|l2| = 0), peak L0 exp(-1/2) (0.429) at u = 1.
    // Sampled at voxel centres the shell's peak is approached from below: bounds 0.38-0.45.
    if (m == VesselnessMeasure::SatoItk) {
      EXPECT_NEAR(ballCentre, std::exp(-2.0) / std::sqrt(2.0), 0.003);
      EXPECT_LT(ballCentre, 0.1);
      EXPECT_GT(ballPeak, 0.38);
      EXPECT_LT(ballPeak, 0.45);
    } else {
      EXPECT_LT(ballCentre, 1e-3);
      EXPECT_GT(ballPeak, 0.38);
      EXPECT_LT(ballPeak, 0.44);
    }
  }
}

// The same cylinder along (1, 2, 3) / |(1, 2, 3)| and along z: the on-axis responses agree. The
// separable kernels are isotropic only up to sampling and the box-shaped 4-sigma cut; measured
// difference about 0.1%, bound 2%.
TEST(VesselnessShapes, ObliqueCylinderMatchesAxisAligned) {
  const double s = 2.0;
  VesselnessOptions o;
  o.threads = 2;
  const glm::dvec3 oblique = glm::normalize(glm::dvec3(1, 2, 3));
  for (double sigma : {1.5, 2.0, 3.0}) {
    const double straight = responseAtCentre(
        vesselnessAtScale(cylinder({35, 35, 35}, {1, 1, 1}, {0, 0, 1}, s), sigma, o));
    const ScalarGrid tilted = cylinder({35, 35, 35}, {1, 1, 1}, oblique, s);
    const HessianGrids h = hessian(tilted, sigma, 2);
    const glm::ivec3 c = centre(tilted);
    const glm::dvec3 e = eigenvaluesAt(h, c.x, c.y, c.z);
    const double r = satoItk(e);
    std::printf("sigma %.1f: along z %.4f, along (1,2,3) %.4f (%+.3f%%)\n", sigma, straight, r,
                100 * (r / straight - 1));
    EXPECT_NEAR(r / straight, 1.0, 0.02) << sigma;
    // The Hessian's eigenvector of l3 is the axis: H * axis ~ 0.
    const glm::dvec3 hAxis(h.xx.at(c.x, c.y, c.z) * oblique.x + h.xy.at(c.x, c.y, c.z) * oblique.y +
                               h.xz.at(c.x, c.y, c.z) * oblique.z,
                           h.xy.at(c.x, c.y, c.z) * oblique.x + h.yy.at(c.x, c.y, c.z) * oblique.y +
                               h.yz.at(c.x, c.y, c.z) * oblique.z,
                           h.xz.at(c.x, c.y, c.z) * oblique.x + h.yz.at(c.x, c.y, c.z) * oblique.y +
                               h.zz.at(c.x, c.y, c.z) * oblique.z);
    EXPECT_LT(glm::length(hAxis), 0.02 * std::abs(e[0])) << sigma;
  }
}

TEST(VesselnessShapes, DarkPolarityFindsDarkCylindersOnly) {
  const double s = 2.0;
  const ScalarGrid bright = cylinder({33, 33, 5}, {1, 1, 1}, {0, 0, 1}, s, kAmplitude);
  const ScalarGrid dark = cylinder({33, 33, 5}, {1, 1, 1}, {0, 0, 1}, s, -kAmplitude);
  VesselnessOptions o;
  o.scales = 2;
  o.sigma1 = 1.5;
  for (VesselnessMeasure m : {VesselnessMeasure::SatoItk, VesselnessMeasure::SatoGamma}) {
    o.measure = m;
    o.polarity = VesselPolarity::Bright;
    const ScalarGrid bb = vesselness(bright, o), bd = vesselness(dark, o);
    o.polarity = VesselPolarity::Dark;
    const ScalarGrid db = vesselness(bright, o), dd = vesselness(dark, o);
    EXPECT_GT(responseAtCentre(dd), 0.2 * kAmplitude);
    EXPECT_EQ(responseAtCentre(db), 0.0f);
    EXPECT_EQ(responseAtCentre(bd), 0.0f);
    // Negating the data and the polarity together changes nothing (up to the rounding of the
    // eigenvalue solver, which is not exactly odd).
    for (std::size_t i = 0; i < dd.count(); ++i)
      ASSERT_NEAR(dd.v[i], bb.v[i], 1e-5 * kAmplitude) << vesselnessMeasureName(m) << ' ' << i;
  }
}

}  // namespace
}  // namespace easel
