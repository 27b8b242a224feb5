// The affine pre-alignment (moments, mutual information), Demons and registerImages on synthetic
// images whose true transform is known analytically.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <string>
#include <vector>

#include "classify/registration/affine_alignment.h"
#include "classify/registration/demons.h"
#include "classify/registration/registration.h"
#include "classify/registration/registration_grid.h"
#include "tests/support/error_message.h"

namespace easel {
namespace {

using Field = std::function<double(const glm::dvec3&)>;

// A centred lattice of `n` voxels per axis at `spacing` mm.
glm::dmat4 centredLattice(int n, double spacing, glm::dvec3 shift = glm::dvec3(0.0)) {
  const double h = 0.5 * (n - 1) * spacing;
  return glm::translate(glm::dmat4(1.0), glm::dvec3(-h) + shift) *
         glm::scale(glm::dmat4(1.0), glm::dvec3(spacing));
}

ScalarGrid sampled(int n, const glm::dmat4& voxelToWorld, const Field& f) {
  ScalarGrid g = makeGrid({n, n, n}, voxelToWorld);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        g.at(i, j, k) = float(f(glm::dvec3(voxelToWorld * glm::dvec4(i, j, k, 1.0))));
  return g;
}

// An anisotropic Gaussian blob, its axes turned off the grid's.
double blob(const glm::dvec3& p) {
  const glm::dmat3 r(glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(glm::dvec3(1, 2, 3))));
  const glm::dvec3 q = glm::transpose(r) * p;
  return std::exp(-0.5 * (q.x * q.x / 49.0 + q.y * q.y / 25.0 + q.z * q.z / 12.25));
}

// An ellipsoid of radii `r` about `c`, turned by `turn` radians, with an edge about 0.7 mm wide.
double ellipsoid(const glm::dvec3& p, const glm::dvec3& c, const glm::dvec3& r, double turn) {
  const glm::dmat3 rot(glm::rotate(glm::dmat4(1.0), turn, glm::normalize(glm::dvec3(1, 2, 3))));
  const glm::dvec3 q = (glm::transpose(rot) * (p - c)) / r;
  const double distance = (1.0 - glm::length(q)) * (r.x + r.y + r.z) / 3.0;
  return 1.0 / (1.0 + std::exp(-distance / 0.7));
}

// A head-like object for mutual information: tissue classes with sharp edges, asymmetric so
// that only one pose matches, inside a 40 mm grid.
double lumpy(const glm::dvec3& p) {
  return 0.4 * ellipsoid(p, {0, 0, 0}, {13, 10, 7}, 0.4) +
         0.5 * ellipsoid(p, {5, 3, -1}, {4, 3, 2.5}, 0.0) -
         0.25 * ellipsoid(p, {-5, -2, 2}, {3.5, 2.5, 2.5}, 1.0) +
         0.3 * ellipsoid(p, {-2, 5, 2}, {2.5, 2.5, 2}, 0.0);
}

// A fixed-seed texture of Gaussian lumps in voxel units, for Demons.
struct Texture {
  struct Lump {
    glm::dvec3 c;
    double a;
  };
  std::vector<Lump> lumps;
  double sigma = 2.5;
  explicit Texture(int n, int count = 120) {
    std::uint64_t s = 12345;
    auto next = [&] {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      return double(s >> 11) / double(1ull << 53);
    };
    for (int i = 0; i < count; ++i) {
      Lump l;
      l.c = glm::dvec3(next(), next(), next()) * double(n - 1);
      l.a = 0.5 + next();
      lumps.push_back(l);
    }
  }
  double operator()(const glm::dvec3& p) const {
    double v = 0.0;
    for (const Lump& l : lumps) {
      const glm::dvec3 d = p - l.c;
      const double r2 = glm::dot(d, d);
      if (r2 < 36.0 * sigma * sigma) v += l.a * std::exp(-0.5 * r2 / (sigma * sigma));
    }
    return v;
  }
};

// A textured head-like object: the tissue classes of `lumpy` with lumps of texture inside.
double textured(const glm::dvec3& p) {
  static const Texture tex(40, 150);
  return lumpy(p) * (0.6 + 0.25 * tex(p + glm::dvec3(19.5)));
}

// A smooth displacement (voxels): three Gaussian bumps, at most `peak` voxels long.
glm::dvec3 bumps(const glm::dvec3& p, int n, double peak) {
  const glm::dvec3 c[3] = {glm::dvec3(0.35, 0.4, 0.5) * double(n),
                           glm::dvec3(0.65, 0.6, 0.4) * double(n),
                           glm::dvec3(0.5, 0.3, 0.7) * double(n)};
  const glm::dvec3 dir[3] = {glm::normalize(glm::dvec3(1, 0.5, 0)),
                             glm::normalize(glm::dvec3(-0.3, 1, 0.4)),
                             glm::normalize(glm::dvec3(0.2, -0.4, 1))};
  const double s = 0.16 * n;
  glm::dvec3 u(0.0);
  for (int b = 0; b < 3; ++b) {
    const glm::dvec3 d = p - c[b];
    u += dir[b] * std::exp(-0.5 * glm::dot(d, d) / (s * s));
  }
  return peak * u;
}

// A measured number, in the XML report and the log.
void record(const std::string& key, double value) {
  ::testing::Test::RecordProperty(key, std::to_string(value));
  std::printf("[ measured ] %s = %.4f\n", key.c_str(), value);
}

// The largest distance between where two transforms send the corners of a cube of half-side
// `h` mm about the origin.
double cornerError(const glm::dmat4& a, const glm::dmat4& b, double h) {
  double worst = 0.0;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec4 p((c & 1) ? h : -h, (c & 2) ? h : -h, (c & 4) ? h : -h, 1.0);
    worst = std::max(worst, glm::length(glm::dvec3(a * p) - glm::dvec3(b * p)));
  }
  return worst;
}

