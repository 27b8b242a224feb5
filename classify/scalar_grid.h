#pragma once
// A float grid of one scalar on a volume's lattice: the working form of the vesselness and
// vessel-shift stages, which filter physical values (HU) rather than stored ones. It keeps the
// lattice's voxelToWorld so a result can go back to a Volume (toVolume) on the same geometry,
// and so filters can take their widths in millimetres along each index axis.
#include <array>
#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "data/volume.h"

namespace easel {

struct ScalarGrid {
  std::array<int, 3> dims{0, 0, 0};
  glm::dmat4 voxelToWorld{1.0};
  std::vector<float> v;  // x fastest

  std::size_t count() const { return v.size(); }
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(dims[1]) + std::size_t(j)) * std::size_t(dims[0]) +
           std::size_t(i);
  }
  float& at(int i, int j, int k) { return v[index(i, j, k)]; }
  float at(int i, int j, int k) const { return v[index(i, j, k)]; }
  // Lengths of voxelToWorld's first three columns (mm per index step along each axis).
  glm::dvec3 spacing() const;
};

// A zero grid with these dims on this lattice. Throws easel::Error on non-positive dims.
ScalarGrid makeGrid(std::array<int, 3> dims, const glm::dmat4& voxelToWorld);

// Physical values (stored * slope + intercept) of a scalar `volume` (easel::Error naming its
// source for several components per voxel). Non-finite voxels (F32 files) are replaced by the
// smallest finite value, as background: the filters would otherwise spread them over their
// whole footprint. `replaced` (may be null) gets their count.
ScalarGrid physicalValues(const Volume& volume, std::size_t* replaced = nullptr);

// An F32 volume with the grid's values and geometry (rescale 1, intercept 0), named `source`.
Volume toVolume(const ScalarGrid& grid, const std::string& source);

}  // namespace easel
