#include "classify/nmd_encoder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "classify/parallel_for.h"
#include "data/error.h"
#include "tf/labels.h"

namespace easel {

namespace {

int labelIndex(const MaterialClassifiers& classifiers, const std::string& material) {
  const auto& labels = classifiers.labels();
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (canonicalLabel(labels[i]) == material) return int(i);
  std::string known;
  for (const auto& l : labels) known += (known.empty() ? "" : ", ") + l;
  throw Error("the transfer function has no widget labelled '" + material +
              "' to compute its neighbourhood meta-data from (labels: " +
              (known.empty() ? "none" : known) + ")");
}

void checkScalar(const Volume& v) {
  if (v.components() != 1)
    throw Error("neighbourhood meta-data is computed from scalar volumes; '" + v.source + "' has " +
                std::to_string(v.components()) + " components");
}

// Sums of get(in[i]) along one axis over each block's span: `in` has dims `d`, the result has
// d[axis] replaced by the block count along it.
template <class T, class Get>
std::vector<double> windowSums(const T* in, std::array<int, 3> d, int axis, const NmdGrid& grid,
                               int threads, const Get& get) {
  std::array<int, 3> od = d;
  od[axis] = grid.dims[axis];
  const std::size_t outCount = std::size_t(od[0]) * std::size_t(od[1]) * std::size_t(od[2]);
  std::vector<double> out(outCount);
  const std::array<std::size_t, 3> inStride{1, std::size_t(d[0]), std::size_t(d[0]) * d[1]};
  const std::array<std::size_t, 3> outStride{1, std::size_t(od[0]), std::size_t(od[0]) * od[1]};
  // The two axes other than `axis`, the outer one split among the threads.
  const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
  const int n = d[axis];
  std::vector<std::array<int, 2>> spans(std::size_t(grid.dims[axis]));
  for (int j = 0; j < grid.dims[axis]; ++j) spans[std::size_t(j)] = grid.voxelSpan(axis, j);
  parallelFor(d[a2], threads, [&](int i2) {
    std::vector<double> prefix(std::size_t(n) + 1);
    for (int i1 = 0; i1 < d[a1]; ++i1) {
      const std::size_t inBase = std::size_t(i1) * inStride[a1] + std::size_t(i2) * inStride[a2];
      const std::size_t outBase = std::size_t(i1) * outStride[a1] + std::size_t(i2) * outStride[a2];
      prefix[0] = 0.0;
      for (int i = 0; i < n; ++i)
        prefix[std::size_t(i) + 1] =
            prefix[std::size_t(i)] + get(in[inBase + std::size_t(i) * inStride[axis]]);
      for (std::size_t j = 0; j < spans.size(); ++j)
        out[outBase + j * outStride[axis]] =
            prefix[std::size_t(spans[j][1])] - prefix[std::size_t(spans[j][0])];
    }
  });
  return out;
}

// Block sums of get(perVoxel): the x pass reads the floats directly and shrinks the data by the
// stride, so the later passes run on far less.
template <class Get>
std::vector<double> boxSums(const std::vector<float>& perVoxel, const NmdGrid& grid, int threads,
                            const Get& get) {
  std::array<int, 3> d = grid.volumeDims;
  std::vector<double> values = windowSums(perVoxel.data(), d, 0, grid, threads, get);
  const auto same = [](double v) { return v; };
  for (int axis = 1; axis < 3; ++axis) {
    d[axis - 1] = grid.dims[axis - 1];
    values = windowSums(values.data(), d, axis, grid, threads, same);
  }
  return values;
}

// Over (channel 0, channel 1) of a two-channel volume (a dual-energy pair): both at the voxel.
std::vector<float> twoChannelProbabilities(const Volume& volume,
                                           const MaterialClassifiers& classifiers,
                                           const std::string& material) {
  const int label = labelIndex(classifiers, material);
  const auto& d = volume.dims();
  std::vector<float> p(volume.voxelCount());
  parallelFor(d[2], 0, [&](int k) {
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const double a = volume.value(i, j, k, 0), b = volume.value(i, j, k, 1);
        p[(std::size_t(k) * std::size_t(d[1]) + std::size_t(j)) * std::size_t(d[0]) +
          std::size_t(i)] = std::isfinite(a) && std::isfinite(b)
                                ? float(classifiers.probabilities(a, b)[std::size_t(label) + 1])
                                : std::numeric_limits<float>::quiet_NaN();
      }
  });
  return p;
}

}  // namespace

std::vector<float> storedValueProbabilities(const Volume& volume,
                                            const MaterialClassifiers& classifiers,
                                            const std::string& material) {
  checkScalar(volume);
  if (volume.type() == VoxelType::F32 || classifiers.usesGradient())
    throw Error("per-stored-value probabilities exist for integer volumes and 1D classifiers only");
  const int label = labelIndex(classifiers, material);
  const ValueRange r = volume.storedRange();
  const long long lo = std::llround(r.min), hi = std::llround(r.max);
  std::vector<float> table(std::size_t(hi - lo + 1));
  for (long long s = lo; s <= hi; ++s)
    table[std::size_t(s - lo)] = float(classifiers.probabilities(
        double(s) * volume.rescaleSlope + volume.rescaleIntercept)[std::size_t(label) + 1]);
  return table;
}