glm::dmat4 knownAffine(double degrees, double scale, glm::dvec3 t, double shear = 0.0) {
  glm::dmat4 a = glm::translate(glm::dmat4(1.0), t) *
                 glm::rotate(glm::dmat4(1.0), glm::radians(degrees),
                             glm::normalize(glm::dvec3(0.3, -0.5, 1.0))) *
                 glm::scale(glm::dmat4(1.0), glm::dvec3(scale));
  glm::dmat4 s(1.0);
  s[1][0] = shear;
  return a * s;
}

// The moving image of `f` moved by `a` (fixed world -> moving world): moving(a p) = f(p).
ScalarGrid movedBy(int n, const glm::dmat4& lattice, const glm::dmat4& a, const Field& f) {
  const glm::dmat4 inv = glm::inverse(a);
  return sampled(n, lattice,
                 [&](const glm::dvec3& q) { return f(glm::dvec3(inv * glm::dvec4(q, 1.0))); });
}

TEST(MomentsAlignment, RecoversRotationScaleAndTranslationOfAnAnisotropicBlob) {
  const int n = 48;
  const glm::dmat4 lattice = centredLattice(n, 1.0);
  const glm::dmat4 truth = knownAffine(10.0, 1.1, glm::dvec3(3.0, -2.0, 1.5));
  const ScalarGrid fixed = sampled(n, lattice, blob);
  // The moving image on its own lattice (shifted, finer), as an atlas would be.
  const glm::dmat4 movingLattice = centredLattice(n, 0.9, glm::dvec3(2.0, -1.0, 0.5));
  const ScalarGrid moving = movedBy(n, movingLattice, truth, blob);
  const glm::dmat4 a = momentsAlignment(fixed, moving);
  const double identityError = cornerError(glm::dmat4(1.0), truth, 10.0);
  const double error = cornerError(a, truth, 10.0);
  record("moments_corner_error_mm", error);
  record("identity_corner_error_mm", identityError);
  // Measured 0.10 mm against 6.4 mm for the identity (corners of a 20 mm cube: the blob's
  // foreground).
  EXPECT_LT(error, 0.3) << "identity: " << identityError;
  EXPECT_GT(identityError, 4.0);
  EXPECT_GT(glm::determinant(glm::dmat3(a)), 0.0);
}

TEST(MomentsAlignment, IdenticalImagesGiveTheIdentity) {
  const int n = 32;
  const ScalarGrid g = sampled(n, centredLattice(n, 1.0), blob);
  const glm::dmat4 a = momentsAlignment(g, g);
  EXPECT_LT(cornerError(a, glm::dmat4(1.0), 10.0), 1e-6);
}

