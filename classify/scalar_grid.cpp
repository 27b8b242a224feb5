#include "classify/scalar_grid.h"

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <limits>

#include "data/error.h"

namespace easel {

glm::dvec3 ScalarGrid::spacing() const {
  return {glm::length(glm::dvec3(voxelToWorld[0])), glm::length(glm::dvec3(voxelToWorld[1])),
          glm::length(glm::dvec3(voxelToWorld[2]))};
}

ScalarGrid makeGrid(std::array<int, 3> dims, const glm::dmat4& voxelToWorld) {
  if (dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
    throw Error("makeGrid: dims must be positive, got " + std::to_string(dims[0]) + "x" +
                std::to_string(dims[1]) + "x" + std::to_string(dims[2]));
  ScalarGrid g;
  g.dims = dims;
  g.voxelToWorld = voxelToWorld;
  g.v.assign(std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]), 0.0f);
  return g;
}

namespace {

template <class T>
void physical(const T* stored, std::size_t n, double slope, double intercept, float* out) {
  for (std::size_t i = 0; i < n; ++i) out[i] = float(double(stored[i]) * slope + intercept);
}

}  // namespace

ScalarGrid physicalValues(const Volume& volume, std::size_t* replaced) {
  const std::string name = volume.source.empty() ? std::string("volume") : volume.source;
  if (volume.components() != 1)
    throw Error(name + ": vesselness needs a scalar volume, this one has " +
                std::to_string(volume.components()) + " components per voxel");
  if (volume.voxelCount() == 0) throw Error(name + ": the volume has no voxels");
  ScalarGrid g = makeGrid(volume.dims(), volume.voxelToWorld);
  const std::size_t n = g.count();
  const double slope = volume.rescaleSlope, intercept = volume.rescaleIntercept;
  switch (volume.type()) {
    case VoxelType::U8:
      physical(volume.as<std::uint8_t>(), n, slope, intercept, g.v.data());
      break;
    case VoxelType::I16:
      physical(volume.as<std::int16_t>(), n, slope, intercept, g.v.data());
      break;
    case VoxelType::U16:
      physical(volume.as<std::uint16_t>(), n, slope, intercept, g.v.data());
      break;
    case VoxelType::F32:
      physical(volume.as<float>(), n, slope, intercept, g.v.data());
      break;
  }
  // Also catches finite stored values whose physical value overflows float.
  float lowest = std::numeric_limits<float>::infinity();
  std::size_t bad = 0;
  for (float v : g.v) {
    if (std::isfinite(v))
      lowest = std::min(lowest, v);
    else
      ++bad;
  }
  if (bad > 0) {
    if (!std::isfinite(lowest)) lowest = 0.0f;  // nothing finite to stand in for background
    for (float& v : g.v)
      if (!std::isfinite(v)) v = lowest;
  }
  if (replaced) *replaced = bad;
  return g;
}

Volume toVolume(const ScalarGrid& grid, const std::string& source) {
  if (grid.v.size() !=
      std::size_t(grid.dims[0]) * std::size_t(grid.dims[1]) * std::size_t(grid.dims[2]))
    throw Error(source + ": the grid holds " + std::to_string(grid.v.size()) +
                " values, not dims' product");
  Volume v(grid.dims, VoxelType::F32);
  std::memcpy(v.data(), grid.v.data(), grid.v.size() * sizeof(float));
  v.voxelToWorld = grid.voxelToWorld;
  v.rescaleSlope = 1.0;
  v.rescaleIntercept = 0.0;
  v.source = source;
  v.invalidateStatistics();
  return v;
}

}  // namespace easel
