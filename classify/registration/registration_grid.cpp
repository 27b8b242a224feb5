#include "classify/registration/registration_grid.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "classify/gaussian_kernels.h"
#include "classify/parallel_for.h"
#include "data/error.h"
#include "data/trilinear.h"

namespace easel {
namespace {

std::size_t voxelCount(std::array<int, 3> d) {
  return std::size_t(d[0]) * std::size_t(d[1]) * std::size_t(d[2]);
}

bool insideBox(const std::array<int, 3>& d, const glm::dvec3& q) {
  return q.x >= -0.5 && q.y >= -0.5 && q.z >= -0.5 && q.x <= d[0] - 0.5 && q.y <= d[1] - 0.5 &&
         q.z <= d[2] - 0.5;
}

// out(q) = sample(index of `image` at M * (world(q) + u(q))) over the output lattice, the
// displacement read directly when the field shares that lattice (every iteration does).
template <class Sample>
ScalarGrid resampleWith(const ScalarGrid& image, const SpatialTransform& t, std::array<int, 3> dims,
                        const glm::dmat4& voxelToWorld, int threads, const Sample& sample) {
  ScalarGrid out = makeGrid(dims, voxelToWorld);
  const glm::dmat4 toImage = glm::inverse(image.voxelToWorld) * t.affine;
  const bool direct = t.field.storedOn(dims, voxelToWorld);
  parallelFor(dims[2], threads, [&](int k) {
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        glm::dvec3 p(voxelToWorld * glm::dvec4(i, j, k, 1.0));
        if (direct)
          p += glm::dvec3(t.field.u[t.field.index(i, j, k)]);
        else if (!t.field.u.empty())
          p += t.field.sampleWorld(p);
        out.at(i, j, k) = sample(glm::dvec3(toImage * glm::dvec4(p, 1.0)));
      }
  });
  return out;
}

// Separable correlation with a Gaussian along one index axis, edges clamped.
template <class T>
void smoothAxis(std::vector<T>& v, std::array<int, 3> d, int axis, double sigma, int threads) {
  if (sigma <= 0.0 || d[axis] == 1) return;
  const GaussianKernels kern = gaussianKernels(sigma);
  const int r = kern.radius;
  const std::size_t stride[3] = {1, std::size_t(d[0]), std::size_t(d[0]) * std::size_t(d[1])};
  const int n = d[axis];
  // One line at a time through a copy, so every output reads unmodified inputs.
  const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
  parallelFor(d[a2], threads, [&](int outer) {
    std::vector<T> line(static_cast<std::size_t>(n));
    for (int inner = 0; inner < d[a1]; ++inner) {
      const std::size_t base = std::size_t(outer) * stride[a2] + std::size_t(inner) * stride[a1];
      for (int s = 0; s < n; ++s) line[std::size_t(s)] = v[base + std::size_t(s) * stride[axis]];
      for (int s = 0; s < n; ++s) {
        T acc = T(0.0f);
        for (int t = -r; t <= r; ++t)
          acc += float(kern.g[std::size_t(t + r)]) * line[std::size_t(std::clamp(s + t, 0, n - 1))];
        v[base + std::size_t(s) * stride[axis]] = acc;
      }
    }
  });
}

template <class T>
void smoothAll(std::vector<T>& v, std::array<int, 3> d, const glm::dvec3& sigma, int threads) {
  for (int axis = 0; axis < 3; ++axis) smoothAxis(v, d, axis, sigma[axis], threads);
}

}  // namespace

ScalarGrid resample(const ScalarGrid& image, const SpatialTransform& transform,
                    std::array<int, 3> dims, const glm::dmat4& voxelToWorld, float outside,
                    int threads) {
  if (std::isnan(outside)) throw Error("resample: the value outside the image must be a number");
  return resampleWith(image, transform, dims, voxelToWorld, threads, [&](const glm::dvec3& q) {
    if (!insideBox(image.dims, q)) return outside;
    return float(
        trilinearClamped(image.dims, q, [&](int i, int j, int k) { return image.at(i, j, k); }));
  });
}

ScalarGrid resampleLabels(const ScalarGrid& labels, const SpatialTransform& transform,
                          std::array<int, 3> dims, const glm::dmat4& voxelToWorld, int threads) {
  return resampleWith(labels, transform, dims, voxelToWorld, threads, [&](const glm::dvec3& q) {
    if (!insideBox(labels.dims, q)) return 0.0f;
    const auto nearest = [&](double c, int n) { return std::clamp(int(std::lround(c)), 0, n - 1); };
    return labels.at(nearest(q.x, labels.dims[0]), nearest(q.y, labels.dims[1]),
                     nearest(q.z, labels.dims[2]));
  });
}

