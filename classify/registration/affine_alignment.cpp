#include "classify/registration/affine_alignment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "classify/parallel_for.h"
#include "classify/registration/registration_grid.h"
#include "data/error.h"
#include "data/statistics.h"
#include "data/trilinear.h"

namespace easel {

namespace {

bool isEmpty(const ScalarGrid& g) {
  return g.dims[0] <= 0 || g.dims[1] <= 0 || g.dims[2] <= 0 ||
         g.v.size() != std::size_t(g.dims[0]) * std::size_t(g.dims[1]) * std::size_t(g.dims[2]);
}

void requireImage(const ScalarGrid& g, const char* what, const char* where) {
  if (isEmpty(g))
    throw Error(std::string(where) + ": the " + what + " image is empty (dims " +
                std::to_string(g.dims[0]) + "x" + std::to_string(g.dims[1]) + "x" +
                std::to_string(g.dims[2]) + ", " + std::to_string(g.v.size()) + " values)");
}

glm::dvec3 worldOf(const glm::dmat4& m, double i, double j, double k) {
  return glm::dvec3(m * glm::dvec4(i, j, k, 1.0));
}

// Cyclic Jacobi: accurate for any symmetric 3x3 and robust to repeated eigenvalues, which the
// closed form of symmetricEigenvalues is too but without eigenvectors. Ascending eigenvalues,
// eigenvectors in the columns of `vectors`.
void symmetricEigen(const glm::dmat3& s, glm::dvec3& values, glm::dmat3& vectors) {
  double a[3][3];
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a[r][c] = 0.5 * (s[c][r] + s[r][c]);
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-30 * diag || off == 0.0) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1.0 / std::sqrt(t * t + 1), sn = t * c;
        for (int k = 0; k < 3; ++k) {  // columns p, q of a * J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - sn * akq;
          a[k][q] = sn * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // rows p, q of J^T * a
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - sn * aqk;
          a[q][k] = sn * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - sn * vkq;
          v[k][q] = sn * vkp + c * vkq;
        }
      }
  }
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int x, int y) { return a[x][x] < a[y][y]; });
  for (int n = 0; n < 3; ++n) {
    values[n] = a[order[n]][order[n]];
    for (int r = 0; r < 3; ++r) vectors[n][r] = v[r][order[n]];
  }
}

struct Moments {
  glm::dvec3 centroid{0.0};
  glm::dmat3 covariance{0.0};
};

// Foreground centroid and covariance in world mm. With no foreground (a constant image) every
// voxel counts alike, so the grid's box stands in for the object.
Moments foregroundMoments(const ScalarGrid& g) {
  const auto [lo, hi] = std::minmax_element(g.v.begin(), g.v.end());
  const double vmin = *lo, range = double(*hi) - vmin;
  const double threshold = vmin + 0.1 * range;
  const bool uniform = !(range > 0.0);
  // Per slice sums in double, combined in slice order: the same result for any thread count.
  struct Sums {
    double w = 0;
    glm::dvec3 s{0.0};
    glm::dmat3 ss{0.0};
  };
  std::vector<Sums> slices(std::size_t(g.dims[2]));
  // Coordinates about the grid's centre keep the second moments well conditioned.
  const glm::dvec3 centre =
      worldOf(g.voxelToWorld, 0.5 * (g.dims[0] - 1), 0.5 * (g.dims[1] - 1), 0.5 * (g.dims[2] - 1));
  parallelFor(g.dims[2], 0, [&](int k) {
    Sums sum;
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const double value = g.at(i, j, k);
        double w = 1.0;
        if (!uniform) {
          if (!(value > threshold)) continue;
          w = value - vmin;
        }
        const glm::dvec3 p = worldOf(g.voxelToWorld, i, j, k) - centre;
        sum.w += w;
        sum.s += w * p;
        sum.ss += w * glm::outerProduct(p, p);
      }
    slices[std::size_t(k)] = sum;
  });
  Sums total;
  for (const Sums& s : slices) {
    total.w += s.w;
    total.s += s.s;
    total.ss += s.ss;
  }
  Moments m;
  const glm::dvec3 mean = total.s / total.w;
  m.centroid = centre + mean;
  m.covariance = total.ss / total.w - glm::outerProduct(mean, mean);
  return m;
}

