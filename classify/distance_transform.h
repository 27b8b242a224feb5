#pragma once
// Exact Euclidean distance transforms on a lattice (Felzenszwalb & Huttenlocher's lower envelope
// of parabolas, one pass per axis): the distance-based de-emphasis of atlas regions of interest
// (docs/atlas-roi.md) needs the distance of every voxel to the chosen regions in millimetres.
//
// Distances are between voxel centres, with each axis weighted by its spacing (the lengths of
// voxelToWorld's columns). That is exact for orthogonal lattices, which every grid the atlas
// stage builds is; a sheared lattice (gantry tilt) gets the distance of its unsheared twin.
#include <cstdint>
#include <vector>

#include "classify/scalar_grid.h"

namespace easel {

// Squared distance from each voxel to the nearest voxel with mask != 0, in mm^2; +infinity
// everywhere when the mask is empty. mask has dims' voxel count, x fastest.
std::vector<double> squaredDistanceToMask(const std::vector<std::uint8_t>& mask,
                                          std::array<int, 3> dims, const glm::dvec3& spacing,
                                          int threads = 0);

// Signed distance on `lattice`'s grid (dims, voxelToWorld; its values are ignored): outside
// the mask the distance to the nearest mask voxel (> 0), inside minus the distance to the
// nearest voxel outside it (< 0). Neither side is empty of the other: an empty mask gives
// +infinity everywhere, a full one -infinity.
ScalarGrid signedDistance(const std::vector<std::uint8_t>& mask, const ScalarGrid& lattice,
                          int threads = 0);

}  // namespace easel
