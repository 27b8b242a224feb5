#include "classify/registration/demons.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "classify/parallel_for.h"
#include "classify/registration/registration_grid.h"
#include "data/error.h"

namespace easel {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kDefaultIterations = 40;

std::string dimsText(const std::array<int, 3>& d) {
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
}

void requireImage(const ScalarGrid& g, const char* what) {
  if (g.dims[0] <= 0 || g.dims[1] <= 0 || g.dims[2] <= 0 ||
      g.v.size() != std::size_t(g.dims[0]) * std::size_t(g.dims[1]) * std::size_t(g.dims[2]))
    throw Error(std::string("demonsRegistration: the ") + what + " image is empty (dims " +
                dimsText(g.dims) + ", " + std::to_string(g.v.size()) + " values)");
}

bool sameMatrix(const glm::dmat4& a, const glm::dmat4& b) {
  double scale = 1.0, diff = 0.0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      scale = std::max(scale, std::abs(a[c][r]));
      diff = std::max(diff, std::abs(a[c][r] - b[c][r]));
    }
  return diff <= 1e-9 * scale;
}

void requireOption(bool ok, const std::string& what) {
  if (!ok) throw Error("demonsRegistration: " + what);
}

}  // namespace

DisplacementField demonsRegistration(const ScalarGrid& fixed, const ScalarGrid& movingOnFixed,
                                     const DemonsOptions& options, const Progress& progress,
                                     std::vector<RegistrationLevel>* levels) {
  requireImage(fixed, "fixed");
  requireImage(movingOnFixed, "moving");
  if (fixed.dims != movingOnFixed.dims ||
      !sameMatrix(fixed.voxelToWorld, movingOnFixed.voxelToWorld))
    throw Error("demonsRegistration: the moving image (" + dimsText(movingOnFixed.dims) +
                ") is not on the fixed image's lattice (" + dimsText(fixed.dims) +
                "); resample it first");
  requireOption(options.levels >= 0, "levels must be >= 0, got " + std::to_string(options.levels));
  requireOption(options.iterations >= 0,
                "iterations must be >= 0, got " + std::to_string(options.iterations));
  requireOption(
      std::isfinite(options.fluidSigma) && options.fluidSigma >= 0.0,
      "fluidSigma must be a finite number >= 0, got " + std::to_string(options.fluidSigma));
  requireOption(
      std::isfinite(options.diffusionSigma) && options.diffusionSigma >= 0.0,
      "diffusionSigma must be a finite number >= 0, got " + std::to_string(options.diffusionSigma));
  requireOption(std::isfinite(options.maxStep) && options.maxStep > 0.0,
                "maxStep must be a finite number > 0, got " + std::to_string(options.maxStep));

  const int threads = options.threads;
  const int count = pyramidLevels(fixed.dims, options.levels);
  const int iterations = options.iterations > 0 ? options.iterations : kDefaultIterations;
  const std::vector<ScalarGrid> fixedLevels = imagePyramid(fixed, count, threads);
  const std::vector<ScalarGrid> movingLevels = imagePyramid(movingOnFixed, count, threads);

  // Progress in voxel-iterations, so the fine level's share matches its cost.
  double totalWork = 0.0, doneWork = 0.0;
  for (const ScalarGrid& g : fixedLevels) totalWork += double(g.count()) * iterations;

  if (levels) levels->clear();
  DisplacementField u;
  for (int level = count - 1; level >= 0; --level) {
    const auto start = Clock::now();
    const ScalarGrid& f = fixedLevels[std::size_t(level)];
    const ScalarGrid& m = movingLevels[std::size_t(level)];
    u = u.u.empty() ? zeroField(f.dims, f.voxelToWorld)
                    : resampleField(u, f.dims, f.voxelToWorld, threads);
    const std::vector<glm::vec3> gradFixed = worldGradient(f, threads);
    // Points pulled from outside the moving image read its background.
    const float outside = *std::min_element(m.v.begin(), m.v.end());
    const glm::dvec3 spacing = f.spacing();
    double minSpacing = 0.0;
    for (int a = 0; a < 3; ++a)
      if (f.dims[a] > 1 && (minSpacing == 0.0 || spacing[a] < minSpacing)) minSpacing = spacing[a];
    if (minSpacing == 0.0) minSpacing = std::min({spacing.x, spacing.y, spacing.z});
    // |du| <= s / 2, the bound of the normalised force.
    const double s = 2.0 * options.maxStep * minSpacing;
    const double inv2 = 1.0 / (s * s);
    DisplacementField du = zeroField(f.dims, f.voxelToWorld);
    const glm::dvec3 fluid(options.fluidSigma), diffusion(options.diffusionSigma);
    const std::array<int, 3> d = f.dims;
    const double levelWork = double(f.count());

    for (int it = 0; it < iterations; ++it) {
      progress.checkCancel();
      const ScalarGrid warped = warpByField(m, u, outside, threads);
      const std::vector<glm::vec3> gradWarped = worldGradient(warped, threads);
      parallelFor(d[2], threads, [&](int k) {
        const std::size_t begin = std::size_t(k) * std::size_t(d[0]) * std::size_t(d[1]);
        const std::size_t end = begin + std::size_t(d[0]) * std::size_t(d[1]);
        for (std::size_t n = begin; n < end; ++n) {
          const double diff = double(warped.v[n]) - double(f.v[n]);
          glm::vec3 step(0.0f);
          if (diff != 0.0) {
            const glm::dvec3 j = 0.5 * (glm::dvec3(gradFixed[n]) + glm::dvec3(gradWarped[n]));
            const double denominator = glm::dot(j, j) + diff * diff * inv2;
            // The denominator is >= diff^2 / s^2 > 0 here, but an underflow must not divide
            // by zero.
            if (denominator > 0.0 && std::isfinite(denominator))
              step = glm::vec3(-diff / denominator * j);
          }
          du.u[n] = step;
        }
      });
      gaussianSmooth(du, fluid, threads);
      for (std::size_t n = 0; n < u.u.size(); ++n) u.u[n] += du.u[n];
      gaussianSmooth(u, diffusion, threads);
      doneWork += levelWork;
      progress(doneWork / totalWork, "demons");
    }
    if (levels) {
      RegistrationLevel r;
      r.dims = f.dims;
      r.iterations = iterations;
      r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      levels->push_back(r);  // coarse to fine: coarsest first
    }
  }
  return u;
}

}  // namespace easel