// Eigenvalues floored so that a flat object (a single slice) pairs its zero axis with the other
// image's and gets a ratio of one instead of 0/0.
glm::dvec3 floored(glm::dvec3 l) {
  const double floor = std::max(1e-12, 1e-6 * std::max(l[2], 0.0));
  for (int n = 0; n < 3; ++n) l[n] = std::max(l[n], floor);
  return l;
}

glm::dmat3 symmetricPower(const glm::dvec3& l, const glm::dmat3& v, double power) {
  glm::dmat3 d(0.0);
  for (int n = 0; n < 3; ++n) d[n][n] = std::pow(l[n], power);
  return v * d * glm::transpose(v);
}

bool wellSeparated(const glm::dvec3& l) { return l[1] > 1.05 * l[0] && l[2] > 1.05 * l[1]; }

glm::dmat4 withTranslation(const glm::dmat3& a, const glm::dvec3& from, const glm::dvec3& to) {
  glm::dmat4 m(a);
  const glm::dvec3 t = to - a * from;
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

// --- mutual information ---------------------------------------------------------------------

// splitmix64: a fixed, portable sequence (std distributions differ between libraries).
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
};

// The histogram's value range: the 0.1th and 99.9th percentiles (values beyond fall in the end
// bins), so that a few extreme voxels (a spike, metal) do not squeeze everything else into a
// handful of bins.
std::pair<double, double> histogramRange(std::vector<float> v) {
  if (v.empty()) return {0.0, 0.0};
  double lo = percentileInPlace(v, 0.001), hi = percentileInPlace(v, 0.999);
  if (!(hi > lo)) {
    const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
    lo = *mn;
    hi = *mx;
  }
  return {lo, hi};
}

constexpr int kChunks = 16;  // histogram partial sums, independent of the thread count

// The fixed side of the histogram: sample points (world) and their bins.
struct Samples {
  std::vector<glm::dvec3> world;
  std::vector<int> bin;  // in [0, bins - 1]
};

Samples drawSamples(const ScalarGrid& fixed, int bins, int count) {
  const std::size_t n = fixed.count();
  std::vector<std::uint32_t> chosen(n);
  for (std::size_t i = 0; i < n; ++i) chosen[i] = std::uint32_t(i);
  std::size_t take = n;
  if (count > 0 && std::size_t(count) < n) {
    take = std::size_t(count);
    SplitMix rng{0x5EED0F1A11C0FFEEull};
    for (std::size_t i = 0; i < take; ++i) {
      const std::size_t j = i + std::size_t(rng.next() % std::uint64_t(n - i));
      std::swap(chosen[i], chosen[j]);
    }
    chosen.resize(take);
    // Memory order, for the cache; the set, not the order, is what the seed fixes.
    std::sort(chosen.begin(), chosen.end());
  }
  // Each point jittered within its voxel and the fixed image interpolated there as the moving
  // one is: on the voxel centres alone, only transforms on the moving lattice would read
  // unblurred values, and the measure would favour them (the grid artefact of MI).
  SplitMix jitter{0x0DDBA11CAFEF00Dull};
  auto offset = [&](int axis) {
    if (fixed.dims[axis] == 1) return 0.0;
    return double(jitter.next() >> 11) / double(1ull << 53) - 0.5;
  };
  const std::size_t nx = std::size_t(fixed.dims[0]), nxy = nx * std::size_t(fixed.dims[1]);
  std::vector<glm::dvec3> index;
  std::vector<double> value;
  index.reserve(take);
  value.reserve(take);
  for (std::uint32_t c : chosen) {
    const std::size_t k = c / nxy, j = (c % nxy) / nx, i = c % nx;
    // One statement per axis: the order of a call's arguments is unspecified.
    glm::dvec3 q{double(i), double(j), double(k)};
    q.x += offset(0);
    q.y += offset(1);
    q.z += offset(2);
    index.push_back(q);
    value.push_back(
        trilinearClamped(fixed.dims, q, [&](int a, int b, int d) { return fixed.at(a, b, d); }));
  }
  const auto [lo, hi] = histogramRange(std::vector<float>(value.begin(), value.end()));
  const double scale = hi > lo ? double(bins - 1) / (hi - lo) : 0.0;
  Samples s;
  s.world.reserve(take);
  s.bin.reserve(take);
  for (std::size_t n2 = 0; n2 < index.size(); ++n2) {
    s.world.push_back(worldOf(fixed.voxelToWorld, index[n2].x, index[n2].y, index[n2].z));
    s.bin.push_back(int(std::lround(std::clamp((value[n2] - lo) * scale, 0.0, double(bins - 1)))));
  }
  return s;
}

