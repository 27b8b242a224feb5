#pragma once
// A registration's transform as a file, so `easel register` can hand it to a scene and a
// registration is not repeated: the full displacement D(p) = T(p) - p (affine included) on the
// fixed image's lattice, as a 3-component float32 NIfTI. The vectors are stored in RAS, the
// frame NIfTI's sform describes (Easel's LPS x and y negated), as other tools expect of a NIfTI
// displacement field. Reading gives T(p) = p + D(p), trilinear between voxel centres: exact
// for the affine part, which is linear.
#include <filesystem>

#include "classify/registration/displacement_field.h"

namespace easel {

// easel::Error naming the file when it cannot be written (data/io/write_volume.h).
void writeTransformField(const SpatialTransform& transform, std::array<int, 3> dims,
                         const glm::dmat4& voxelToWorld, const std::filesystem::path& path);
// InputError naming the file for anything but 3 finite components per voxel, or displacements
// beyond 10 m.
SpatialTransform loadTransformField(const std::filesystem::path& path);

}  // namespace easel
