#include "renderer/reference/feature_opacity.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <glm/matrix.hpp>
#include <optional>
#include <thread>

#include "classify/parallel_for.h"
#include "data/error.h"
#include "renderer/reference/reconstruct.h"
#include "renderer/reference/sample_shading.h"
#include "tf/labels.h"

namespace easel {

struct FeatureOpacity::State {
  const RenderJob& job;
  TransferFunction alone;  // the label's drawn widgets
  int feature = -1;        // boundary-aware: its index among the job's features
  std::optional<BoundaryAwareReference> boundary;
};

FeatureOpacity::FeatureOpacity(const RenderJob& job, const std::string& label)
    : state_(new State{job, {}, -1, std::nullopt}) {
  const std::string canonical = canonicalLabel(label);
  std::vector<Widget> own;
  for (const Widget& w : job.tf.widgets())
    if (w.enabled && w.role == WidgetRole::Visual && canonicalLabel(w.label) == canonical)
      own.push_back(w);
  if (own.empty()) throw Error("the transfer function draws no widget labelled '" + label + "'");
  state_->alone = TransferFunction(std::move(own), job.tf.combineRule());
  if (job.boundaryAware()) {
    job.checkSupported();
    const auto& labels = job.boundary->features.labels;
    state_->feature = int(std::find(labels.begin(), labels.end(), canonical) - labels.begin());
    state_->boundary.emplace(*job.volume, *job.boundary, job.settings.boundaryAware);
  }
}

FeatureOpacity::~FeatureOpacity() = default;

double FeatureOpacity::at(const glm::dvec3& p) const {
  const State& s = *state_;
  const Volume& v = *s.job.volume;
  if (s.boundary) {
    thread_local std::vector<FeatureContribution> contributions;
    if (!s.boundary->sample(p, &contributions)) return 0.0;
    for (const FeatureContribution& c : contributions)
      if (c.feature == s.feature) return c.alpha;
    return 0.0;
  }
  if (s.job.settings.classification == Classification::Pre) {
    const glm::dvec3 b = glm::floor(p), f = p - b;
    double a = 0.0;
    for (int n = 0; n < 8; ++n) {
      const int ox = n & 1, oy = (n >> 1) & 1, oz = (n >> 2) & 1;
      const double y = v.valueClamped(int(b.x) + ox, int(b.y) + oy, int(b.z) + oz);
      if (!std::isfinite(y)) return 0.0;
      a += s.alone.evaluate(y).a * (ox ? f.x : 1 - f.x) * (oy ? f.y : 1 - f.y) *
           (oz ? f.z : 1 - f.z);
    }
    return a;
  }
  const double y = reconstructValue(v, s.job.settings.kernel, p);
  return std::isfinite(y) ? s.alone.evaluate(y).a : 0.0;
}

double integratedOpacity(const RenderJob& job, const std::string& label,
                         const std::vector<glm::dvec3>& worldPoints, double pointVolume,
                         double area, int threads) {
  const FeatureOpacity opacity(job, label);
  const glm::dmat4 worldToIndex = glm::inverse(job.volume->voxelToWorld);
  constexpr std::size_t kChunk = 4096;
  threads = resolvedThreads(
      threads, int(std::min<std::size_t>((worldPoints.size() + kChunk - 1) / kChunk, 1u << 30)));
  std::vector<double> sums(std::size_t(threads), 0.0);
  std::atomic<std::size_t> next{0};
  auto worker = [&](int t) {
    for (std::size_t first = next.fetch_add(kChunk); first < worldPoints.size();
         first = next.fetch_add(kChunk))
      for (std::size_t i = first; i < std::min(first + kChunk, worldPoints.size()); ++i)
        sums[std::size_t(t)] +=
            opacity.at(glm::dvec3(worldToIndex * glm::dvec4(worldPoints[i], 1.0)));
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  double total = 0.0;
  for (double s : sums) total += s;
  return total * pointVolume / area;
}

}  // namespace easel
