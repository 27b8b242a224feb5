#pragma once
// The result of registering a moving image to a fixed one, and the convention every part of
// classify/registration shares:
//
//   T(p) = affine * (p + u(p))     p: a world point (LPS, mm) of the fixed image
//
// maps a fixed point to the moving image's world frame. `affine` is the pre-alignment (moments,
// then mutual information); u is the deformable part, a displacement in world mm sampled on the
// fixed image's lattice (trilinear between voxel centres, clamped to the edges). The moving image
// warped onto the fixed lattice is moving(T(p)): both methods register the fixed image against the
// moving image already resampled through `affine`, so u lives entirely in the fixed frame.
#include <array>
#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace easel {

struct DisplacementField {
  std::array<int, 3> dims{0, 0, 0};
  glm::dmat4 voxelToWorld{1.0};  // the fixed image's lattice
  std::vector<glm::vec3> u;      // world mm, x fastest; empty: the zero field

  std::size_t count() const { return u.size(); }
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(dims[1]) + std::size_t(j)) * std::size_t(dims[0]) +
           std::size_t(i);
  }
  // u at index position q (trilinear, clamped to the edges); zero for an empty field.
  glm::dvec3 sampleIndex(const glm::dvec3& q) const;
  // u at world point p.
  glm::dvec3 sampleWorld(const glm::dvec3& p) const;
  // Whether u is stored on exactly this lattice (not empty), so it can be read per voxel
  // instead of interpolated.
  bool storedOn(std::array<int, 3> latticeDims, const glm::dmat4& latticeToWorld) const {
    return !u.empty() && dims == latticeDims && voxelToWorld == latticeToWorld;
  }
};

// A zero field on this lattice.
DisplacementField zeroField(std::array<int, 3> dims, const glm::dmat4& voxelToWorld);

struct SpatialTransform {
  glm::dmat4 affine{1.0};   // fixed world -> moving world, applied after u
  DisplacementField field;  // on the fixed lattice; empty: affine only
  // T(p) = affine * (p + u(p)).
  glm::dvec3 map(const glm::dvec3& p) const;
};

}  // namespace easel
