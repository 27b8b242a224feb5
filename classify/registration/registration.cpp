#include "classify/registration/registration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "classify/registration/affine_alignment.h"
#include "classify/registration/demons.h"
#include "classify/registration/morphons.h"
#include "classify/registration/registration_grid.h"
#include "data/error.h"
#include "data/statistics.h"

namespace easel {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void validate(const ScalarGrid& g, const char* what) {
  const std::size_t expected =
      g.dims[0] > 0 && g.dims[1] > 0 && g.dims[2] > 0
          ? std::size_t(g.dims[0]) * std::size_t(g.dims[1]) * std::size_t(g.dims[2])
          : 0;
  const std::string dims =
      std::to_string(g.dims[0]) + "x" + std::to_string(g.dims[1]) + "x" + std::to_string(g.dims[2]);
  if (expected == 0 || g.v.empty())
    throw Error(std::string("registerImages: the ") + what + " image is empty (dims " + dims + ")");
  if (g.v.size() != expected)
    throw Error(std::string("registerImages: the ") + what + " image has " +
                std::to_string(g.v.size()) + " values for dims " + dims);
  std::size_t bad = 0, first = 0;
  for (std::size_t n = 0; n < g.v.size(); ++n)
    if (!std::isfinite(g.v[n]) && bad++ == 0) first = n;
  if (bad > 0) {
    const std::size_t nx = std::size_t(g.dims[0]), nxy = nx * std::size_t(g.dims[1]);
    throw Error(std::string("registerImages: the ") + what + " image has " + std::to_string(bad) +
                " non-finite voxels (NaN or Inf), the first at (" + std::to_string(first % nx) +
                ", " + std::to_string((first % nxy) / nx) + ", " + std::to_string(first / nxy) +
                "); replace them first (physicalValues does, with the background value)");
  }
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(g.voxelToWorld[c][r]))
        throw Error(std::string("registerImages: the ") + what +
                    " image's voxelToWorld is not finite");
  if (std::abs(glm::determinant(glm::dmat3(g.voxelToWorld))) < 1e-12)
    throw Error(std::string("registerImages: the ") + what +
                " image's voxelToWorld is singular (a zero spacing or parallel axes)");
}

// Each image mapped linearly, its background (1st percentile) to 0 and the 95th percentile of
// its foreground (the voxels above a twentieth of the robust range) to 1, values outside kept:
// Demons compares like with like but still sees any non-linear contrast difference (histogram
// matching would hide it). Not the range: the brightest voxels are single peaks that one
// resampling blurs, and a moving image normalised by its maximum comes out a few percent
// brighter than the fixed one everywhere, which Demons answers by moving every edge. A constant
// image becomes 0.
ScalarGrid normalised(const ScalarGrid& g) {
  ScalarGrid out = g;
  // A strided subset is enough for percentiles and bounds the copy on large grids.
  const std::size_t stride = std::max<std::size_t>(1, g.v.size() / (std::size_t(1) << 22));
  std::vector<float> sample;
  sample.reserve(g.v.size() / stride + 1);
  for (std::size_t n = 0; n < g.v.size(); n += stride) sample.push_back(g.v[n]);
  const double lo = percentileInPlace(sample, 0.01);
  // The foreground's threshold from the 99th percentile, not the maximum: a single spike must
  // not leave only itself above it.
  const double cut = lo + 0.05 * (percentileInPlace(sample, 0.99) - lo);
  std::vector<float> foreground;
  for (float x : sample)
    if (x > cut) foreground.push_back(x);
  const double hi = foreground.empty() ? *std::max_element(sample.begin(), sample.end())
                                       : percentileInPlace(foreground, 0.95);
  const double scale = hi > lo ? 1.0 / (hi - lo) : 0.0;
  for (float& x : out.v) x = float((double(x) - lo) * scale);
  return out;
}

// progress over [begin, end) of the whole.
Progress subRange(const Progress& progress, double begin, double end) {
  Progress p;
  p.cancel = progress.cancel;
  if (progress.report)
    p.report = [&progress, begin, end](double fraction, const std::string& stage) {
      progress(begin + (end - begin) * std::clamp(fraction, 0.0, 1.0), stage);
    };
  return p;
}

}  // namespace

RegistrationMethod parseRegistrationMethod(const std::string& name) {
  if (const auto m = registrationMethodFromName(name)) return *m;
  throw Error("unknown registration method '" + name + "' (expected one of: demons, morphons)");
}

SpatialTransform registerImages(const ScalarGrid& fixed, const ScalarGrid& moving,
                                const RegistrationOptions& options, const Progress& progress,
                                RegistrationReport* report) {
  validate(fixed, "fixed");
  validate(moving, "moving");
  if (options.levels < 0)
    throw Error("registerImages: levels must be >= 0, got " + std::to_string(options.levels));
  if (options.iterations < 0)
    throw Error("registerImages: iterations must be >= 0, got " +
                std::to_string(options.iterations));
  if (report) *report = RegistrationReport{};
  progress.checkCancel();

  const ScalarGrid f = normalised(fixed), m = normalised(moving);
  const double affineShare = options.affine ? (options.deformable ? 0.15 : 1.0) : 0.0;

  SpatialTransform result;
  const auto affineStart = Clock::now();
  if (options.affine) {
    const glm::dmat4 start = momentsAlignment(f, m);
    MutualInformationOptions mi;
    mi.threads = options.threads;
    result.affine =
        mutualInformationAlignment(f, m, start, mi, subRange(progress, 0.0, affineShare));
  }
  if (report) report->affineSeconds = secondsSince(affineStart);
  if (!options.deformable) {
    progress(1.0, "registration");
    return result;
  }

  const auto deformableStart = Clock::now();
  // Outside the moving image: 0, its normalised minimum, the background.
  const ScalarGrid movingOnFixed = resample(m, SpatialTransform{result.affine, {}}, fixed.dims,
                                            fixed.voxelToWorld, 0.0f, options.threads);
  const Progress rest = subRange(progress, affineShare, 1.0);
  std::vector<RegistrationLevel>* levels = report ? &report->levels : nullptr;
  switch (options.method) {
    case RegistrationMethod::Demons: {
      DemonsOptions d;
      d.levels = options.levels;
      d.iterations = options.iterations;
      d.threads = options.threads;
      result.field = demonsRegistration(f, movingOnFixed, d, rest, levels);
      break;
    }
    case RegistrationMethod::Morphons: {
      MorphonsOptions mo;
      mo.levels = options.levels;
      mo.iterations = options.iterations;
      mo.threads = options.threads;
      result.field = morphonsRegistration(f, movingOnFixed, mo, rest, levels);
      break;
    }
  }
  if (report) report->deformableSeconds = secondsSince(deformableStart);
  progress(1.0, "registration");
  return result;
}

}  // namespace easel
