#pragma once
// Lattice operations the registration methods share: resampling through a transform, the scale
// pyramid, separable Gaussian smoothing of images and fields, and image gradients. All work in
// a grid's index space; widths are given in voxels of that grid. Multi-threaded over slices
// (`threads` as classify/parallel_for.h: 0 = one per hardware thread).
#include <array>
#include <vector>

#include "classify/registration/displacement_field.h"
#include "classify/scalar_grid.h"

namespace easel {

// `image` resampled onto the lattice (dims, voxelToWorld): out(q) = image(T(world(q))),
// trilinear, clamped to the edges (`outside` where T(p) leaves the image by more than half a
// voxel; NaN is not allowed).
ScalarGrid resample(const ScalarGrid& image, const SpatialTransform& transform,
                    std::array<int, 3> dims, const glm::dmat4& voxelToWorld, float outside,
                    int threads = 0);
// The same with nearest-voxel sampling, for label volumes (0 outside).
ScalarGrid resampleLabels(const ScalarGrid& labels, const SpatialTransform& transform,
                          std::array<int, 3> dims, const glm::dmat4& voxelToWorld, int threads = 0);
// `image` (already on the field's lattice) read at q + u(q) (u converted to index steps):
// what a method compares with the fixed image at each iteration.
ScalarGrid warpByField(const ScalarGrid& image, const DisplacementField& field, float outside,
                       int threads = 0);

// One level coarser: each axis halved (rounded up; an axis of 1 stays 1) after a Gaussian of
// sigma 1 voxel against aliasing; the lattice keeps its world extent (spacing doubled, centres
// moved to the 2x2x2 blocks' centres).
ScalarGrid downsampleHalf(const ScalarGrid& image, int threads = 0);
// How many pyramid levels registerImages uses for `dims`: `requested` if > 0 (capped so that
// no axis above 1 voxel drops below 8), else halve until an axis would drop below 16 voxels;
// at least 1 (the image itself).
int pyramidLevels(std::array<int, 3> dims, int requested);
// levels[0] = image, levels[i + 1] = downsampleHalf(levels[i]); `count` entries.
std::vector<ScalarGrid> imagePyramid(const ScalarGrid& image, int count, int threads = 0);
// A field resampled onto a finer lattice (trilinear in world positions; the vectors are world
// mm, so they are kept, not scaled).
DisplacementField resampleField(const DisplacementField& field, std::array<int, 3> dims,
                                const glm::dmat4& voxelToWorld, int threads = 0);

// Separable Gaussian (sigma in voxels per axis; 0 leaves that axis), clamped edges.
ScalarGrid gaussianSmooth(const ScalarGrid& image, const glm::dvec3& sigmaVoxels, int threads = 0);
void gaussianSmooth(DisplacementField& field, const glm::dvec3& sigmaVoxels, int threads = 0);
// Central differences per index axis mapped to world (mm^-1) by the inverse transpose.
std::vector<glm::vec3> worldGradient(const ScalarGrid& image, int threads = 0);

}  // namespace easel