class MutualInformation {
 public:
  MutualInformation(const Samples& samples, const ScalarGrid& moving, int bins, int threads,
                    bool normalized)
      : samples_(samples),
        moving_(moving),
        bins_(bins),
        threads_(threads),
        normalized_(normalized) {
    const auto [lo, hi] = histogramRange(moving.v);
    movingMin_ = lo;
    movingScale_ = hi > lo ? double(bins - 1) / (hi - lo) : 0.0;
    worldToIndex_ = glm::inverse(moving.voxelToWorld);
  }

  // Minus infinity when under a tenth of the samples land in the moving image: no overlap to
  // measure, and the search must not drift there.
  double operator()(const glm::dmat4& fixedToMoving) const {
    const int fb = bins_, mb = bins_ + 1;
    std::vector<double> joint(std::size_t(kChunks) * std::size_t(fb * mb), 0.0);
    std::array<std::size_t, kChunks> inside{};
    const glm::dmat4 toIndex = worldToIndex_ * fixedToMoving;
    const std::size_t n = samples_.world.size();
    const std::array<int, 3>& d = moving_.dims;
    parallelFor(kChunks, threads_, [&](int chunk) {
      double* h = joint.data() + std::size_t(chunk) * std::size_t(fb * mb);
      const std::size_t begin = n * std::size_t(chunk) / kChunks;
      const std::size_t end = n * std::size_t(chunk + 1) / kChunks;
      std::size_t in = 0;
      for (std::size_t s = begin; s < end; ++s) {
        const glm::dvec3 q = glm::dvec3(toIndex * glm::dvec4(samples_.world[s], 1.0));
        // Every sample counts, those outside reading the moving image's edge (its background):
        // leaving them out would let the measure grow by pushing the fixed background out of the
        // overlap, which raises the fixed entropy (the overlap bias of MI).
        if (q.x >= -0.5 && q.y >= -0.5 && q.z >= -0.5 && q.x <= d[0] - 0.5 && q.y <= d[1] - 0.5 &&
            q.z <= d[2] - 0.5)
          ++in;
        const double value = trilinear(q);
        const double xm = std::clamp((value - movingMin_) * movingScale_, 0.0, double(bins_ - 1));
        // A linear window on the moving side keeps the measure continuous in the parameters;
        // wider windows (Mattes' cubic B-spline) bias it towards magnifying the moving image
        // when the images are mostly flat regions, as a noise-free template is.
        const int m0 = std::min(int(xm), bins_ - 1);
        const double t = xm - m0;
        double* cell = h + std::size_t(samples_.bin[s]) * std::size_t(mb) + std::size_t(m0);
        cell[0] += 1.0 - t;
        cell[1] += t;
      }
      inside[std::size_t(chunk)] = in;
    });
    std::size_t in = 0;
    for (std::size_t c : inside) in += c;
    if (in == 0 || in * 10 < n) return -std::numeric_limits<double>::infinity();
    std::vector<double> p(std::size_t(fb * mb), 0.0);
    for (int c = 0; c < kChunks; ++c)
      for (std::size_t i = 0; i < p.size(); ++i) p[i] += joint[std::size_t(c) * p.size() + i];
    double total = 0.0;
    for (double x : p) total += x;
    std::vector<double> pf(std::size_t(fb), 0.0), pm(std::size_t(mb), 0.0);
    for (int a = 0; a < fb; ++a)
      for (int b = 0; b < mb; ++b) {
        const double x = p[std::size_t(a * mb + b)];
        pf[std::size_t(a)] += x;
        pm[std::size_t(b)] += x;
      }
    auto entropy = [&](const std::vector<double>& q) {
      double h = 0.0;
      for (double x : q)
        if (x > 0.0) h -= x / total * std::log(x / total);
      return h;
    };
    const double hf = entropy(pf), hm = entropy(pm), hfm = entropy(p);
    if (normalized_) return hfm > 0.0 ? (hf + hm) / hfm : 2.0;
    return hf + hm - hfm;
  }

