#include "data/value_gradient_histogram.h"

#include <cmath>
#include <numeric>
#include <string>

#include <glm/matrix.hpp>

#include "data/error.h"

namespace easel {

namespace {

// The renderers' gradientToWorld: index-space gradients to world by the inverse transpose.
glm::dmat3 gradientToWorld(const Volume& v) {
  return glm::transpose(glm::inverse(glm::dmat3(v.voxelToWorld)));
}

double magnitude(const Volume& v, const glm::dmat3& toWorld, int i, int j, int k, int c) {
  const glm::dvec3 g(0.5 * (v.valueClamped(i + 1, j, k, c) - v.valueClamped(i - 1, j, k, c)),
                     0.5 * (v.valueClamped(i, j + 1, k, c) - v.valueClamped(i, j - 1, k, c)),
                     0.5 * (v.valueClamped(i, j, k + 1, c) - v.valueClamped(i, j, k - 1, c)));
  const glm::dvec3 w = toWorld * g;
  return std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
}

void checkChannel(const Volume& v, int c) {
  if (c < 0 || c >= v.components())
    throw Error("value-gradient histogram: " +
                (v.source.empty() ? std::string("the volume") : "'" + v.source + "'") +
                " has no channel " + std::to_string(c) + " (it has " +
                std::to_string(v.components()) + ")");
}

// Every voxel's value and gradient magnitude, or NaN for the magnitude where one is not finite.
template <class F>
void forEachVoxel(const Volume& v, int c, F&& f) {
  const glm::dmat3 toWorld = gradientToWorld(v);
  const auto& d = v.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const double value = v.value(i, j, k, c);
        const double g = magnitude(v, toWorld, i, j, k, c);
        f(value, std::isfinite(value) ? g : std::nan(""));
      }
}

}  // namespace

std::uint64_t ValueGradientHistogram::total() const {
  return std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
}

double gradientMagnitudeAt(const Volume& v, int i, int j, int k, int c) {
  checkChannel(v, c);
  if (!std::isfinite(v.value(i, j, k, c))) return std::nan("");
  return magnitude(v, gradientToWorld(v), i, j, k, c);
}

double maxGradientMagnitude(const Volume& v, int c) {
  checkChannel(v, c);
  double top = 0.0;
  forEachVoxel(v, c, [&](double, double g) {
    if (std::isfinite(g) && g > top) top = g;
  });
  return top;
}

ValueGradientHistogram valueGradientHistogram(const Volume& v, int binsX, int binsY, int c) {
  checkChannel(v, c);
  for (int b : {binsX, binsY})
    if (b < 1 || b > kMaxValueGradientBins)
      throw Error("value-gradient histogram: " + std::to_string(b) + " bins per axis; allowed 1.." +
                  std::to_string(kMaxValueGradientBins));
  ValueGradientHistogram h;
  h.channel = c;
  h.x = chooseHistogramBins(v.storedChannelRange(c), v.type(), v.slopeOf(c), v.interceptOf(c),
                            binsX);
  h.maxGradient = maxGradientMagnitude(v, c);
  const double top = h.maxGradient > 0.0 ? h.maxGradient : 1.0;
  h.y = HistogramBins{0.0, top / binsY, binsY};
  h.counts.assign(std::size_t(h.x.count) * std::size_t(h.y.count), 0);
  forEachVoxel(v, c, [&](double value, double g) {
    if (!std::isfinite(g)) {
      ++h.nonFinite;
      return;
    }
    ++h.counts[std::size_t(h.y.binOf(g)) * std::size_t(h.x.count) + std::size_t(h.x.binOf(value))];
  });
  return h;
}

}  // namespace easel
