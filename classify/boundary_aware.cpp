#include "classify/boundary_aware.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/matrix.hpp>

#include "classify/nmd_cache.h"
#include "classify/nmd_encoder.h"
#include "data/error.h"
#include "tf/classifiers.h"

namespace easel {

namespace {

void accumulate(KernelSums& s, double w, const glm::dvec3& gw, double probability, double y,
                double second) {
  const double wp = w * probability;
  s.num += wp * y;
  s.numSecond += wp * second;
  s.den += wp;
  s.gradNum += gw * (probability * y);
  s.gradDen += gw * probability;
}

// The separable product of three 1D weights and its gradient.
void product(const Weight1D& x, const Weight1D& y, const Weight1D& z, double* w, glm::dvec3* g) {
  *w = x.w * y.w * z.w;
  *g = glm::dvec3(x.dw * y.w * z.w, x.w * y.dw * z.w, x.w * y.w * z.dw);
}

}  // namespace

double smoothstep(double lo, double hi, double x) {
  const double t = std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

FeatureValue normaliseKernel(const KernelSums& s, double validityLow, double validityHigh) {
  FeatureValue v;
  if (!(s.weight > 0.0)) return v;
  v.validity = smoothstep(validityLow, validityHigh, s.den / s.weight);
  if (!(v.validity > 0.0)) {
    v.validity = 0.0;
    return v;
  }
  v.defined = true;
  const double offset = s.num / s.den;
  v.z = s.origin + offset;
  v.zSecond = s.originSecond + s.numSecond / s.den;
  v.gradient = (s.gradNum - offset * s.gradDen) / s.den;
  return v;
}

// Inside the sample's cell d = o - f for o in {0, 1}: the derivative is taken on that cell,
// so d == 0 (o = 0, f = 0) has the slope of 1 - f.
Weight1D trilinearWeight(double d) {
  const double a = std::abs(d);
  if (a >= 1.0) return {0.0, 0.0};
  return {1.0 - a, d > 0.0 ? 1.0 : -1.0};
}

Weight1D wideWeight(const BoundaryAwareSettings& s, double d) {
  if (s.wideKernel == WideKernel::Tent) {
    const double a = std::abs(d);
    if (a >= 2.0) return {0.0, 0.0};
    return {1.0 - 0.5 * a, d > 0.0 ? 0.5 : -0.5};
  }
  const double w = std::exp(-d * d / (2.0 * s.sigma * s.sigma));
  return {w, w * d / (s.sigma * s.sigma)};
}

NmdOptions featureSupportOptions() { return NmdOptions{4, true}; }

namespace {

// round(255 P) at every voxel of one group of features; NaN voxels 0 (their samples are
// dropped anyway).
VoxelProbabilities quantiseVoxels(const Volume& volume,
                                  const std::vector<std::vector<float>>& perVoxel) {
  VoxelProbabilities g;
  g.dims = volume.dims();
  g.features = int(perVoxel.size());
  g.texelChannels = NmdVolume::texelChannelsFor(g.features);
  g.texels.assign(volume.voxelCount() * std::size_t(g.texelChannels), 0);
  for (std::size_t c = 0; c < perVoxel.size(); ++c)
    for (std::size_t v = 0; v < perVoxel[c].size(); ++v) {
      const float p = perVoxel[c][v];
      g.texels[v * std::size_t(g.texelChannels) + c] = std::uint8_t(
          std::lround(255.0 * std::clamp(std::isfinite(p) ? double(p) : 0.0, 0.0, 1.0)));
    }
  return g;
}

}  // namespace

std::shared_ptr<const BoundaryAwareData> computeBoundaryAware(const Volume& volume,
                                                              const TransferFunction& tf,
                                                              int tableSize,
                                                              const std::string& where,
                                                              int threads) {
  const auto start = std::chrono::steady_clock::now();
  auto data = std::make_shared<BoundaryAwareData>();
  data->features = BoundaryFeatures::of(tf, tableSize, where);
  const MaterialClassifiers classifiers(tf);
  const NmdGrid grid = NmdGrid::forVolume(volume.dims(), featureSupportOptions());
  const std::vector<std::string>& labels = data->features.labels;
  for (std::size_t first = 0; first < labels.size(); first += 4) {
    const std::vector<std::string> group(
        labels.begin() + std::ptrdiff_t(first),
        labels.begin() + std::ptrdiff_t(std::min(first + 4, labels.size())));
    // Each feature's P per voxel once: the support averages it, the kernels read it.
    std::vector<std::vector<float>> perVoxel;
    for (const std::string& label : group)
      perVoxel.push_back(materialProbabilities(volume, classifiers, label));
    data->support.push_back(nmdFromProbabilities(grid, group, perVoxel, threads));
    data->probabilities.push_back(quantiseVoxels(volume, perVoxel));
  }
  data->milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return data;
}

BoundaryAwareReference::BoundaryAwareReference(const Volume& volume, const BoundaryAwareData& data,
                                               const BoundaryAwareSettings& settings)
    : volume_(volume),
      features_(data.features),
      support_(data.support),
      probabilities_(data.probabilities),
      settings_(settings),
      gradientToWorld_(glm::transpose(glm::inverse(glm::dmat3(volume.voxelToWorld)))) {
  if (data.features.overChannels != (volume.components() == 2))
    throw Error("boundary-aware reconstruction: the features are over " +
                std::string(data.features.overChannels ? "two channels" : "one value") +
                ", but the volume has " + std::to_string(volume.components()) + " channels");
  const std::size_t groups = std::size_t((data.features.count() + 3) / 4);
  if (support_.size() != groups || probabilities_.size() != groups)
    throw Error("boundary-aware reconstruction: " + std::to_string(support_.size()) +
                " support and " + std::to_string(probabilities_.size()) +
                " probability volumes for " + std::to_string(data.features.count()) + " features");
}

double BoundaryAwareReference::probability(int feature, const glm::ivec3& voxel) const {
  return probabilities_[std::size_t(feature / 4)].at(feature % 4, voxel.x, voxel.y, voxel.z);
}

std::array<double, kMaxBoundaryFeatures> BoundaryAwareReference::support(
    const glm::dvec3& p) const {
  std::array<double, kMaxBoundaryFeatures> f{};
  double channels[4];
  for (std::size_t g = 0; g < support_.size(); ++g) {
    support_[g].sample(p, channels);
    for (std::size_t c = 0; c < support_[g].materials.size(); ++c) f[4 * g + c] = channels[c];
  }
  return f;
}

bool BoundaryAwareReference::sample(const glm::dvec3& p,
                                    std::vector<FeatureContribution>* out) const {
  out->clear();
  const int nf = features_.count();
  const std::array<double, kMaxBoundaryFeatures> F = support(p);
  std::array<double, kMaxBoundaryFeatures> beta{};
  bool anyActive = false, anyWide = false;
  for (int f = 0; f < nf; ++f) {
    const std::size_t k = std::size_t(f);
    beta[k] = smoothstep(settings_.solidLow, settings_.solidHigh, F[k]);
    // Zero support makes every kernel's validity 0 (docs/boundary-aware.md, "Skipping").
    if (F[k] > 0.0) {
      anyActive = true;
      anyWide = anyWide || beta[k] < 1.0;
    }
  }
  if (!anyActive) return true;

  const glm::dvec3 b = glm::floor(p), fr = p - b;
  // The wide footprint: the 4 voxels per axis around the cell, or the 3 nearest the sample
  // (around its nearest voxel), which hold the cell's 2.
  glm::ivec3 lo(0), hi(1);
  if (anyWide && settings_.footprint == 4) {
    lo = glm::ivec3(-1), hi = glm::ivec3(2);
  } else if (anyWide) {
    lo = -glm::ivec3(glm::lessThan(fr, glm::dvec3(0.5)));
    hi = lo + 2;
  }
  // Sums of w P (y - y0) rather than w P y: a uniform neighbourhood then gives z = y0 and a
  // zero gradient exactly (float sums of large values leave rounding noise that shading would
  // turn into speckle).
  const double origin = volume_.valueClamped(int(b.x), int(b.y), int(b.z));
  const bool second = features_.overChannels;  // a two-channel volume: sum channel 1 as well
  const double originSecond =
      second ? volume_.valueClamped(int(b.x), int(b.y), int(b.z), 1) : 0.0;
  std::array<KernelSums, kMaxBoundaryFeatures> tri{}, wide{};
  double triWeight = 0.0, wideWeightSum = 0.0;
  for (int oz = lo.z; oz <= hi.z; ++oz)
    for (int oy = lo.y; oy <= hi.y; ++oy)
      for (int ox = lo.x; ox <= hi.x; ++ox) {
        // Clamped to the grid once, for the value and the probabilities alike.
        const glm::ivec3 voxel = glm::clamp(
            glm::ivec3(b) + glm::ivec3(ox, oy, oz), glm::ivec3(0),
            glm::ivec3(volume_.dims()[0] - 1, volume_.dims()[1] - 1, volume_.dims()[2] - 1));
        const double y = volume_.value(voxel.x, voxel.y, voxel.z);
        const double y2 = second ? volume_.value(voxel.x, voxel.y, voxel.z, 1) : 0.0;
        if (!std::isfinite(y) || !std::isfinite(y2)) return false;
        const glm::dvec3 d = glm::dvec3(ox, oy, oz) - fr;
        double wt = 0.0, ww = 0.0;
        glm::dvec3 gt(0.0), gw(0.0);
        const bool inner = ox >= 0 && ox <= 1 && oy >= 0 && oy <= 1 && oz >= 0 && oz <= 1;
        if (inner)
          product(trilinearWeight(d.x), trilinearWeight(d.y), trilinearWeight(d.z), &wt, &gt);
        if (anyWide)
          product(wideWeight(settings_, d.x), wideWeight(settings_, d.y),
                  wideWeight(settings_, d.z), &ww, &gw);
        triWeight += wt;
        wideWeightSum += ww;
        for (int f = 0; f < nf; ++f) {
          const std::size_t k = std::size_t(f);
          if (!(F[k] > 0.0)) continue;
          const double prob = probability(f, voxel);
          if (inner && beta[k] > 0.0)
            accumulate(tri[k], wt, gt, prob, y - origin, y2 - originSecond);
          if (anyWide && beta[k] < 1.0)
            accumulate(wide[k], ww, gw, prob, y - origin, y2 - originSecond);
        }
      }

  for (int f = 0; f < nf; ++f) {
    const std::size_t k = std::size_t(f);
    if (!(F[k] > 0.0)) continue;
    tri[k].weight = triWeight, tri[k].origin = origin, tri[k].originSecond = originSecond;
    wide[k].weight = wideWeightSum, wide[k].origin = origin, wide[k].originSecond = originSecond;
    const FeatureValue vt =
        beta[k] > 0.0 ? normaliseKernel(tri[k], settings_.validityLow, settings_.validityHigh)
                      : FeatureValue{};
    const FeatureValue vw =
        beta[k] < 1.0 ? normaliseKernel(wide[k], settings_.validityLow, settings_.validityHigh)
                      : FeatureValue{};
    glm::dvec3 rgb(0.0);
    double alpha = 0.0;
    auto add = [&](const FeatureValue& v, double share) {
      if (!v.defined || !(share > 0.0)) return;
      const glm::dvec4 visual = features_.visualAt(
          f, v.z, second ? v.zSecond : glm::length(gradientToWorld_ * v.gradient));
      const double a = share * v.validity * visual.a;
      if (!(a > 0.0)) return;
      rgb += a * glm::dvec3(visual);
      alpha += a;
    };
    add(vt, beta[k]);
    add(vw, 1.0 - beta[k]);
    if (!(alpha > 0.0)) continue;
    FeatureContribution c;
    c.feature = f;
    c.support = F[k];
    c.beta = beta[k];
    c.alpha = alpha;
    c.rgb = rgb / alpha;
    // Near boundaries the wide kernel's gradient (smooth; the trilinear one jumps at every cell
    // face), inside solid material the trilinear one.
    c.gradient = vw.defined ? vw.gradient : vt.gradient;
    out->push_back(c);
  }
  return true;
}

}  // namespace easel