ScalarGrid warpByField(const ScalarGrid& image, const DisplacementField& field, float outside,
                       int threads) {
  if (field.dims != image.dims) throw Error("warpByField: the field's lattice is not the image's");
  ScalarGrid out = makeGrid(image.dims, image.voxelToWorld);
  const glm::dmat3 toIndex = glm::inverse(glm::dmat3(image.voxelToWorld));
  const std::array<int, 3> d = image.dims;
  parallelFor(d[2], threads, [&](int k) {
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        glm::dvec3 q(i, j, k);
        if (!field.u.empty()) q += toIndex * glm::dvec3(field.u[field.index(i, j, k)]);
        out.at(i, j, k) = insideBox(d, q)
                              ? float(trilinearClamped(
                                    d, q, [&](int a, int b, int c) { return image.at(a, b, c); }))
                              : outside;
      }
  });
  return out;
}

int pyramidLevels(std::array<int, 3> dims, int requested) {
  const auto halved = [](int n) { return n == 1 ? 1 : (n + 1) / 2; };
  // The smallest axis above one voxel after halving `levels - 1` times.
  const auto smallest = [&](int levels) {
    int m = 1 << 30;
    for (int n : dims) {
      if (n == 1) continue;
      int h = n;
      for (int l = 1; l < levels; ++l) h = halved(h);
      m = std::min(m, h);
    }
    return m;
  };
  if (requested > 0) {
    int levels = 1;
    while (levels < requested && smallest(levels + 1) >= 8) ++levels;
    return levels;
  }
  int levels = 1;
  while (smallest(levels + 1) >= 16 && smallest(levels + 1) < smallest(levels)) ++levels;
  return levels;
}

ScalarGrid downsampleHalf(const ScalarGrid& image, int threads) {
  ScalarGrid smooth = gaussianSmooth(image, glm::dvec3(1.0), threads);
  std::array<int, 3> dims;
  glm::dvec3 scale, shift;
  for (int a = 0; a < 3; ++a) {
    const bool keep = image.dims[a] == 1;
    dims[a] = keep ? 1 : (image.dims[a] + 1) / 2;
    scale[a] = keep ? 1.0 : 2.0;
    shift[a] = keep ? 0.0 : 0.5;
  }
  // Coarse voxel q sits at fine index 2q + 0.5: the centre of the block it replaces.
  const glm::dmat4 coarseToFine =
      glm::translate(glm::dmat4(1.0), shift) * glm::scale(glm::dmat4(1.0), scale);
  ScalarGrid out = makeGrid(dims, image.voxelToWorld * coarseToFine);
  parallelFor(dims[2], threads, [&](int k) {
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const glm::dvec3 q(coarseToFine * glm::dvec4(i, j, k, 1.0));
        out.at(i, j, k) = float(trilinearClamped(
            smooth.dims, q, [&](int a, int b, int c) { return smooth.at(a, b, c); }));
      }
  });
  return out;
}

std::vector<ScalarGrid> imagePyramid(const ScalarGrid& image, int count, int threads) {
  std::vector<ScalarGrid> levels;
  levels.push_back(image);
  for (int l = 1; l < count; ++l) levels.push_back(downsampleHalf(levels.back(), threads));
  return levels;
}

DisplacementField resampleField(const DisplacementField& field, std::array<int, 3> dims,
                                const glm::dmat4& voxelToWorld, int threads) {
  DisplacementField out = zeroField(dims, voxelToWorld);
  if (field.u.empty()) return out;
  const glm::dmat4 toField = glm::inverse(field.voxelToWorld) * voxelToWorld;
  parallelFor(dims[2], threads, [&](int k) {
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        out.u[out.index(i, j, k)] =
            glm::vec3(field.sampleIndex(glm::dvec3(toField * glm::dvec4(i, j, k, 1.0))));
  });
  return out;
}

ScalarGrid gaussianSmooth(const ScalarGrid& image, const glm::dvec3& sigmaVoxels, int threads) {
  ScalarGrid out = image;
  smoothAll(out.v, out.dims, sigmaVoxels, threads);
  return out;
}

void gaussianSmooth(DisplacementField& field, const glm::dvec3& sigmaVoxels, int threads) {
  if (field.u.empty()) return;
  smoothAll(field.u, field.dims, sigmaVoxels, threads);
}

std::vector<glm::vec3> worldGradient(const ScalarGrid& image, int threads) {
  const std::array<int, 3> d = image.dims;
  std::vector<glm::vec3> g(voxelCount(d));
  // Index-axis derivatives to world: the inverse transpose of the lattice's linear part.
  const glm::dmat3 toWorld = glm::transpose(glm::inverse(glm::dmat3(image.voxelToWorld)));
  parallelFor(d[2], threads, [&](int k) {
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const auto diff = [&](int a) {
          int lo[3] = {i, j, k}, hi[3] = {i, j, k};
          lo[a] = std::max(0, lo[a] - 1);
          hi[a] = std::min(d[a] - 1, hi[a] + 1);
          if (hi[a] == lo[a]) return 0.0;
          return double(image.at(hi[0], hi[1], hi[2]) - image.at(lo[0], lo[1], lo[2])) /
                 double(hi[a] - lo[a]);
        };
        g[image.index(i, j, k)] = glm::vec3(toWorld * glm::dvec3(diff(0), diff(1), diff(2)));
      }
  });
  return g;
}

}  // namespace easel
