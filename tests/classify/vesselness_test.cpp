// Vesselness building blocks: the derivative kernels' normalisation, exactness on quadratics,
// smoothing, the closed-form eigenvalues against Jacobi iteration, Sato's measures on
// hand-made eigenvalues, options, physical values, threads, progress and cancellation.
#include "classify/vesselness.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace easel {
namespace {

glm::dmat4 spacingMatrix(glm::dvec3 s, glm::dvec3 origin = glm::dvec3(0.0)) {
  glm::dmat4 m(1.0);
  for (int a = 0; a < 3; ++a) m[a][a] = s[a];
  m[3] = glm::dvec4(origin, 1.0);
  return m;
}

glm::dvec3 world(const ScalarGrid& g, int i, int j, int k) {
  return glm::dvec3(g.voxelToWorld * glm::dvec4(i, j, k, 1.0));
}

template <class F>
ScalarGrid sampled(std::array<int, 3> dims, glm::dvec3 spacing, const F& f) {
  const glm::dvec3 origin = -0.5 * glm::dvec3(dims[0] - 1, dims[1] - 1, dims[2] - 1) * spacing;
  ScalarGrid g = makeGrid(dims, spacingMatrix(spacing, origin));
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) g.at(i, j, k) = float(f(world(g, i, j, k)));
  return g;
}

// ---- kernels ----

TEST(GaussianKernels, MomentsMakeThemExactOnQuadratics) {
  for (double sigma : {0.05, 0.3, 0.5, 1.0, 1.7, 4.2}) {
    const GaussianKernels k = gaussianKernels(sigma);
    EXPECT_EQ(k.radius, std::max(1, int(std::ceil(4.0 * sigma)))) << sigma;
    double g0 = 0, g2 = 0, d1_0 = 0, d1_1 = 0, d2_0 = 0, d2_1 = 0, d2_2 = 0;
    for (int t = -k.radius; t <= k.radius; ++t) {
      const std::size_t i = std::size_t(t + k.radius);
      g0 += k.g[i];
      g2 += double(t) * t * k.g[i];
      d1_0 += k.d1[i];
      d1_1 += t * k.d1[i];
      d2_0 += k.d2[i];
      d2_1 += t * k.d2[i];
      d2_2 += double(t) * t * k.d2[i];
      EXPECT_GE(k.g[i], 0.0);
    }
    EXPECT_NEAR(g0, 1.0, 1e-14) << sigma;
    EXPECT_NEAR(d1_0, 0.0, 1e-14) << sigma;
    EXPECT_NEAR(d1_1, 1.0, 1e-13) << sigma;
    EXPECT_NEAR(d2_0, 0.0, 1e-13) << sigma;
    EXPECT_NEAR(d2_1, 0.0, 1e-13) << sigma;
    EXPECT_NEAR(d2_2, 2.0, 1e-12) << sigma;
    // The sampled variance is the continuous one once the Gaussian is resolved.
    if (sigma >= 1.0) {
      EXPECT_NEAR(g2, sigma * sigma, 2e-3 * sigma * sigma) << sigma;
    }
  }
  // Below ~0.13 voxel: the sigma -> 0 limits, central differences.
  const GaussianKernels tiny = gaussianKernels(0.05);
  EXPECT_EQ(tiny.g, (std::vector<double>{0.0, 1.0, 0.0}));
  EXPECT_EQ(tiny.d1, (std::vector<double>{-0.5, 0.0, 0.5}));
  EXPECT_EQ(tiny.d2, (std::vector<double>{1.0, -2.0, 1.0}));
}

TEST(GaussianKernels, RejectsNonPositiveSigma) {
  for (double s : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity()})
    EXPECT_THROW(gaussianKernels(s), Error) << s;
}

