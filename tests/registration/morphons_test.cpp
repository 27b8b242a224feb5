// Quadrature filters (local phase) and Morphons registration (classify/registration).
#include "classify/registration/morphons.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "classify/registration/quadrature_filters.h"

namespace easel {
namespace {

constexpr double kOmega = 0.78539816339744831;  // the filters' default centre frequency

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

template <class F>
ScalarGrid gridOf(std::array<int, 3> dims, const F& value,
                  const glm::dmat4& voxelToWorld = glm::dmat4(1.0)) {
  ScalarGrid g = makeGrid(dims, voxelToWorld);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) g.at(i, j, k) = float(value(glm::dvec3(i, j, k)));
  return g;
}

// Deterministic on every platform (std distributions are not).
struct Lcg {
  std::uint64_t s;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) / double(1ull << 53);
  }
};

// A smooth random texture: Gaussian blobs of radius 1.5-3 voxels with random signs.
struct Texture {
  struct Blob {
    glm::dvec3 c;
    double r, a;
  };
  std::vector<Blob> blobs;
  Texture(std::array<int, 3> dims, int count, std::uint64_t seed) {
    Lcg rng{seed};
    for (int n = 0; n < count; ++n) {
      Blob b;
      for (int a = 0; a < 3; ++a)
        b.c[a] = dims[std::size_t(a)] == 1 ? 0.0 : -4.0 + (dims[std::size_t(a)] + 7) * rng.next();
      b.r = 1.5 + 1.5 * rng.next();
      b.a = rng.next() < 0.5 ? -1.0 : 1.0;
      blobs.push_back(b);
    }
  }
  double operator()(const glm::dvec3& x) const {
    double v = 0.0;
    for (const Blob& b : blobs) {
      const glm::dvec3 d = x - b.c;
      const double r2 = glm::dot(d, d);
      if (r2 < 16.0 * b.r * b.r) v += b.a * std::exp(-r2 / (2.0 * b.r * b.r));
    }
    return v;
  }
};

// A smooth displacement (index voxels): Gaussian bumps of width 7 voxels, peak ~3 voxels.
glm::dvec3 trueField(const glm::dvec3& x, std::array<int, 3> dims) {
  const glm::dvec3 c(dims[0] / 2.0, dims[1] / 2.0, dims[2] / 2.0);
  const bool flat = dims[2] == 1;
  const auto bump = [&](glm::dvec3 centre, glm::dvec3 a) {
    if (flat) centre.z = 0.0, a.z = 0.0;
    const glm::dvec3 d = x - centre;
    return a * std::exp(-glm::dot(d, d) / (2.0 * 7.0 * 7.0));
  };
  return bump(c + glm::dvec3(-5, -4, -3), glm::dvec3(2.4, -1.2, 1.0)) +
         bump(c + glm::dvec3(6, 5, 4), glm::dvec3(-1.0, 2.2, -1.4));
}

struct Case {
  ScalarGrid fixed, moving;
  std::vector<glm::dvec3> truth;  // index voxels
};

// moving = texture, fixed(q) = texture(q + u(q)): moving(q + u(q)) = fixed(q) exactly.
Case syntheticCase(std::array<int, 3> dims, const glm::dmat4& voxelToWorld) {
  const int blobs = int(dims[0] * dims[1] * dims[2] / (dims[2] == 1 ? 6 : 20));
  const Texture tex(dims, blobs, 12345);
  Case c;
  c.moving = gridOf(dims, tex, voxelToWorld);
  c.fixed = gridOf(
      dims, [&](const glm::dvec3& x) { return tex(x + trueField(x, dims)); }, voxelToWorld);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) c.truth.push_back(trueField(glm::dvec3(i, j, k), dims));
  return c;
}