TEST(MutualInformationAlignment, ImprovesMutualInformationAndTheCornerError) {
  const int n = 40;
  const glm::dmat4 lattice = centredLattice(n, 1.0);
  const glm::dmat4 truth = knownAffine(6.0, 1.05, glm::dvec3(2.5, -1.5, 2.0), 0.04);
  const ScalarGrid fixed = sampled(n, lattice, textured);
  const ScalarGrid moving = movedBy(n, lattice, truth, textured);
  // A start that is off by the whole rotation and shear: the scale and translation a moments
  // start would give.
  const glm::dmat4 start = knownAffine(0.0, 1.05, glm::dvec3(2.5, -1.5, 2.0));
  const glm::dmat4 a = mutualInformationAlignment(fixed, moving, start);
  const double before = cornerError(start, truth, 10.0), after = cornerError(a, truth, 10.0);
  record("mi_corner_error_before_mm", before);
  record("mi_corner_error_after_mm", after);
  EXPECT_GT(mutualInformation(fixed, moving, a), mutualInformation(fixed, moving, start));
  // Measured 0.10 mm from 1.59 mm.
  EXPECT_LT(after, 0.25 * before) << "before " << before << " mm";
  EXPECT_LT(after, 0.4);
}

TEST(MutualInformationAlignment, HoldsWhenTheMovingIntensitiesAreInverted) {
  const int n = 40;
  const glm::dmat4 lattice = centredLattice(n, 1.0);
  const glm::dmat4 truth = knownAffine(5.0, 0.95, glm::dvec3(-2.0, 1.5, 1.0));
  const ScalarGrid fixed = sampled(n, lattice, textured);
  const ScalarGrid moving =
      movedBy(n, lattice, truth, [](const glm::dvec3& p) { return 1.0 - textured(p); });
  const glm::dmat4 start(1.0);
  const glm::dmat4 a = mutualInformationAlignment(fixed, moving, start);
  const double before = cornerError(start, truth, 10.0), after = cornerError(a, truth, 10.0);
  record("inverted_corner_error_before_mm", before);
  record("inverted_corner_error_after_mm", after);
  // Measured 0.06 mm from 4.05 mm.
  EXPECT_LT(after, 0.25 * before) << "before " << before << " mm";
  EXPECT_LT(after, 0.3);
}

TEST(MutualInformationAlignment, RejectsBadOptionsAndCancels) {
  const ScalarGrid g = sampled(16, centredLattice(16, 1.0), blob);
  MutualInformationOptions o;
  o.bins = 2;
  EXPECT_EQ(test::errorMessageOf([&] { mutualInformationAlignment(g, g, glm::dmat4(1.0), o); }),
            "mutualInformationAlignment: bins must be in [4, 1024], got 2");
  std::atomic<bool> cancel{true};
  Progress p;
  p.cancel = &cancel;
  EXPECT_THROW(mutualInformationAlignment(g, g, glm::dmat4(1.0), {}, p), Cancelled);
}

struct DemonsCase {
  int n = 40;
  ScalarGrid fixed, moving;
  std::vector<glm::dvec3> truth;  // voxels (= mm here)
  explicit DemonsCase(int size = 40, double peak = 3.0) : n(size) {
    const Texture tex(n);
    const glm::dmat4 lattice(1.0);
    moving = sampled(n, lattice, [&](const glm::dvec3& p) { return tex(p); });
    // fixed(x) = moving(x + u(x)): u is what Demons must find.
    fixed = sampled(n, lattice, [&](const glm::dvec3& p) { return tex(p + bumps(p, n, peak)); });
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) truth.push_back(bumps(glm::dvec3(i, j, k), n, peak));
  }
  // Mean end-point error over the interior (5 voxels from the faces, where the texture is cut).
  double meanError(const DisplacementField& u) const {
    double sum = 0.0;
    int count = 0;
    for (int k = 5; k < n - 5; ++k)
      for (int j = 5; j < n - 5; ++j)
        for (int i = 5; i < n - 5; ++i, ++count) {
          const std::size_t idx = fixed.index(i, j, k);
          const glm::dvec3 got = u.u.empty() ? glm::dvec3(0.0) : glm::dvec3(u.u[idx]);
          sum += glm::length(got - truth[idx]);
        }
    return sum / count;
  }
};