// A quadratic in world mm, anisotropic spacing: the interior Hessian is sigma^2 times its
// constant second derivatives (float storage of ~1e4 HU values limits the agreement to ~1e-5).
TEST(Hessian, ExactOnQuadraticsWithAnisotropicSpacing) {
  const glm::dvec3 spacing(0.8, 1.0, 1.5);
  const double a = 3.0, b = -2.0, c = 1.5, d = 0.7, e = -1.1, f = 0.4;
  const ScalarGrid g = sampled({26, 22, 18}, spacing, [&](glm::dvec3 p) {
    return 0.5 * a * p.x * p.x + 0.5 * b * p.y * p.y + 0.5 * c * p.z * p.z + d * p.x * p.y +
           e * p.x * p.z + f * p.y * p.z + 2.0 * p.x - 3.0 * p.z + 40.0;
  });
  const double sigma = 1.2;
  const HessianGrids h = hessian(g, sigma, 2);
  const glm::ivec3 margin(int(std::ceil(4 * sigma / spacing.x)),
                          int(std::ceil(4 * sigma / spacing.y)),
                          int(std::ceil(4 * sigma / spacing.z)));
  const double s2 = sigma * sigma, tol = 2e-4;
  int checked = 0;
  for (int k = margin.z; k < g.dims[2] - margin.z; ++k)
    for (int j = margin.y; j < g.dims[1] - margin.y; ++j)
      for (int i = margin.x; i < g.dims[0] - margin.x; ++i) {
        ASSERT_NEAR(h.xx.at(i, j, k), s2 * a, tol) << i << ' ' << j << ' ' << k;
        ASSERT_NEAR(h.yy.at(i, j, k), s2 * b, tol);
        ASSERT_NEAR(h.zz.at(i, j, k), s2 * c, tol);
        ASSERT_NEAR(h.xy.at(i, j, k), s2 * d, tol);
        ASSERT_NEAR(h.xz.at(i, j, k), s2 * e, tol);
        ASSERT_NEAR(h.yz.at(i, j, k), s2 * f, tol);
        ++checked;
      }
  EXPECT_GT(checked, 100);
}

TEST(Hessian, RejectsBadSigmaAndSpacing) {
  const ScalarGrid g = makeGrid({4, 4, 4}, glm::dmat4(1.0));
  EXPECT_THROW(hessian(g, 0.0), Error);
  EXPECT_THROW(hessian(g, -1.0), Error);
  EXPECT_THROW(hessian(g, std::numeric_limits<double>::quiet_NaN()), Error);
  ScalarGrid flat = g;
  flat.voxelToWorld[2] = glm::dvec4(0.0);
  try {
    hessian(flat, 1.0);
    FAIL() << "a zero spacing was accepted";
  } catch (const Error& ex) {
    EXPECT_NE(std::string(ex.what()).find("axis 2"), std::string::npos) << ex.what();
  }
}

TEST(GaussianSmooth, PreservesConstantsAndTheMean) {
  const ScalarGrid flat = sampled({12, 10, 9}, {1.0, 0.7, 1.3}, [](glm::dvec3) { return 250.0; });
  const ScalarGrid s = gaussianSmooth(flat, 2.0, 2);
  for (float v : s.v) ASSERT_NEAR(v, 250.0f, 1e-3f);
  // A blob well inside the faces keeps its integral; a ramp stays a ramp in the interior.
  const ScalarGrid blob = sampled({40, 40, 40}, {1.0, 1.0, 1.0}, [](glm::dvec3 p) {
    return 1000.0 * std::exp(-glm::dot(p, p) / (2.0 * 3.0 * 3.0));
  });
  const ScalarGrid b = gaussianSmooth(blob, 1.5, 2);
  double in = 0.0, out = 0.0;
  for (std::size_t i = 0; i < blob.count(); ++i) in += blob.v[i], out += b.v[i];
  EXPECT_NEAR(out / in, 1.0, 1e-5);
  const ScalarGrid ramp =
      sampled({30, 8, 8}, {1.0, 1.0, 1.0}, [](glm::dvec3 p) { return 5.0 * p.x; });
  const ScalarGrid r = gaussianSmooth(ramp, 2.0, 1);
  for (int i = 8; i < 22; ++i) EXPECT_NEAR(r.at(i, 4, 4), ramp.at(i, 4, 4), 1e-4) << i;
  // Sigma 0 is a copy.
  EXPECT_EQ(gaussianSmooth(blob, 0.0).v, blob.v);
  EXPECT_THROW(gaussianSmooth(blob, -1.0), Error);
}

// ---- eigenvalues ----