// Mean end-point error (index voxels) over voxels at least `margin` from the border (none along
// flat axes), and the same for the zero field.
std::pair<double, double> endPointErrors(const DisplacementField& u, const Case& c, int margin) {
  const glm::dmat3 toIndex = glm::inverse(glm::dmat3(u.voxelToWorld));
  const std::array<int, 3> d = c.fixed.dims;
  double err = 0.0, init = 0.0;
  int n = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const glm::ivec3 p(i, j, k);
        bool inside = true;
        for (int a = 0; a < 3; ++a)
          if (d[std::size_t(a)] > 1 && (p[a] < margin || p[a] >= d[std::size_t(a)] - margin))
            inside = false;
        if (!inside) continue;
        const std::size_t idx = c.fixed.index(i, j, k);
        const glm::dvec3 est = toIndex * glm::dvec3(u.u[idx]);
        err += glm::length(est - c.truth[idx]);
        init += glm::length(c.truth[idx]);
        ++n;
      }
  return {err / n, init / n};
}

// --- quadrature filters ---------------------------------------------------------------------

TEST(QuadratureFilters, DirectionsAreIcosahedral) {
  const auto n = quadratureDirections();
  glm::dmat3 sum(0.0);
  for (std::size_t a = 0; a < 6; ++a) {
    EXPECT_NEAR(glm::length(n[a]), 1.0, 1e-12);
    sum += glm::outerProduct(n[a], n[a]);
    for (std::size_t b = a + 1; b < 6; ++b)
      EXPECT_NEAR(std::abs(glm::dot(n[a], n[b])), 1.0 / std::sqrt(5.0), 1e-12);
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c][r], r == c ? 2.0 : 0.0, 1e-12);
}

// The unit test: a sinusoid's local phase along each filter's own direction, at a
// frequency off the centre, for the whole set (shared passes) and the single-filter path.
TEST(QuadratureFilters, SinusoidGivesItsLocalPhase) {
  const std::array<int, 3> dims{40, 40, 40};
  const int margin = 12;  // the kernels' radius (4 sigma = 10.2 voxels, rounded up) plus one
  const double w = 0.9 * kOmega, phi0 = 0.7;
  const auto directions = quadratureDirections();
  double worstPhase = 0.0, worstMagnitude = 0.0;
  for (std::size_t f = 0; f < 6; ++f) {
    const glm::dvec3 n = directions[f];
    const ScalarGrid img = gridOf(
        dims, [&](const glm::dvec3& x) { return 100.0 + std::cos(w * glm::dot(n, x) + phi0); });
    const QuadratureResponses all = quadratureFilter(img, QuadratureFilterParams{}, 2);
    const ComplexGrid one = quadratureFilter(img, n, QuadratureFilterParams{}, 2);
    for (const ComplexGrid* q : {&all.q[f], &one}) {
      const std::vector<float> phase = phaseAngle(*q), mag = magnitude(*q);
      double lo = 1e30, hi = 0.0;
      for (int k = margin; k < dims[2] - margin; ++k)
        for (int j = margin; j < dims[1] - margin; ++j)
          for (int i = margin; i < dims[0] - margin; ++i) {
            const std::size_t idx = img.index(i, j, k);
            const double expected = w * glm::dot(n, glm::dvec3(i, j, k)) + phi0;
            worstPhase = std::max(worstPhase, std::abs(wrap(phase[idx] - expected)));
            lo = std::min(lo, double(mag[idx]));
            hi = std::max(hi, double(mag[idx]));
          }
      ASSERT_GT(lo, 0.4);  // half the amplitude times H(0.9 omega n) ~ 0.95
      worstMagnitude = std::max(worstMagnitude, (hi - lo) / hi);
    }
  }
  std::printf("sinusoid at 0.9 omega: worst phase error %.4f rad, magnitude ripple %.4f\n",
              worstPhase, worstMagnitude);
  EXPECT_LT(worstPhase, 0.03);
  EXPECT_LT(worstMagnitude, 0.06);
}

