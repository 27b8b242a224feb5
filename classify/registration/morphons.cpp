#include "classify/registration/morphons.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "classify/parallel_for.h"
#include "classify/registration/quadrature_filters.h"
#include "classify/registration/registration_grid.h"
#include "data/error.h"

namespace easel {

namespace {

// Below this a certainty (or a sum of them) counts as none: 0/0 must give a zero update.
constexpr double kTiny = 1e-30;

void checkInputs(const ScalarGrid& fixed, const ScalarGrid& moving, const MorphonsOptions& o) {
  const auto n = [](const ScalarGrid& g) {
    return std::size_t(std::max(g.dims[0], 0)) * std::size_t(std::max(g.dims[1], 0)) *
           std::size_t(std::max(g.dims[2], 0));
  };
  if (fixed.dims[0] <= 0 || fixed.dims[1] <= 0 || fixed.dims[2] <= 0 || fixed.v.size() != n(fixed))
    throw Error(
        "morphonsRegistration: the fixed image is empty or its dims do not match its values");
  if (moving.dims != fixed.dims || moving.v.size() != n(moving))
    throw Error("morphonsRegistration: the moving image is not on the fixed image's lattice");
  for (const ScalarGrid* g : {&fixed, &moving})
    for (float x : g->v)
      if (!std::isfinite(x))
        throw Error(std::string("morphonsRegistration: the ") + (g == &fixed ? "fixed" : "moving") +
                    " image has non-finite values");
  if (o.iterations < 0 || o.levels < 0)
    throw Error("morphonsRegistration: levels and iterations must be >= 0");
  for (double s : {o.certaintySigma, o.fieldSigma, o.filterSigma})
    if (!(s >= 0.0) || !std::isfinite(s))
      throw Error("morphonsRegistration: sigmas must be >= 0 and finite");
  if (!(o.maxStep > 0.0) || !std::isfinite(o.maxStep))
    throw Error("morphonsRegistration: maxStep must be positive and finite");
  if (!(o.omega > 0.0 && o.omega < M_PI))
    throw Error("morphonsRegistration: omega must lie in (0, pi) rad/voxel");
}

// Sigma per axis, none along axes of one voxel (2D grids).
glm::dvec3 sigmas(const std::array<int, 3>& d, double s) {
  return {d[0] > 1 ? s : 0.0, d[1] > 1 ? s : 0.0, d[2] > 1 ? s : 0.0};
}

// Normalised convolution of a vector field in place: u <- G(c u) / G(c); returns G(c). Where
// G(c) is (near) zero u keeps its value.
std::vector<float> normalisedConvolution(std::vector<glm::vec3>& u, const std::vector<float>& c,
                                         const ScalarGrid& lattice, double sigma, int threads) {
  if (!(sigma > 0.0)) return c;
  DisplacementField cu;
  cu.dims = lattice.dims;
  cu.voxelToWorld = lattice.voxelToWorld;
  cu.u.resize(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) cu.u[i] = c[i] * u[i];
  ScalarGrid cg;
  cg.dims = lattice.dims;
  cg.voxelToWorld = lattice.voxelToWorld;
  cg.v = c;
  const glm::dvec3 s = sigmas(lattice.dims, sigma);
  gaussianSmooth(cu, s, threads);
  cg = gaussianSmooth(cg, s, threads);
  for (std::size_t i = 0; i < u.size(); ++i)
    if (double(cg.v[i]) > kTiny) u[i] = cu.u[i] / cg.v[i];
  return std::move(cg.v);
}

// The sampling field for warpByField: u with q + u clamped into the lattice (world mm), so the
// warped image extends its edges as the filters' clamped borders do, instead of a constant that
// would put a phase edge along the border.
DisplacementField samplingField(const std::vector<glm::vec3>& u, const ScalarGrid& lattice,
                                int threads) {
  DisplacementField f;
  f.dims = lattice.dims;
  f.voxelToWorld = lattice.voxelToWorld;
  f.u.resize(u.size());
  const glm::dmat3 toWorld(lattice.voxelToWorld);
  const std::array<int, 3> d = lattice.dims;
  parallelFor(d[2], threads, [&](int k) {
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const std::size_t n = lattice.index(i, j, k);
        const glm::dvec3 q(i, j, k);
        glm::dvec3 p = q + glm::dvec3(u[n]);
        for (int a = 0; a < 3; ++a) p[a] = std::clamp(p[a], 0.0, double(d[std::size_t(a)] - 1));
        f.u[n] = glm::vec3(toWorld * (p - q));
      }
  });
  return f;
}

struct Increment {
  std::vector<glm::vec3> d;  // index voxels
  std::vector<float> c;      // trace of the certainty tensor
};

// Steps 2-3 of the header: the per-voxel least-squares increment from the phase differences.
Increment phaseIncrement(const QuadratureResponses& qf, const QuadratureResponses& qm,
                         const std::array<int, 3>& dims, double maxStep, int threads) {
  const std::size_t count = qf.q[0].count();
  Increment out;
  out.d.assign(count, glm::vec3(0.0f));
  out.c.assign(count, 0.0f);
  const std::size_t slice = std::size_t(dims[0]) * std::size_t(dims[1]);
  const double invOmega = 1.0 / qf.omega;
  parallelFor(dims[2], threads, [&](int k) {
    for (std::size_t n = std::size_t(k) * slice; n < std::size_t(k + 1) * slice; ++n) {
      // T = sum c_k n_k n_k^T (xx, yy, zz, xy, xz, yz), b = sum c_k (dphi_k / omega) n_k.
      double t[6] = {0, 0, 0, 0, 0, 0};
      glm::dvec3 b(0.0);
      for (std::size_t f = 0; f < 6; ++f) {
        const double fr = qf.q[f].re[n], fi = qf.q[f].im[n];
        const double mr = qm.q[f].re[n], mi = qm.q[f].im[n];
        const double pr = fr * mr + fi * mi, pi = fi * mr - fr * mi;  // q_f conj(q_m)
        const double mag = std::sqrt(pr * pr + pi * pi);
        if (!(mag > kTiny)) continue;
        // sqrt(|q_f||q_m|) cos^2(dphi / 2), with cos^2(x / 2) = (1 + cos x) / 2.
        const double ck = std::sqrt(mag) * 0.5 * (1.0 + pr / mag);
        if (!(ck > 0.0)) continue;
        const double v = std::atan2(pi, pr) * invOmega;
        const glm::dvec3& dir = qf.directions[f];
        t[0] += ck * dir.x * dir.x;
        t[1] += ck * dir.y * dir.y;
        t[2] += ck * dir.z * dir.z;
        t[3] += ck * dir.x * dir.y;
        t[4] += ck * dir.x * dir.z;
        t[5] += ck * dir.y * dir.z;
        b += ck * v * dir;
      }
      const double trace = t[0] + t[1] + t[2];
      if (!(trace > kTiny) || !std::isfinite(trace)) continue;
      // A grid of one voxel along an axis cannot move along it: solve for the other axes only.
      if (dims[0] == 1) t[0] = trace, t[3] = t[4] = 0.0, b.x = 0.0;
      if (dims[1] == 1) t[1] = trace, t[3] = t[5] = 0.0, b.y = 0.0;
      if (dims[2] == 1) t[2] = trace, t[4] = t[5] = 0.0, b.z = 0.0;
      // A little Tikhonov damping keeps near-rank-deficient tensors (a single strong
      // direction) from amplifying noise along the directions they do not see.
      const double lambda = 1e-3 * trace;
      const double a00 = t[0] + lambda, a11 = t[1] + lambda, a22 = t[2] + lambda;
      const double a01 = t[3], a02 = t[4], a12 = t[5];
      const double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22,
                   c02 = a01 * a12 - a02 * a11;
      const double det = a00 * c00 + a01 * c01 + a02 * c02;
      if (!(det > kTiny) || !std::isfinite(det)) continue;
      const double c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12,
                   c22 = a00 * a11 - a01 * a01;
      glm::dvec3 d((c00 * b.x + c01 * b.y + c02 * b.z) / det,
                   (c01 * b.x + c11 * b.y + c12 * b.z) / det,
                   (c02 * b.x + c12 * b.y + c22 * b.z) / det);
      const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
      if (!std::isfinite(len)) continue;
      if (len > maxStep) d *= maxStep / len;
      out.d[n] = glm::vec3(d);
      out.c[n] = float(trace);
    }
  });
  return out;
}

}  // namespace