// Cyclic Jacobi rotations to convergence: slow, simple, and accurate for every spectrum.
glm::dvec3 jacobiEigenvalues(glm::dmat3 a) {
  for (int sweep = 0; sweep < 100; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double norm = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2] + 2 * off;
    if (off <= 1e-34 * norm) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1.0 / std::sqrt(t * t + 1), s = t * c;
        glm::dmat3 r(1.0);
        r[p][p] = c, r[q][q] = c, r[q][p] = s, r[p][q] = -s;
        a = glm::transpose(r) * a * r;
      }
  }
  glm::dvec3 e(a[0][0], a[1][1], a[2][2]);
  std::sort(&e[0], &e[0] + 3);
  return e;
}

glm::dmat3 randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  glm::dvec3 u(n(rng), n(rng), n(rng)), v(n(rng), n(rng), n(rng));
  u = glm::normalize(u);
  v = glm::normalize(v - glm::dot(u, v) * u);
  return glm::dmat3(u, v, glm::cross(u, v));
}

glm::dvec3 eig(const glm::dmat3& m) {
  return symmetricEigenvalues(m[0][0], m[1][1], m[2][2], m[0][1], m[0][2], m[1][2]);
}

double maxAbs(const glm::dmat3& m) {
  double s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s = std::max(s, std::abs(m[i][j]));
  return s;
}

TEST(SymmetricEigenvalues, MatchJacobiOnRandomMatrices) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int n = 0; n < 20000; ++n) {
    const double scale = std::pow(10.0, 8.0 * u(rng));  // 1e-8 .. 1e8
    glm::dmat3 m;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) m[i][j] = m[j][i] = scale * u(rng);
    const glm::dvec3 ours = eig(m), ref = jacobiEigenvalues(m);
    ASSERT_LE(ours[0], ours[1]);
    ASSERT_LE(ours[1], ours[2]);
    for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(ours[i] - ref[i]) / maxAbs(m));
  }
  std::printf("random matrices: worst error %.1e of the largest entry\n", worst);
  EXPECT_LT(worst, 1e-13);
}

TEST(SymmetricEigenvalues, RepeatedEigenvalues) {
  // Exact diagonal cases, in any order.
  EXPECT_EQ(symmetricEigenvalues(0, 0, 0, 0, 0, 0), glm::dvec3(0.0));
  EXPECT_EQ(symmetricEigenvalues(-3, -3, -3, 0, 0, 0), glm::dvec3(-3.0));
  const glm::dvec3 two = symmetricEigenvalues(2, 1, 1, 0, 0, 0);
  EXPECT_NEAR(two[0], 1.0, 1e-15);
  EXPECT_NEAR(two[1], 1.0, 1e-15);
  EXPECT_NEAR(two[2], 2.0, 1e-15);
  const glm::dvec3 d = symmetricEigenvalues(5, -4, 0.5, 0, 0, 0);
  EXPECT_NEAR(d[0], -4.0, 1e-14);
  EXPECT_NEAR(d[1], 0.5, 1e-14);
  EXPECT_NEAR(d[2], 5.0, 1e-14);
  // Rotated spectra with a double or triple root, and near-triple roots (p ~ 0). acos alone is
  // ill-conditioned at a double root (the close pair would be good to only ~1e-8); the
  // deflation to a 2x2 block keeps them at round-off.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worstDouble = 0.0, worstTriple = 0.0;
  for (int n = 0; n < 5000; ++n) {
    const glm::dmat3 r = randomRotation(rng);
    const double a = 10.0 * u(rng), b = 10.0 * u(rng);
    const double lambdas[4][3] = {
        {a, a, b}, {b, a, a}, {a, a, a}, {a, a + 1e-9 * std::abs(a), a - 2e-9 * std::abs(a)}};
    for (int c = 0; c < 4; ++c) {
      glm::dvec3 l(lambdas[c][0], lambdas[c][1], lambdas[c][2]);
      const glm::dmat3 m =
          r * glm::dmat3(glm::dvec3(l.x, 0, 0), glm::dvec3(0, l.y, 0), glm::dvec3(0, 0, l.z)) *
          glm::transpose(r);
      std::sort(&l[0], &l[0] + 3);
      const glm::dvec3 ours = eig(m);
      ASSERT_LE(ours[0], ours[1]);
      ASSERT_LE(ours[1], ours[2]);
      for (int i = 0; i < 3; ++i) {
        const double err = std::abs(ours[i] - l[i]) / maxAbs(m);
        (c < 2 ? worstDouble : worstTriple) = std::max(c < 2 ? worstDouble : worstTriple, err);
      }
    }
  }
  std::printf("double roots: worst error %.1e, (near-)triple roots: %.1e (of the largest entry)\n",
              worstDouble, worstTriple);
  EXPECT_LT(worstDouble, 1e-13);
  EXPECT_LT(worstTriple, 1e-13);
  // Scale extremes: no overflow of p^(3/2), no underflow to zero.
  for (double s : {1e-150, 1e150}) {
    const glm::dvec3 e = symmetricEigenvalues(2 * s, s, s, 0.5 * s, 0, 0);
    const glm::dvec3 ref = jacobiEigenvalues(glm::dmat3(2, 0.5, 0, 0.5, 1, 0, 0, 0, 1));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(e[i] / s, ref[i], 1e-14) << s;
  }
}