 private:
  double trilinear(const glm::dvec3& q) const {
    const std::array<int, 3>& d = moving_.dims;
    int i0[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
      const double c = std::clamp(q[a], 0.0, double(d[a] - 1));
      i0[a] = std::min(int(c), std::max(d[a] - 2, 0));
      f[a] = c - i0[a];
    }
    const int i1 = std::min(i0[0] + 1, d[0] - 1), j1 = std::min(i0[1] + 1, d[1] - 1),
              k1 = std::min(i0[2] + 1, d[2] - 1);
    auto at = [&](int i, int j, int k) { return double(moving_.at(i, j, k)); };
    const double c00 = at(i0[0], i0[1], i0[2]) * (1 - f[0]) + at(i1, i0[1], i0[2]) * f[0];
    const double c10 = at(i0[0], j1, i0[2]) * (1 - f[0]) + at(i1, j1, i0[2]) * f[0];
    const double c01 = at(i0[0], i0[1], k1) * (1 - f[0]) + at(i1, i0[1], k1) * f[0];
    const double c11 = at(i0[0], j1, k1) * (1 - f[0]) + at(i1, j1, k1) * f[0];
    const double c0 = c00 * (1 - f[1]) + c10 * f[1], c1 = c01 * (1 - f[1]) + c11 * f[1];
    return c0 * (1 - f[2]) + c1 * f[2];
  }

  const Samples& samples_;
  const ScalarGrid& moving_;
  int bins_;
  int threads_;
  bool normalized_;
  double movingMin_ = 0.0, movingScale_ = 0.0;
  glm::dmat4 worldToIndex_{1.0};
};

using Params = std::array<double, 12>;

// The refinement in the fixed frame about `centre`: x -> centre + t + R K (x - centre), with K
// the scales times a unit upper-triangular shear. Parameters other than translation are divided
// by `radius` (mm), so a unit step of any of them moves a corner by about a millimetre.
glm::dmat4 refinement(const Params& p, const glm::dvec3& centre, double radius) {
  const double r = 1.0 / radius;
  glm::dmat4 rot(1.0);
  rot = glm::rotate(rot, p[5] * r, glm::dvec3(0, 0, 1));
  rot = glm::rotate(rot, p[4] * r, glm::dvec3(0, 1, 0));
  rot = glm::rotate(rot, p[3] * r, glm::dvec3(1, 0, 0));
  glm::dmat3 k(1.0);
  k[1][0] = p[9] * r;   // x += shear * y
  k[2][0] = p[10] * r;  // x += shear * z
  k[2][1] = p[11] * r;  // y += shear * z
  glm::dmat3 scale(1.0);
  for (int a = 0; a < 3; ++a) scale[a][a] = std::exp(p[std::size_t(6 + a)] * r);
  const glm::dmat3 linear = glm::dmat3(rot) * scale * k;
  return withTranslation(linear, centre, centre + glm::dvec3(p[0], p[1], p[2]));
}

double meanSpacing(const ScalarGrid& g) {
  const glm::dvec3 s = g.spacing();
  return (s.x + s.y + s.z) / 3.0;
}

