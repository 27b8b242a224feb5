#pragma once
// Filters over a ScalarGrid's lattice that the vessel-shift tuning needs beside the Gaussian ones
// of classify/hessian.h: block averages and maxima onto a coarser lattice, cube extrema,
// and the trilinear read the renderers make of a shift field.
#include <array>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "classify/scalar_grid.h"

namespace easel {

// A zero grid on the lattice of blocks of f^3 voxels of a grid with these dims and geometry.
ScalarGrid coarseLattice(std::array<int, 3> dims, const glm::dmat4& voxelToWorld, int f);
// Box average over blocks of f^3 voxels (the last block of an axis may be partial); the
// lattice's voxel centres move to the blocks' centres.
ScalarGrid downsampleGrid(const ScalarGrid& in, int f);
// Maximum (minimum) over the cube of half-width `radiusMm` (per axis, in voxels rounded down).
ScalarGrid maxFilter(const ScalarGrid& in, double radiusMm);
ScalarGrid minFilter(const ScalarGrid& in, double radiusMm);
// Trilinear interpolation at index position p of the grid, clamped to its edges: how the
// renderers read the field (p in the grid's own index space).
double sampleTrilinear(const ScalarGrid& grid, const glm::dvec3& p);
// The largest value of each block of f^3 voxels, on coarseLattice(dims, voxelToWorld, f).
ScalarGrid blockMaximum(const ScalarGrid& in, int f);

}  // namespace easel