std::vector<float> gradientMagnitudes(const Volume& volume) {
  checkScalar(volume);
  const auto& d = volume.dims();
  const glm::dmat3 toWorld = glm::transpose(glm::inverse(glm::dmat3(volume.voxelToWorld)));
  std::vector<float> g(volume.voxelCount());
  parallelFor(d[2], 0, [&](int k) {
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        // Clamp to edge, as the renderers reconstruct: a face voxel's outer neighbour is itself.
        auto at = [&](int x, int y, int z) {
          return volume.value(std::clamp(x, 0, d[0] - 1), std::clamp(y, 0, d[1] - 1),
                              std::clamp(z, 0, d[2] - 1));
        };
        const glm::dvec3 gi(0.5 * (at(i + 1, j, k) - at(i - 1, j, k)),
                            0.5 * (at(i, j + 1, k) - at(i, j - 1, k)),
                            0.5 * (at(i, j, k + 1) - at(i, j, k - 1)));
        g[(std::size_t(k) * std::size_t(d[1]) + std::size_t(j)) * std::size_t(d[0]) +
          std::size_t(i)] = float(glm::length(toWorld * gi));  // NaN next to a NaN voxel
      }
  });
  return g;
}

std::vector<float> materialProbabilities(const Volume& volume,
                                         const MaterialClassifiers& classifiers,
                                         const std::string& material) {
  if (volume.components() == 2) return twoChannelProbabilities(volume, classifiers, material);
  checkScalar(volume);
  const std::size_t n = volume.voxelCount();
  std::vector<float> p(n);
  if (classifiers.usesGradient()) {
    // Over (value, gradient magnitude): evaluated per voxel, the gradient from central
    // differences one voxel apart (world units), as the renderers form it at voxel centres.
    const int label = labelIndex(classifiers, material);
    const std::vector<float> g = gradientMagnitudes(volume);
    const auto& d = volume.dims();
    parallelFor(d[2], 0, [&](int k) {
      const std::size_t slice = std::size_t(d[0]) * std::size_t(d[1]);
      for (std::size_t i = std::size_t(k) * slice; i < std::size_t(k + 1) * slice; ++i) {
        const int x = int(i % std::size_t(d[0]));
        const int y = int((i / std::size_t(d[0])) % std::size_t(d[1]));
        const double v = volume.value(x, y, k);
        p[i] = std::isfinite(v) && std::isfinite(g[i])
                   ? float(classifiers.probabilities(v, g[i])[std::size_t(label) + 1])
                   : std::numeric_limits<float>::quiet_NaN();
      }
    });
    return p;
  }
  if (volume.type() == VoxelType::F32) {
    const int label = labelIndex(classifiers, material);
    const float* v = volume.as<float>();
    for (std::size_t i = 0; i < n; ++i)
      p[i] = std::isfinite(v[i])
                 ? float(classifiers.probabilities(double(v[i]) * volume.rescaleSlope +
                                                   volume.rescaleIntercept)[std::size_t(label) + 1])
                 : std::numeric_limits<float>::quiet_NaN();
    return p;
  }
  return probabilitiesFromStoredValues(volume,
                                       storedValueProbabilities(volume, classifiers, material));
}

std::vector<float> probabilitiesFromStoredValues(const Volume& volume,
                                                 const std::vector<float>& table) {
  const std::size_t n = volume.voxelCount();
  std::vector<float> p(n);
  const long long lo = std::llround(volume.storedRange().min);
  // One thread: the lookup is bound by memory (writing the 4-byte results), and splitting it
  // over two threads measured no faster here.
  auto fill = [&](const auto* v) {
    for (std::size_t i = 0; i < n; ++i) p[i] = table[std::size_t(v[i] - lo)];
  };
  switch (volume.type()) {
    case VoxelType::U8:
      fill(volume.as<std::uint8_t>());
      break;
    case VoxelType::I16:
      fill(volume.as<std::int16_t>());
      break;
    case VoxelType::U16:
      fill(volume.as<std::uint16_t>());
      break;
    case VoxelType::F32:
      break;
  }
  return p;
}

std::vector<double> blockAverages(const std::vector<float>& perVoxel, const NmdGrid& grid,
                                  int threads) {
  const std::size_t n = std::size_t(grid.volumeDims[0]) * grid.volumeDims[1] * grid.volumeDims[2];
  if (perVoxel.size() != n)
    throw Error("block averages: " + std::to_string(perVoxel.size()) + " values for a grid of " +
                std::to_string(n) + " voxels");
  bool anyNonFinite = false;
  for (float v : perVoxel) anyNonFinite |= !std::isfinite(v);
  std::vector<double> sums =
      boxSums(perVoxel, grid, threads, [](float v) { return std::isfinite(v) ? double(v) : 0.0; });
  std::vector<double> counts;
  if (anyNonFinite)
    counts = boxSums(perVoxel, grid, threads, [](float v) { return std::isfinite(v) ? 1.0 : 0.0; });
  std::size_t b = 0;
  for (int z = 0; z < grid.dims[2]; ++z) {
    const auto sz = grid.voxelSpan(2, z);
    for (int y = 0; y < grid.dims[1]; ++y) {
      const auto sy = grid.voxelSpan(1, y);
      for (int x = 0; x < grid.dims[0]; ++x, ++b) {
        const auto sx = grid.voxelSpan(0, x);
        const double count =
            anyNonFinite ? counts[b] : double(sx[1] - sx[0]) * (sy[1] - sy[0]) * (sz[1] - sz[0]);
        sums[b] = count > 0.5 ? std::clamp(sums[b] / count, 0.0, 1.0) : 0.0;
      }
    }
  }
  return sums;
}

std::vector<std::uint8_t> quantiseNmd(const std::vector<double>& averages) {
  std::vector<std::uint8_t> q(averages.size());
  for (std::size_t i = 0; i < averages.size(); ++i)
    q[i] = std::uint8_t(std::lround(255.0 * std::clamp(averages[i], 0.0, 1.0)));
  return q;
}

}  // namespace easel
