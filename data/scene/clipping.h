#pragma once
// Clip planes and a crop box (docs/clipping.md): parts of the scene's volumes removed from the
// picture, in world (patient LPS) millimetres, so that a viewer session's cut reproduces exactly
// under `easel render`. Every renderer turns them into one interval of each ray's parameter t
// (each piece is convex, so their intersection is one interval) and intersects its own sample
// intervals with it: samples stay on the global lattice t = k * dt, and a pixel whose ray is not
// cut is the unclipped one exactly.
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace easel {

// The kept half-space of a plane is the closed side its normal points into:
// dot(x - point, normal) >= 0. Normals need not be unit length.
struct ClipPlane {
  glm::dvec3 point{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};
  friend bool operator==(const ClipPlane&, const ClipPlane&) = default;
};

// An axis-aligned box in world space; what lies inside it (closed) is kept.
struct CropBox {
  glm::dvec3 min{0.0};
  glm::dvec3 max{0.0};
  friend bool operator==(const CropBox&, const CropBox&) = default;
};

// The shaders keep one uniform slot per plane: more would need a larger parameter block.
inline constexpr int kMaxClipPlanes = 4;

// What is wrong with one piece ("" if nothing), without its name: Clipping::problem names it, the
// scene reader reports it at the piece's JSON pointer.
std::string cropBoxProblem(const CropBox& box);      // non-finite, min > max on an axis
std::string clipPlaneProblem(const ClipPlane& plane);  // non-finite, zero-length normal
std::string clipPlaneCountProblem(std::size_t planes);  // more than kMaxClipPlanes

struct Clipping {
  std::optional<CropBox> cropBox;
  std::vector<ClipPlane> planes;

  bool active() const { return cropBox.has_value() || !planes.empty(); }
  // What is wrong ("" if nothing), naming the entry ("crop_box: min[1] = 5 > max[1] = 3",
  // "clip_planes[2]: the normal has zero length"): non-finite numbers, min > max on an axis,
  // zero-length normals, more than kMaxClipPlanes planes.
  std::string problem() const;
  // Throws easel::Error "where: problem".
  void validate(const std::string& where) const;
  friend bool operator==(const Clipping&, const Clipping&) = default;
};

// The kept part [t0, t1] of the ray origin + t * dir (world) within [t0, t1]; t0 > t1 when
// nothing is kept. Closed at both ends, in double precision (the CPU references).
struct ClipInterval {
  double t0, t1;
  bool empty() const { return !(t1 >= t0); }
};
ClipInterval clipInterval(const Clipping& clipping, const glm::dvec3& origin,
                          const glm::dvec3& dir, double t0, double t1);

}  // namespace easel