// 2D grids (one axis of a single voxel): the in-plane filters keep the phase.
TEST(QuadratureFilters, FlatGridKeepsPhase) {
  const std::array<int, 3> dims{48, 48, 1};
  const glm::dvec3 n = quadratureDirections()[0];  // in the xy plane
  const double w = kOmega, phi0 = -1.1;
  const ScalarGrid img =
      gridOf(dims, [&](const glm::dvec3& x) { return std::cos(w * glm::dot(n, x) + phi0); });
  const QuadratureResponses q = quadratureFilter(img, QuadratureFilterParams{}, 2);
  const std::vector<float> phase = phaseAngle(q.q[0]);
  double worst = 0.0;
  for (int j = 12; j < 36; ++j)
    for (int i = 12; i < 36; ++i)
      worst = std::max(worst, std::abs(wrap(phase[img.index(i, j, 0)] -
                                            (w * glm::dot(n, glm::dvec3(i, j, 0)) + phi0))));
  EXPECT_LT(worst, 0.03);
}

// DC-free: a constant image gives 0, and so does the flat part of a step far from its edge
// (the global mean subtraction alone would not give that: the flat sides are not at the mean).
TEST(QuadratureFilters, ConstantsGiveNoResponse) {
  const ScalarGrid flat = gridOf({24, 24, 24}, [](const glm::dvec3&) { return 1000.0; });
  for (const ComplexGrid& q : quadratureFilter(flat, QuadratureFilterParams{}, 2).q)
    for (float m : magnitude(q)) ASSERT_LT(m, 1e-4f);
  const ScalarGrid step =
      gridOf({64, 4, 4}, [](const glm::dvec3& x) { return x.x < 32 ? 1000.0 : 1100.0; });
  const QuadratureResponses q = quadratureFilter(step, QuadratureFilterParams{}, 2);
  double far = 0.0, near = 0.0;
  for (const ComplexGrid& r : q.q) {
    const std::vector<float> m = magnitude(r);
    for (int i = 0; i < 64; ++i) {
      const double v = m[step.index(i, 2, 2)];
      if (i < 32 - 12 || i >= 32 + 12)
        far = std::max(far, v);
      else
        near = std::max(near, v);
    }
  }
  EXPECT_LT(far, 1e-3 * near);
  EXPECT_GT(near, 1.0);
}

TEST(QuadratureFilters, RejectsBadParameters) {
  const ScalarGrid img = gridOf({8, 8, 8}, [](const glm::dvec3& x) { return x.x; });
  QuadratureFilterParams p;
  p.omega = 4.0;
  EXPECT_THROW(quadratureFilter(img, p), Error);
  EXPECT_THROW(quadratureFilter(img, glm::dvec3(0.0), QuadratureFilterParams{}), Error);
  EXPECT_THROW(quadratureFilter(ScalarGrid{}, QuadratureFilterParams{}), Error);
}

// --- Morphons --------------------------------------------------------------------------------

MorphonsOptions singleStep() {
  MorphonsOptions o;
  o.levels = 1;
  o.iterations = 1;
  o.threads = 2;
  return o;
}

// One iteration on a shifted sinusoid: moving(x) = fixed(x - s n), so u = s n. The model reads
// each filter's phase difference as the shift along its own direction: along a filter's direction
// the other five leak in (|n_j.n_k| = 0.45) and the estimate is ~10% long, along an index axis
// (between filters at cos 0.85 and 0.53) ~23% long (morphons.h), still well inside the range
// the iterations converge from.
TEST(Morphons, ShiftedSinusoidOneIteration) {
  const std::array<int, 3> dims{40, 40, 40};
  const double s = 1.5;
  const glm::dvec3 along[2] = {quadratureDirections()[0], glm::dvec3(1, 0, 0)};
  const double tolerance[2] = {0.13, 0.30};
  for (int c = 0; c < 2; ++c) {
    const glm::dvec3 n = along[c];
    const ScalarGrid fixed =
        gridOf(dims, [&](const glm::dvec3& x) { return std::cos(kOmega * glm::dot(n, x)); });
    const ScalarGrid moving = gridOf(
        dims, [&](const glm::dvec3& x) { return std::cos(kOmega * glm::dot(n, x - s * n)); });
    const DisplacementField u = morphonsRegistration(fixed, moving, singleStep(), Progress{});
    double meanAlong = 0.0, worstAcross = 0.0;
    int count = 0;
    for (int k = 12; k < 28; ++k)
      for (int j = 12; j < 28; ++j)
        for (int i = 12; i < 28; ++i) {
          const glm::dvec3 v(u.u[u.index(i, j, k)]);
          meanAlong += glm::dot(v, n);
          worstAcross = std::max(worstAcross, glm::length(v - glm::dot(v, n) * n));
          ++count;
        }
    meanAlong /= count;
    std::printf("shift %.2f along (%.3f %.3f %.3f): estimate %.3f, worst across %.3f\n", s, n.x,
                n.y, n.z, meanAlong, worstAcross);
    EXPECT_NEAR(meanAlong, s, tolerance[c] * s);
    EXPECT_LT(worstAcross, 0.1 * s);
  }
}