std::array<int, 3> halved(std::array<int, 3> d) {
  for (int& x : d) x = x > 1 ? (x + 1) / 2 : 1;
  return d;
}

bool coarsenable(std::array<int, 3> d) {
  const std::array<int, 3> h = halved(d);
  for (int a = 0; a < 3; ++a)
    if (d[a] > 1 && h[a] < 8) return false;
  return true;
}

}  // namespace

glm::dmat4 momentsAlignment(const ScalarGrid& fixed, const ScalarGrid& moving) {
  requireImage(fixed, "fixed", "momentsAlignment");
  requireImage(moving, "moving", "momentsAlignment");
  const Moments f = foregroundMoments(fixed), m = foregroundMoments(moving);
  glm::dvec3 lf, lm;
  glm::dmat3 vf, vm;
  symmetricEigen(f.covariance, lf, vf);
  symmetricEigen(m.covariance, lm, vm);
  lf = floored(lf);
  lm = floored(lm);
  if (wellSeparated(lf) && wellSeparated(lm)) {
    // An eigenvector's sign is arbitrary: of the four sign choices that keep Vm Vf^T a proper
    // rotation, the one turning least (largest trace).
    glm::dmat3 best(1.0);
    double bestTrace = -std::numeric_limits<double>::infinity();
    for (int signs = 0; signs < 8; ++signs) {
      glm::dmat3 v = vm;
      for (int a = 0; a < 3; ++a)
        if (signs & (1 << a)) v[a] = -v[a];
      const glm::dmat3 r = v * glm::transpose(vf);
      if (glm::determinant(r) < 0) continue;
      const double trace = r[0][0] + r[1][1] + r[2][2];
      if (trace > bestTrace) {
        bestTrace = trace;
        best = v;
      }
    }
    // trace = 1 + 2 cos(angle): at most 45 degrees.
    if (bestTrace >= 1.0 + 2.0 * std::cos(M_PI / 4.0)) {
      glm::dmat3 d(0.0);
      for (int n = 0; n < 3; ++n) d[n][n] = std::sqrt(lm[n] / lf[n]);
      return withTranslation(best * d * glm::transpose(vf), f.centroid, m.centroid);
    }
  }
  const glm::dmat3 a = symmetricPower(lm, vm, 0.5) * symmetricPower(lf, vf, -0.5);
  return withTranslation(a, f.centroid, m.centroid);
}

double mutualInformation(const ScalarGrid& fixed, const ScalarGrid& moving,
                         const glm::dmat4& fixedToMoving, int bins, int samples) {
  requireImage(fixed, "fixed", "mutualInformation");
  requireImage(moving, "moving", "mutualInformation");
  if (bins < 4 || bins > 1024)
    throw Error("mutualInformation: bins must be in [4, 1024], got " + std::to_string(bins));
  const Samples s = drawSamples(fixed, bins, samples);
  return MutualInformation(s, moving, bins, 0, false)(fixedToMoving);
}

