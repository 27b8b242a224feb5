#pragma once
// The input of the BSP: a volume's box in world space, i.e. an index-space box [lo, hi] mapped
// by the volume's voxel-to-world affine (which may rotate, scale, reflect and shear). The full
// volume is lo = -0.5, hi = dims - 0.5; a volume shrunk to its non-empty extent under its
// transfer function has a smaller [lo, hi].
#include <array>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace easel::fusion {

// Bit i set: box (volume) i. The BSP handles up to kMaxBoxes boxes.
using VolumeMask = std::uint32_t;
inline constexpr int kMaxBoxes = 32;

// A plane with a unit normal; signedDistance(x) = dot(normal, x) - offset. For a cell or box,
// normals point outwards: inside is signedDistance <= 0.
struct Plane {
  glm::dvec3 normal{0.0, 0.0, 1.0};
  double offset = 0.0;
  double signedDistance(const glm::dvec3& x) const;
};

struct OrientedBox {
  glm::dmat4 indexToWorld{1.0};  // affine, non-singular
  glm::dvec3 lo{-0.5};           // index space, lo < hi on every axis
  glm::dvec3 hi{0.5};

  // The 8 world corners, corner c has index coordinates (c&1 ? hi.x : lo.x, c&2 ..., c&4 ...).
  std::array<glm::dvec3, 8> corners() const;
  // The 6 face planes in world space, outward unit normals (correct for reflections too).
  std::array<Plane, 6> planes() const;
  // Whether world point p is inside (index coordinates within [lo, hi]).
  bool contains(const glm::dvec3& p) const;
};

}  // namespace easel::fusion