// ---- measures ----

TEST(SatoItk, KnownValues) {
  // lc = -l2; alpha1 = 0.5 when l3 <= 0, alpha2 = 2 when l3 > 0.
  EXPECT_DOUBLE_EQ(satoItk({-2, -1, 0}), 1.0);
  EXPECT_DOUBLE_EQ(satoItk({-2, -1, -0.5}), std::exp(-0.5));          // (-0.5 / (0.5 * 1))^2 / 2
  EXPECT_DOUBLE_EQ(satoItk({-2, -1, 0.5}), std::exp(-0.5 * 0.0625));  // (0.5 / 2)^2
  EXPECT_DOUBLE_EQ(satoItk({-3, -3, -3}), 3.0 * std::exp(-2.0));
  EXPECT_DOUBLE_EQ(satoItk({-2, -1, 0.5}, 0.5, 1.0), std::exp(-0.5 * 0.25));
  EXPECT_EQ(satoItk({-1, 0, 1}), 0.0);
  EXPECT_EQ(satoItk({-1, 0.2, 1}), 0.0);
  EXPECT_EQ(satoItk({1, 2, 3}), 0.0);
}

TEST(SatoGamma, KnownValuesAndZeroUnlessL2Negative) {
  EXPECT_DOUBLE_EQ(satoGamma({-2, -1, 0}), 1.0);     // 2 * (1/2) * 1
  EXPECT_DOUBLE_EQ(satoGamma({-2, -1, -0.5}), 0.5);  // 2 * (1/2) * (1 - 0.5)
  EXPECT_DOUBLE_EQ(satoGamma({-2, -1, 2}), 0.5);     // 2 * (1/2) * (1 - 0.25 * 2)
  EXPECT_DOUBLE_EQ(satoGamma({-2, -1, 3.9}), 1.0 - 0.25 * 3.9);
  EXPECT_EQ(satoGamma({-2, -1, 4}), 0.0);  // l3 >= |l2| / alpha
  EXPECT_EQ(satoGamma({-2, -1, 5}), 0.0);
  EXPECT_DOUBLE_EQ(satoGamma({-4, -1, -0.5}, 2.0), 4.0 * 0.0625 * 0.25);
  EXPECT_DOUBLE_EQ(satoGamma({-4, -1, 1}, 2.0, 0.5), 4.0 * 0.0625 * 0.25);
  EXPECT_DOUBLE_EQ(satoGamma({-3, -3, -3}), 0.0);  // a blob's centre: 1 + l3/|l2| = 0
  EXPECT_EQ(satoGamma({-1, 0, 0}), 0.0);
  EXPECT_EQ(satoGamma({-1, 0, 1}), 0.0);
  EXPECT_EQ(satoGamma({-1, 0.5, 1}), 0.0);
  EXPECT_EQ(satoGamma({0, 0, 0}), 0.0);
}

// ---- options, values, threads, progress ----

ScalarGrid tubes() {
  return sampled({24, 20, 16}, {1.0, 0.9, 1.4}, [](glm::dvec3 p) {
    const double r1 = p.x * p.x + p.y * p.y, r2 = (p.y - 3) * (p.y - 3) + (p.z + 2) * (p.z + 2);
    return 300.0 * std::exp(-r1 / 8.0) + 200.0 * std::exp(-r2 / 4.5) + 5.0 * std::sin(p.x * p.z);
  });
}