TEST(Demons, RecoversASmoothSyntheticDisplacement) {
  const DemonsCase c;
  std::vector<RegistrationLevel> levels;
  const DisplacementField u = demonsRegistration(c.fixed, c.moving, {}, {}, &levels);
  const double initial = c.meanError(DisplacementField{});
  const double error = c.meanError(u);
  record("demons_initial_epe_voxels", initial);
  record("demons_epe_voxels", error);
  ASSERT_EQ(u.dims, c.fixed.dims);
  ASSERT_GE(levels.size(), 2u);
  EXPECT_EQ(levels.back().dims, c.fixed.dims);
  EXPECT_LT(levels.front().dims[0], c.fixed.dims[0]);
  // Measured 0.17 voxels from 0.90 (19%).
  EXPECT_LT(error, 0.3 * initial) << "initial " << initial << " voxels";
  for (const glm::vec3& x : u.u) ASSERT_TRUE(std::isfinite(x.x + x.y + x.z));
}

TEST(Demons, IdenticalImagesGiveExactlyTheZeroField) {
  const DemonsCase c(24);
  const DisplacementField u = demonsRegistration(c.moving, c.moving, {}, {});
  ASSERT_EQ(u.count(), c.moving.count());
  for (const glm::vec3& x : u.u) {
    ASSERT_EQ(x.x, 0.0f);
    ASSERT_EQ(x.y, 0.0f);
    ASSERT_EQ(x.z, 0.0f);
  }
}

TEST(Demons, ConstantImagesGiveAFiniteZeroField) {
  ScalarGrid a = makeGrid({20, 18, 16}, glm::dmat4(1.0)), b = a;
  std::fill(a.v.begin(), a.v.end(), 0.25f);
  std::fill(b.v.begin(), b.v.end(), 0.75f);  // different values, still no gradient
  for (const ScalarGrid* m : {&a, &b}) {
    const DisplacementField u = demonsRegistration(a, *m, {}, {});
    ASSERT_EQ(u.count(), a.count());
    for (const glm::vec3& x : u.u) {
      ASSERT_EQ(x.x, 0.0f);
      ASSERT_EQ(x.y, 0.0f);
      ASSERT_EQ(x.z, 0.0f);
    }
  }
}

TEST(Demons, CancelThrowsCancelled) {
  const DemonsCase c(24);
  std::atomic<bool> cancel{false};
  Progress p;
  p.cancel = &cancel;
  int reports = 0;
  // Cancelled after the first iteration's report: the next iteration stops.
  p.report = [&](double, const std::string& stage) {
    EXPECT_EQ(stage, "demons");
    ++reports;
    cancel = true;
  };
  EXPECT_THROW(demonsRegistration(c.fixed, c.moving, {}, p), Cancelled);
  EXPECT_EQ(reports, 1);
}

TEST(Demons, RejectsImagesOnDifferentLattices) {
  const ScalarGrid a = makeGrid({8, 8, 8}, glm::dmat4(1.0)),
                   b = makeGrid({8, 8, 9}, glm::dmat4(1.0));
  EXPECT_EQ(test::errorMessageOf([&] { demonsRegistration(a, b, {}, {}); }),
            "demonsRegistration: the moving image (8x8x9) is not on the fixed image's lattice "
            "(8x8x8); resample it first");
  DemonsOptions o;
  o.maxStep = 0.0;
  EXPECT_EQ(test::errorMessageOf([&] { demonsRegistration(a, a, o, {}); }),
            "demonsRegistration: maxStep must be a finite number > 0, got 0.000000");
}

TEST(RegisterImages, RefusesEmptyAndNonFiniteImages) {
  const ScalarGrid good = sampled(16, centredLattice(16, 1.0), blob);
  EXPECT_EQ(test::errorMessageOf([&] { registerImages(ScalarGrid{}, good, {}, {}); }),
            "registerImages: the fixed image is empty (dims 0x0x0)");
  ScalarGrid bad = good;
  bad.at(3, 4, 5) = std::numeric_limits<float>::quiet_NaN();
  bad.at(7, 4, 5) = std::numeric_limits<float>::infinity();
  EXPECT_EQ(test::errorMessageOf([&] { registerImages(good, bad, {}, {}); }),
            "registerImages: the moving image has 2 non-finite voxels (NaN or Inf), the first at "
            "(3, 4, 5); replace them first (physicalValues does, with the background value)");
}