DisplacementField morphonsRegistration(const ScalarGrid& fixed, const ScalarGrid& movingOnFixed,
                                       const MorphonsOptions& options, const Progress& progress,
                                       std::vector<RegistrationLevel>* levels) {
  checkInputs(fixed, movingOnFixed, options);
  const int threads = options.threads;
  const int iterations = options.iterations > 0 ? options.iterations : 10;
  const int count = pyramidLevels(fixed.dims, options.levels);
  progress.checkCancel();
  progress(0.0, "morphons");
  const std::vector<ScalarGrid> fixedPyramid = imagePyramid(fixed, count, threads);
  const std::vector<ScalarGrid> movingPyramid = imagePyramid(movingOnFixed, count, threads);
  QuadratureFilterParams params;
  params.omega = options.omega;
  params.sigma = options.filterSigma;

  // Progress counts voxel-iterations, so the fine level weighs what it costs.
  double totalWork = 0.0, doneWork = 0.0;
  for (const ScalarGrid& g : fixedPyramid) totalWork += double(g.count()) * iterations;
  if (levels) levels->clear();

  DisplacementField world;  // the previous level's field, world mm; empty: zero
  for (int level = count - 1; level >= 0; --level) {
    const auto start = std::chrono::steady_clock::now();
    const ScalarGrid& f = fixedPyramid[std::size_t(level)];
    const ScalarGrid& m = movingPyramid[std::size_t(level)];
    const glm::dmat3 toWorld(f.voxelToWorld);
    const glm::dmat3 toIndex = glm::inverse(toWorld);
    const std::string stage = "morphons level " + std::to_string(count - level) + "/" +
                              std::to_string(count) + " (" + std::to_string(f.dims[0]) + "x" +
                              std::to_string(f.dims[1]) + "x" + std::to_string(f.dims[2]) + ")";

    std::vector<glm::vec3> u(f.count(), glm::vec3(0.0f));  // index voxels of this level
    if (!world.u.empty()) {
      const DisplacementField up = resampleField(world, f.dims, f.voxelToWorld, threads);
      for (std::size_t i = 0; i < u.size(); ++i) u[i] = glm::vec3(toIndex * glm::dvec3(up.u[i]));
    }
    std::vector<float> certainty(f.count(), 0.0f);
    progress.checkCancel();
    const QuadratureResponses qf = quadratureFilter(f, params, threads);

    for (int it = 0; it < iterations; ++it) {
      progress.checkCancel();
      const ScalarGrid warped = warpByField(m, samplingField(u, f, threads), 0.0f, threads);
      const QuadratureResponses qm = quadratureFilter(warped, params, threads);
      Increment inc = phaseIncrement(qf, qm, f.dims, options.maxStep, threads);
      const std::vector<float> c =
          normalisedConvolution(inc.d, inc.c, f, options.certaintySigma, threads);
      for (std::size_t i = 0; i < u.size(); ++i) {
        const double ca = certainty[i], cn = c[i];
        const double sum = ca + cn;
        if (!(sum > kTiny)) continue;
        u[i] += float(cn / sum) * inc.d[i];
        certainty[i] = float((ca * ca + cn * cn) / sum);
      }
      // The floor lets regions the filters never see follow their neighbours (a plain Gaussian
      // there) rather than keep whatever the pyramid handed down.
      double mean = 0.0;
      for (float x : certainty) mean += x;
      mean /= double(certainty.size());
      std::vector<float> weight(certainty);
      for (float& w : weight) w += float(1e-3 * mean);
      normalisedConvolution(u, weight, f, options.fieldSigma, threads);
      doneWork += double(f.count());
      progress(doneWork / totalWork, stage);
    }

    world = zeroField(f.dims, f.voxelToWorld);
    for (std::size_t i = 0; i < u.size(); ++i) world.u[i] = glm::vec3(toWorld * glm::dvec3(u[i]));
    if (levels) {
      RegistrationLevel r;
      r.dims = f.dims;
      r.iterations = iterations;
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      levels->insert(levels->end(), r);
    }
  }
  return world;
}

}  // namespace easel
