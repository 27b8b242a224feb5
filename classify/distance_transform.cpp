#include "classify/distance_transform.h"

#include <cmath>
#include <limits>

#include "classify/parallel_for.h"
#include "data/error.h"

namespace easel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One axis of the transform: d(q) = min_p (s (q - p))^2 + f(p), over a line of n samples.
// Felzenszwalb & Huttenlocher (2012), with positions scaled by the spacing s. Infinite f(p)
// (no mask voxel yet along the other axes) never enter the envelope.
void transformLine(const double* f, double* d, int n, double s, std::vector<int>& v,
                   std::vector<double>& z) {
  v.resize(std::size_t(n));
  z.resize(std::size_t(n) + 1);
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    const double xq = s * q;
    while (k >= 0) {
      const double xv = s * v[std::size_t(k)];
      const double meet = ((f[q] + xq * xq) - (f[v[std::size_t(k)]] + xv * xv)) / (2.0 * (xq - xv));
      if (meet > z[std::size_t(k)]) {
        ++k;
        v[std::size_t(k)] = q;
        z[std::size_t(k)] = meet;
        z[std::size_t(k) + 1] = kInf;
        break;
      }
      --k;
    }
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
    }
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) d[q] = kInf;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[std::size_t(j) + 1] < s * q) ++j;
    const double dx = s * (q - v[std::size_t(j)]);
    d[q] = dx * dx + f[v[std::size_t(j)]];
  }
}

}  // namespace

std::vector<double> squaredDistanceToMask(const std::vector<std::uint8_t>& mask,
                                          std::array<int, 3> dims, const glm::dvec3& spacing,
                                          int threads) {
  const std::size_t nx = std::size_t(dims[0]), ny = std::size_t(dims[1]), nz = std::size_t(dims[2]);
  if (mask.size() != nx * ny * nz)
    throw Error("distance transform: the mask has " + std::to_string(mask.size()) +
                " voxels, the grid " + std::to_string(nx * ny * nz));
  for (int a = 0; a < 3; ++a)
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
      throw Error("distance transform: spacing must be positive and finite");
  std::vector<double> d(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) d[i] = mask[i] ? 0.0 : kInf;
  const std::size_t stride[3] = {1, nx, nx * ny};
  for (int axis = 0; axis < 3; ++axis) {
    const int n = dims[axis];
    if (n == 1) continue;
    const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;
    parallelFor(dims[a2], threads, [&](int outer) {
      std::vector<double> in(std::size_t(n), 0.0), out(std::size_t(n), 0.0), z;
      std::vector<int> v;
      for (int inner = 0; inner < dims[a1]; ++inner) {
        const std::size_t base = std::size_t(outer) * stride[a2] + std::size_t(inner) * stride[a1];
        for (int q = 0; q < n; ++q) in[std::size_t(q)] = d[base + std::size_t(q) * stride[axis]];
        transformLine(in.data(), out.data(), n, spacing[axis], v, z);
        for (int q = 0; q < n; ++q) d[base + std::size_t(q) * stride[axis]] = out[std::size_t(q)];
      }
    });
  }
  return d;
}

ScalarGrid signedDistance(const std::vector<std::uint8_t>& mask, const ScalarGrid& lattice,
                          int threads) {
  ScalarGrid out = makeGrid(lattice.dims, lattice.voxelToWorld);
  const glm::dvec3 spacing = lattice.spacing();
  const std::vector<double> outside = squaredDistanceToMask(mask, lattice.dims, spacing, threads);
  std::vector<std::uint8_t> complement(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) complement[i] = mask[i] ? 0 : 1;
  const std::vector<double> inside =
      squaredDistanceToMask(complement, lattice.dims, spacing, threads);
  for (std::size_t i = 0; i < mask.size(); ++i)
    out.v[i] = mask[i] ? -float(std::sqrt(inside[i])) : float(std::sqrt(outside[i]));
  return out;
}

}  // namespace easel