TEST(Vesselness, OptionsAreValidatedNamingTheField) {
  const ScalarGrid g = tubes();
  auto message = [&](VesselnessOptions o) {
    try {
      vesselness(g, o);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto expectNames = [&](const VesselnessOptions& o, const std::string& field) {
    const std::string m = message(o);
    EXPECT_EQ(m.rfind("vesselness", 0), 0u) << m;  // names where
    EXPECT_NE(m.find(field), std::string::npos) << m;
  };
  VesselnessOptions o;
  o.sigma1 = -1.0;
  expectNames(o, "sigma1");
  o.sigma1 = std::numeric_limits<double>::quiet_NaN();
  expectNames(o, "sigma1");
  o = {};
  o.scales = 0;
  expectNames(o, "scales");
  o.scales = 17;
  expectNames(o, "scales");
  o = {};
  o.alpha1 = 0.0;
  expectNames(o, "alpha1");
  o = {};
  o.gamma = -2.0;
  expectNames(o, "gamma");
  o = {};
  o.threads = -1;
  expectNames(o, "threads");
  o = {};
  EXPECT_EQ(message(o), "no error");
  EXPECT_THROW(vesselnessAtScale(g, 0.0, o), Error);
}

TEST(Vesselness, SigmasGrowBySqrt2) {
  VesselnessOptions o;
  o.sigma1 = 1.5;
  o.scales = 3;
  const std::vector<double> s = o.sigmas();
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s[0], 1.5);
  EXPECT_NEAR(s[1], 1.5 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s[2], 3.0, 1e-12);
}

// vesselnessAtScale fuses the Hessian, the eigenvalues and the measure slice by slice (and skips
// voxels without two eigenvalues of the vessel's sign): the same as the measure applied to
// hessian()'s output, up to that output's float storage, on noise where every sign pattern occurs.
TEST(Vesselness, MatchesTheMeasureOfTheHessianEigenvalues) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 30.0);
  ScalarGrid g = tubes();
  for (float& v : g.v) v += float(noise(rng));
  const double sigma = 1.3;
  const HessianGrids h = hessian(g, sigma, 2);
  int responding = 0;
  for (VesselnessMeasure m : {VesselnessMeasure::SatoItk, VesselnessMeasure::SatoGamma})
    for (VesselPolarity p : {VesselPolarity::Bright, VesselPolarity::Dark}) {
      VesselnessOptions o;
      o.measure = m;
      o.polarity = p;
      const ScalarGrid r = vesselnessAtScale(g, sigma, o);
      double peak = 0.0;
      for (float v : r.v) peak = std::max(peak, double(v));
      for (std::size_t i = 0; i < g.count(); ++i) {
        glm::dvec3 e =
            symmetricEigenvalues(h.xx.v[i], h.yy.v[i], h.zz.v[i], h.xy.v[i], h.xz.v[i], h.yz.v[i]);
        if (p == VesselPolarity::Dark) e = glm::dvec3(-e[2], -e[1], -e[0]);
        const double expected = m == VesselnessMeasure::SatoItk ? satoItk(e) : satoGamma(e);
        responding += expected > 0.0;
        ASSERT_NEAR(r.v[i], expected, 1e-5 * peak)
            << vesselnessMeasureName(m) << ' ' << vesselPolarityName(p) << " voxel " << i;
      }
    }
  EXPECT_GT(responding, int(g.count()));  // a good share of voxels respond, over the 4 runs
}

TEST(Vesselness, MultiScaleIsTheMaximumOverScales) {
  const ScalarGrid g = tubes();
  VesselnessOptions o;
  o.sigma1 = 1.2;
  o.scales = 3;
  o.threads = 2;
  const ScalarGrid all = vesselness(g, o);
  std::vector<ScalarGrid> each;
  for (double s : o.sigmas()) each.push_back(vesselnessAtScale(g, s, o));
  for (std::size_t i = 0; i < g.count(); ++i)
    ASSERT_EQ(all.v[i], std::max({each[0].v[i], each[1].v[i], each[2].v[i]})) << i;
}

TEST(Vesselness, OneAndTwoThreadsGiveIdenticalResults) {
  const ScalarGrid g = tubes();
  for (VesselnessMeasure m : {VesselnessMeasure::SatoItk, VesselnessMeasure::SatoGamma}) {
    VesselnessOptions o;
    o.measure = m;
    o.threads = 1;
    const ScalarGrid a = vesselness(g, o);
    o.threads = 2;
    const ScalarGrid b = vesselness(g, o);
    EXPECT_EQ(a.v, b.v);
    double peak = 0.0;
    for (float v : a.v) peak = std::max(peak, double(v));
    EXPECT_GT(peak, 10.0);  // the tubes are found at all
  }
  const HessianGrids h1 = hessian(g, 1.5, 1), h3 = hessian(g, 1.5, 3);
  EXPECT_EQ(h1.xy.v, h3.xy.v);
  EXPECT_EQ(h1.zz.v, h3.zz.v);
}