// A known smooth field on a textured image, on an anisotropic, offset lattice (world mm out).
TEST(Morphons, RecoversSmoothField) {
  const glm::dmat4 v2w = glm::translate(glm::dmat4(1.0), glm::dvec3(-20, 7, 3)) *
                         glm::scale(glm::dmat4(1.0), glm::dvec3(1.2, 0.9, 1.0));
  const Case c = syntheticCase({40, 40, 40}, v2w);
  MorphonsOptions o;
  o.threads = 2;
  std::vector<RegistrationLevel> levels;
  const auto start = std::chrono::steady_clock::now();
  const DisplacementField u = morphonsRegistration(c.fixed, c.moving, o, Progress{}, &levels);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(u.dims, c.fixed.dims);
  ASSERT_EQ(u.voxelToWorld, v2w);
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_EQ(levels[0].dims, (std::array<int, 3>{20, 20, 20}));
  EXPECT_EQ(levels[1].dims, c.fixed.dims);
  const auto [err, init] = endPointErrors(u, c, 4);
  std::printf(
      "smooth field 40^3: mean end-point error %.3f of initial %.3f voxels (%.1f%%), "
      "%.2f s (%d + %d iterations; %.1f ms per iteration at 40^3)\n",
      err, init, 100.0 * err / init, seconds, levels[0].iterations, levels[1].iterations,
      1e3 * levels[1].seconds / levels[1].iterations);
  EXPECT_LT(err, 0.25 * init);
}

// The same after a strongly non-linear, monotone remapping of the moving image's intensities
// (v -> v^0.3 on [0, 1], then scaled and offset): the local phase is unchanged where Demons'
// intensity matching would fail.
TEST(Morphons, RecoversFieldUnderIntensityRemapping) {
  Case c = syntheticCase({40, 40, 40}, glm::dmat4(1.0));
  float lo = 1e30f, hi = -1e30f;
  for (float v : c.moving.v) lo = std::min(lo, v), hi = std::max(hi, v);
  for (float& v : c.moving.v) v = 500.0f + 80.0f * std::pow((v - lo) / (hi - lo), 0.3f);
  MorphonsOptions o;
  o.threads = 2;
  const DisplacementField u = morphonsRegistration(c.fixed, c.moving, o, Progress{});
  const auto [err, init] = endPointErrors(u, c, 4);
  std::printf("remapped v^0.3: mean end-point error %.3f of initial %.3f voxels (%.1f%%)\n", err,
              init, 100.0 * err / init);
  EXPECT_LT(err, 0.40 * init);
}

// A 2D grid: the field stays in plane and is still recovered.
TEST(Morphons, FlatGrid) {
  const Case c = syntheticCase({48, 48, 1}, glm::dmat4(1.0));
  MorphonsOptions o;
  o.threads = 2;
  const DisplacementField u = morphonsRegistration(c.fixed, c.moving, o, Progress{});
  for (const glm::vec3& v : u.u) ASSERT_EQ(v.z, 0.0f);
  const auto [err, init] = endPointErrors(u, c, 4);
  std::printf("flat 48x48x1: mean end-point error %.3f of initial %.3f voxels\n", err, init);
  EXPECT_LT(err, 0.3 * init);
}

