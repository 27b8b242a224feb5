#include "classify/nmd.h"

#include <algorithm>
#include <cmath>

namespace easel {

NmdGrid NmdGrid::forVolume(const std::array<int, 3>& volumeDims, const NmdOptions& options) {
  NmdGrid g;
  g.volumeDims = volumeDims;
  g.options = options;
  const int s = options.stride();
  for (int a = 0; a < 3; ++a) g.dims[a] = std::max(1, (volumeDims[a] + s - 1) / s);
  return g;
}

std::size_t NmdGrid::blockCount() const {
  return std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]);
}

double NmdGrid::firstCentre() const {
  const int s = options.stride(), b = options.blockSize;
  return -double((b - s) / 2) + 0.5 * (b - 1);  // block 0's first voxel plus half its width
}

glm::dvec3 NmdGrid::blockCoordinate(const glm::dvec3& index) const {
  return (index - firstCentre()) / double(options.stride());
}

std::array<int, 2> NmdGrid::voxelSpan(int axis, int j) const {
  const int s = options.stride(), b = options.blockSize;
  const int first = j * s - (b - s) / 2;
  return {std::max(0, first), std::min(volumeDims[axis], first + b)};
}

std::uint8_t NmdVolume::at(int channel, int x, int y, int z) const {
  const std::size_t block =
      (std::size_t(z) * std::size_t(grid.dims[1]) + std::size_t(y)) * std::size_t(grid.dims[0]) +
      std::size_t(x);
  return texels[block * std::size_t(texelChannels) + std::size_t(channel)];
}

void NmdVolume::sample(const glm::dvec3& index, double* out) const {
  const glm::dvec3 u = grid.blockCoordinate(index);
  std::array<int, 3> i0{}, i1{};
  std::array<double, 3> f{};
  for (int a = 0; a < 3; ++a) {
    const double c = std::clamp(u[a], 0.0, double(grid.dims[a] - 1));
    i0[a] = std::min(int(std::floor(c)), grid.dims[a] - 1);
    i1[a] = std::min(i0[a] + 1, grid.dims[a] - 1);
    f[a] = c - i0[a];
  }
  for (std::size_t m = 0; m < materials.size(); ++m) {
    const int ch = int(m);
    auto v = [&](int x, int y, int z) { return at(ch, x, y, z) / 255.0; };
    const double x00 =
        v(i0[0], i0[1], i0[2]) + f[0] * (v(i1[0], i0[1], i0[2]) - v(i0[0], i0[1], i0[2]));
    const double x10 =
        v(i0[0], i1[1], i0[2]) + f[0] * (v(i1[0], i1[1], i0[2]) - v(i0[0], i1[1], i0[2]));
    const double x01 =
        v(i0[0], i0[1], i1[2]) + f[0] * (v(i1[0], i0[1], i1[2]) - v(i0[0], i0[1], i1[2]));
    const double x11 =
        v(i0[0], i1[1], i1[2]) + f[0] * (v(i1[0], i1[1], i1[2]) - v(i0[0], i1[1], i1[2]));
    const double y0 = x00 + f[1] * (x10 - x00), y1 = x01 + f[1] * (x11 - x01);
    out[m] = y0 + f[2] * (y1 - y0);
  }
}

void NmdVolume::range(const glm::dvec3& lo, const glm::dvec3& hi, double* min, double* max) const {
  const glm::dvec3 u0 = grid.blockCoordinate(lo), u1 = grid.blockCoordinate(hi);
  std::array<int, 3> first{}, last{};
  for (int a = 0; a < 3; ++a) {
    first[a] = std::clamp(int(std::floor(u0[a])), 0, grid.dims[a] - 1);
    last[a] = std::clamp(int(std::ceil(u1[a])), 0, grid.dims[a] - 1);
  }
  for (std::size_t m = 0; m < materials.size(); ++m) {
    int mn = 255, mx = 0;
    for (int z = first[2]; z <= last[2]; ++z)
      for (int y = first[1]; y <= last[1]; ++y)
        for (int x = first[0]; x <= last[0]; ++x) {
          const int v = at(int(m), x, y, z);
          mn = std::min(mn, v);
          mx = std::max(mx, v);
        }
    min[m] = mn / 255.0;
    max[m] = mx / 255.0;
  }
}

}  // namespace easel