TEST(Vesselness, CancelFlagThrowsCancelled) {
  const ScalarGrid g = tubes();
  std::atomic<bool> cancel{true};
  Progress p;
  p.cancel = &cancel;
  EXPECT_THROW(vesselness(g, {}, p), Cancelled);
  EXPECT_THROW(hessian(g, 1.0, 2, p), Cancelled);
  EXPECT_THROW(gaussianSmooth(g, 1.0, 2, p), Cancelled);
  // Set from the progress callback part-way through the first scale.
  cancel = false;
  int reports = 0;
  p.report = [&](double f, const std::string&) {
    ++reports;
    if (f > 0.1) cancel = true;
  };
  VesselnessOptions o;
  o.threads = 2;
  EXPECT_THROW(vesselness(g, o, p), Cancelled);
  EXPECT_GT(reports, 0);
}

TEST(Vesselness, ReportsMonotoneProgressToOne) {
  const ScalarGrid g = tubes();
  std::vector<double> fractions;
  std::vector<std::string> stages;
  Progress p;
  p.report = [&](double f, const std::string& s) {
    fractions.push_back(f);
    if (stages.empty() || stages.back() != s) stages.push_back(s);
  };
  VesselnessOptions o;
  o.scales = 2;
  o.threads = 2;
  vesselness(g, o, p);
  ASSERT_FALSE(fractions.empty());
  for (std::size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i], fractions[i - 1]);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  EXPECT_EQ(stages.size(), 2u);  // one per scale, naming its sigma
  EXPECT_NE(stages[0].find("1.00 mm"), std::string::npos) << stages[0];
}

TEST(PhysicalValues, RescalesAndReplacesNonFinite) {
  Volume v({4, 3, 2}, VoxelType::F32);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) v.setStored(i, j, k, i + 10 * j + 100 * k);
  v.setStored(1, 1, 1, std::numeric_limits<double>::quiet_NaN());
  v.setStored(2, 2, 0, std::numeric_limits<double>::infinity());
  v.rescaleSlope = 2.0;
  v.rescaleIntercept = -1000.0;
  v.voxelToWorld = spacingMatrix({0.5, 0.6, 2.0}, {10, 20, 30});
  std::size_t replaced = 0;
  const ScalarGrid g = physicalValues(v, &replaced);
  EXPECT_EQ(replaced, 2u);
  EXPECT_EQ(g.dims, v.dims());
  EXPECT_FLOAT_EQ(g.at(3, 2, 1), 2.0f * 123 - 1000);
  EXPECT_FLOAT_EQ(g.at(1, 1, 1), -1000.0f);  // the smallest finite physical value
  EXPECT_FLOAT_EQ(g.at(2, 2, 0), -1000.0f);
  EXPECT_NEAR(g.spacing().z, 2.0, 1e-12);
  const Volume back = toVolume(g, "round trip");
  EXPECT_EQ(back.type(), VoxelType::F32);
  EXPECT_EQ(back.source, "round trip");
  EXPECT_EQ(back.voxelToWorld, v.voxelToWorld);
  EXPECT_DOUBLE_EQ(back.value(3, 2, 1), 2.0 * 123 - 1000);
  EXPECT_DOUBLE_EQ(back.rescaleSlope, 1.0);
}

TEST(PhysicalValues, RefusesMultiComponentVolumes) {
  Volume rgb({2, 2, 2}, VoxelType::U8, 3);
  rgb.source = "photo.vti";
  try {
    physicalValues(rgb);
    FAIL() << "a 3-component volume was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("photo.vti"), std::string::npos) << m;
    EXPECT_NE(m.find("scalar volume"), std::string::npos) << m;
    EXPECT_NE(m.find("3 components"), std::string::npos) << m;
  }
  EXPECT_THROW(makeGrid({0, 4, 4}, glm::dmat4(1.0)), Error);
}

}  // namespace
}  // namespace easel