TEST(Morphons, IdenticalImagesGiveNearZeroField) {
  const Case c = syntheticCase({32, 32, 32}, glm::dmat4(1.0));
  MorphonsOptions o;
  o.threads = 2;
  const DisplacementField u = morphonsRegistration(c.moving, c.moving, o, Progress{});
  double worst = 0.0;
  for (const glm::vec3& v : u.u) worst = std::max(worst, double(glm::length(v)));
  EXPECT_LT(worst, 1e-3);
}

TEST(Morphons, ConstantImagesGiveFiniteZeroField) {
  const ScalarGrid a = gridOf({24, 24, 24}, [](const glm::dvec3&) { return 3.0; });
  const ScalarGrid b = gridOf({24, 24, 24}, [](const glm::dvec3&) { return -70.0; });
  const ScalarGrid zero = gridOf({24, 24, 24}, [](const glm::dvec3&) { return 0.0; });
  for (const ScalarGrid* m : {&b, &zero}) {
    const DisplacementField u = morphonsRegistration(a, *m, MorphonsOptions{}, Progress{});
    ASSERT_EQ(u.count(), a.count());
    for (const glm::vec3& v : u.u) ASSERT_EQ(v, glm::vec3(0.0f));
  }
  // One side textured, the other constant: no certainty either, still no NaN.
  const Case c = syntheticCase({24, 24, 24}, glm::dmat4(1.0));
  const DisplacementField u = morphonsRegistration(c.fixed, a, MorphonsOptions{}, Progress{});
  for (const glm::vec3& v : u.u)
    ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
}

TEST(Morphons, CancelThrowsCancelled) {
  const Case c = syntheticCase({24, 24, 24}, glm::dmat4(1.0));
  std::atomic<bool> cancel{false};
  int reports = 0;
  Progress p;
  p.cancel = &cancel;
  p.report = [&](double fraction, const std::string& stage) {
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    EXPECT_FALSE(stage.empty());
    if (++reports == 3) cancel = true;
  };
  EXPECT_THROW(morphonsRegistration(c.fixed, c.moving, MorphonsOptions{}, p), Cancelled);
  EXPECT_EQ(reports, 3);
}

TEST(Morphons, ProgressReachesOne) {
  const Case c = syntheticCase({24, 24, 24}, glm::dmat4(1.0));
  double last = -1.0;
  Progress p;
  p.report = [&](double fraction, const std::string&) {
    EXPECT_GE(fraction, last);
    last = fraction;
  };
  MorphonsOptions o;
  o.iterations = 3;
  morphonsRegistration(c.fixed, c.moving, o, p);
  EXPECT_NEAR(last, 1.0, 1e-12);
}

TEST(Morphons, DeterministicAcrossThreadCounts) {
  const Case c = syntheticCase({32, 32, 32}, glm::dmat4(1.0));
  MorphonsOptions o;
  o.iterations = 4;
  o.threads = 1;
  const DisplacementField a = morphonsRegistration(c.fixed, c.moving, o, Progress{});
  o.threads = 2;
  const DisplacementField b = morphonsRegistration(c.fixed, c.moving, o, Progress{});
  const DisplacementField again = morphonsRegistration(c.fixed, c.moving, o, Progress{});
  ASSERT_EQ(a.u.size(), b.u.size());
  EXPECT_TRUE(a.u == b.u);
  EXPECT_TRUE(b.u == again.u);
}

TEST(Morphons, RejectsBadInputs) {
  const ScalarGrid a = gridOf({16, 16, 16}, [](const glm::dvec3& x) { return x.x; });
  const ScalarGrid small = gridOf({16, 16, 8}, [](const glm::dvec3& x) { return x.x; });
  EXPECT_THROW(morphonsRegistration(a, small, MorphonsOptions{}, Progress{}), Error);
  ScalarGrid bad = a;
  bad.v[5] = NAN;
  EXPECT_THROW(morphonsRegistration(a, bad, MorphonsOptions{}, Progress{}), Error);
  MorphonsOptions o;
  o.maxStep = 0.0;
  EXPECT_THROW(morphonsRegistration(a, a, o, Progress{}), Error);
}

}  // namespace
}  // namespace easel