glm::dmat4 mutualInformationAlignment(const ScalarGrid& fixed, const ScalarGrid& moving,
                                      const glm::dmat4& initial,
                                      const MutualInformationOptions& options,
                                      const Progress& progress) {
  requireImage(fixed, "fixed", "mutualInformationAlignment");
  requireImage(moving, "moving", "mutualInformationAlignment");
  if (options.bins < 4 || options.bins > 1024)
    throw Error("mutualInformationAlignment: bins must be in [4, 1024], got " +
                std::to_string(options.bins));
  if (options.levels < 1 || options.levels > 8)
    throw Error("mutualInformationAlignment: levels must be in [1, 8], got " +
                std::to_string(options.levels));
  if (options.samples < 64)
    throw Error("mutualInformationAlignment: samples must be at least 64, got " +
                std::to_string(options.samples));

  // The finer level: the first with at most 64 voxels per axis; coarser ones while every axis
  // keeps 8 voxels.
  std::array<int, 3> d = fixed.dims;
  int finest = 0;
  while (std::max({d[0], d[1], d[2]}) > 64 && coarsenable(d)) {
    d = halved(d);
    ++finest;
  }
  int coarsest = finest;
  for (int l = 1; l < options.levels && coarsenable(d); ++l) {
    d = halved(d);
    ++coarsest;
  }
  const std::vector<ScalarGrid> fixedLevels = imagePyramid(fixed, coarsest + 1, options.threads);

  // The moving image at the fixed levels' resolution: its own pyramid, the coarsest level whose
  // spacing does not exceed the fixed level's (by more than a fifth).
  auto movingLevelFor = [&](const ScalarGrid& f) {
    int l = 0;
    std::array<int, 3> md = moving.dims;
    double spacing = meanSpacing(moving);
    while (coarsenable(md) && 2.0 * spacing <= 1.2 * meanSpacing(f)) {
      md = halved(md);
      spacing *= 2.0;
      ++l;
    }
    return l;
  };
  const int movingCount = movingLevelFor(fixedLevels[std::size_t(coarsest)]) + 1;
  const std::vector<ScalarGrid> movingLevels = imagePyramid(moving, movingCount, options.threads);

  const glm::dvec3 centre = worldOf(fixed.voxelToWorld, 0.5 * (fixed.dims[0] - 1),
                                    0.5 * (fixed.dims[1] - 1), 0.5 * (fixed.dims[2] - 1));
  const double radius =
      std::max(1e-6, 0.5 * glm::length(worldOf(fixed.voxelToWorld, fixed.dims[0] - 1.0,
                                               fixed.dims[1] - 1.0, fixed.dims[2] - 1.0) -
                                       worldOf(fixed.voxelToWorld, 0, 0, 0)));

  Params x{};  // the refinement so far, carried from level to level
  const int levelCount = coarsest - finest + 1;
  for (int level = coarsest; level >= finest; --level) {
    const ScalarGrid& f = fixedLevels[std::size_t(level)];
    const ScalarGrid& m = movingLevels[std::size_t(movingLevelFor(f))];
    const Samples samples = drawSamples(f, options.bins, options.samples);
    const MutualInformation measure(samples, m, options.bins, options.threads, true);
    const int done = coarsest - level;
    int evaluations = 0;
    auto evaluate = [&](const Params& p) {
      if (evaluations % 16 == 0) {
        progress.checkCancel();
        progress((done + double(evaluations) / options.maxEvaluations) / levelCount,
                 "affine (mutual information)");
      }
      ++evaluations;
      return measure(initial * refinement(p, centre, radius));
    };

    // Hooke-Jeeves: exploratory moves along each parameter, then pattern moves along the
    // direction that paid, halving the step when nothing improves.
    const double spacing = meanSpacing(f);
    double step = spacing;
    const double minStep = (level == finest ? 0.05 : 0.1) * spacing;
    double fx = evaluate(x);
    auto explore = [&](Params base, double& fbase) {
      for (std::size_t a = 0; a < base.size(); ++a) {
        for (double sign : {1.0, -1.0}) {
          Params trial = base;
          trial[a] += sign * step;
          const double ft = evaluate(trial);
          if (ft > fbase) {
            base = trial;
            fbase = ft;
            break;
          }
        }
      }
      return base;
    };
    while (step >= minStep && evaluations < options.maxEvaluations) {
      double fy = fx;
      Params y = explore(x, fy);
      if (!(fy > fx)) {
        step *= 0.5;
        continue;
      }
      while (evaluations < options.maxEvaluations) {
        Params pattern;
        for (std::size_t a = 0; a < x.size(); ++a) pattern[a] = 2.0 * y[a] - x[a];
        x = y;
        fx = fy;
        double fp = evaluate(pattern);
        const Params z = explore(pattern, fp);
        if (!(fp > fx)) break;
        y = z;
        fy = fp;
      }
    }
  }
  progress(1.0, "affine (mutual information)");
  return initial * refinement(x, centre, radius);
}

}  // namespace easel
