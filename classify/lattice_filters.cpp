#include "classify/lattice_filters.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

#include "data/error.h"
#include "data/trilinear.h"

namespace easel {

ScalarGrid blockMaximum(const ScalarGrid& in, int f) {
  ScalarGrid out = coarseLattice(in.dims, in.voxelToWorld, f);
  // From -inf, not the lattice's zeros: a block of negative values (air, or negated data for
  // dark vessels) has a negative maximum.
  std::fill(out.v.begin(), out.v.end(), -std::numeric_limits<float>::infinity());
  for (int k = 0; k < in.dims[2]; ++k)
    for (int j = 0; j < in.dims[1]; ++j)
      for (int i = 0; i < in.dims[0]; ++i) {
        float& m = out.at(i / f, j / f, k / f);
        m = std::max(m, in.at(i, j, k));
      }
  return out;
}

ScalarGrid coarseLattice(std::array<int, 3> dims, const glm::dmat4& voxelToWorld, int f) {
  if (f < 1) throw Error("downsampling factor " + std::to_string(f) + " must be at least 1");
  std::array<int, 3> d;
  for (int a = 0; a < 3; ++a) d[a] = (dims[a] + f - 1) / f;
  // Coarse voxel c covers fine voxels [c f, c f + f - 1]: its centre is at c f + (f - 1) / 2.
  const glm::dmat4 m = voxelToWorld * glm::translate(glm::dmat4(1.0), glm::dvec3(0.5 * (f - 1))) *
                       glm::scale(glm::dmat4(1.0), glm::dvec3(f));
  return makeGrid(d, m);
}

ScalarGrid downsampleGrid(const ScalarGrid& in, int f) {
  if (f == 1) return in;
  ScalarGrid out = coarseLattice(in.dims, in.voxelToWorld, f);
  const std::array<int, 3> d = out.dims;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        double sum = 0.0;
        int count = 0;
        for (int z = k * f; z < std::min(in.dims[2], k * f + f); ++z)
          for (int y = j * f; y < std::min(in.dims[1], j * f + f); ++y)
            for (int x = i * f; x < std::min(in.dims[0], i * f + f); ++x, ++count)
              sum += in.at(x, y, z);
        out.at(i, j, k) = float(sum / count);
      }
  return out;
}

namespace {
// The extremum (`better`: max or min) over the cube of half-width radiusMm, separably.
template <class Better>
ScalarGrid cubeFilter(const ScalarGrid& in, double radiusMm, Better better) {
  ScalarGrid out = in;
  const glm::dvec3 sp = in.spacing();
  for (int a = 0; a < 3; ++a) {
    const int r = int(std::floor(radiusMm / sp[a] + 1e-9));
    if (r <= 0) continue;
    const ScalarGrid src = out;
    for (int k = 0; k < in.dims[2]; ++k)
      for (int j = 0; j < in.dims[1]; ++j)
        for (int i = 0; i < in.dims[0]; ++i) {
          const std::array<int, 3> c{i, j, k};
          float m = src.at(i, j, k);
          for (int o = std::max(0, c[a] - r); o <= std::min(in.dims[a] - 1, c[a] + r); ++o) {
            std::array<int, 3> q = c;
            q[a] = o;
            m = better(m, src.at(q[0], q[1], q[2]));
          }
          out.at(i, j, k) = m;
        }
  }
  return out;
}
}  // namespace

ScalarGrid maxFilter(const ScalarGrid& in, double radiusMm) {
  return cubeFilter(in, radiusMm, [](float a, float b) { return std::max(a, b); });
}

ScalarGrid minFilter(const ScalarGrid& in, double radiusMm) {
  return cubeFilter(in, radiusMm, [](float a, float b) { return std::min(a, b); });
}

double sampleTrilinear(const ScalarGrid& g, const glm::dvec3& p) {
  return trilinearClamped(g.dims, p, [&](int i, int j, int k) { return g.at(i, j, k); });
}

}  // namespace easel