TEST(RegisterImages, CancelThrowsCancelled) {
  const ScalarGrid g = sampled(16, centredLattice(16, 1.0), blob);
  std::atomic<bool> cancel{true};
  Progress p;
  p.cancel = &cancel;
  RegistrationOptions o;
  o.method = RegistrationMethod::Demons;
  EXPECT_THROW(registerImages(g, g, o, p), Cancelled);
}

TEST(RegisterImages, MethodNames) {
  for (RegistrationMethod m : {RegistrationMethod::Demons, RegistrationMethod::Morphons})
    EXPECT_EQ(parseRegistrationMethod(registrationMethodName(m)), m);
  EXPECT_EQ(test::errorMessageOf([] { parseRegistrationMethod("elastix"); }),
            "unknown registration method 'elastix' (expected one of: demons, morphons)");
}

// Mean squared difference of the fixed image and the moving one read through `t`, over the
// fixed lattice's interior.
double meanSquaredDifference(const ScalarGrid& fixed, const ScalarGrid& moving,
                             const SpatialTransform& t) {
  const ScalarGrid w = resample(moving, t, fixed.dims, fixed.voxelToWorld, 0.0f, 1);
  double sum = 0.0;
  int count = 0;
  for (int k = 4; k < fixed.dims[2] - 4; ++k)
    for (int j = 4; j < fixed.dims[1] - 4; ++j)
      for (int i = 4; i < fixed.dims[0] - 4; ++i, ++count) {
        const double d = double(w.at(i, j, k)) - double(fixed.at(i, j, k));
        sum += d * d;
      }
  return sum / count;
}

TEST(RegisterImages, DemonsAfterTheAffineIsDeterministicAndAligns) {
  DemonsCase c(32, 2.0);
  // Moved rigidly as well, on a shifted lattice, so the affine stage has work to do.
  c.moving.voxelToWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(1.5, -1.0, 0.5));
  RegistrationOptions o;
  o.method = RegistrationMethod::Demons;
  o.threads = 2;
  RegistrationReport report;
  const SpatialTransform a = registerImages(c.fixed, c.moving, o, {}, &report);
  const SpatialTransform b = registerImages(c.fixed, c.moving, o, {});
  o.threads = 1;
  const SpatialTransform one = registerImages(c.fixed, c.moving, o, {});
  for (const SpatialTransform* t : {&b, &one}) {
    EXPECT_EQ(std::memcmp(&a.affine, &t->affine, sizeof(glm::dmat4)), 0);
    ASSERT_EQ(a.field.count(), t->field.count());
    EXPECT_EQ(std::memcmp(a.field.u.data(), t->field.u.data(), a.field.count() * sizeof(glm::vec3)),
              0);
  }
  EXPECT_GT(report.affineSeconds, 0.0);
  EXPECT_GT(report.deformableSeconds, 0.0);
  EXPECT_FALSE(report.levels.empty());
  // The affine part undoes the lattice shift.
  EXPECT_LT(glm::length(glm::dvec3(a.affine[3]) - glm::dvec3(1.5, -1.0, 0.5)), 1.0);
  const double before =
      meanSquaredDifference(c.fixed, c.moving, SpatialTransform{glm::dmat4(1.0), {}});
  const double after = meanSquaredDifference(c.fixed, c.moving, a);
  record("register_mse_before", before);
  record("register_mse_after", after);
  EXPECT_LT(after, 0.2 * before);
}

// registerImages normalises each image by robust percentiles, not its range: one hot voxel
// (a metal artefact, a spike) must not dim the whole image for Demons.
TEST(RegisterImages, OneHotVoxelDoesNotDerailDemons) {
  DemonsCase c(32, 2.0);
  c.moving.at(1, 1, 1) = 100.0f * *std::max_element(c.moving.v.begin(), c.moving.v.end());
  RegistrationOptions o;
  o.method = RegistrationMethod::Demons;
  o.affine = false;
  const SpatialTransform t = registerImages(c.fixed, c.moving, o, {});
  const double initial = c.meanError(DisplacementField{});
  const double error = c.meanError(t.field);
  record("hot_voxel_epe_voxels", error);
  EXPECT_LT(error, 0.5 * initial) << "initial " << initial << " voxels";
}

}  // namespace
}  // namespace easel
