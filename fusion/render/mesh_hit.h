#pragma once
// The CPU reference of the opaque-mesh pass: the nearest triangle a ray hits, in double precision
// (Moller-Trumbore, every triangle tested), and the colour fusion composites behind the volumes.
#include <limits>

#include <glm/vec3.hpp>

#include "data/camera.h"
#include "fusion/render/fused_job.h"

namespace easel {

struct MeshHit {
  double t = std::numeric_limits<double>::infinity();  // +inf: no surface on this ray
  glm::dvec3 colour{0.0};                              // shaded, in [0, 1]
  bool hit() const { return t < std::numeric_limits<double>::infinity(); }
};

// Ray parameters t >= 0 only, as the rasterised pass (nothing behind the eye or view plane).
MeshHit nearestMeshHit(const FusedJob& job, const Ray& ray);

// Headlight Lambert on the face normal, two-sided: colour * (ambient + diffuse |n . dir|),
// clamped to 1 (shaders/fusion/mesh.frag.glsl).
glm::dvec3 shadeMesh(const glm::dvec3& colour, const glm::dvec3& faceNormal,
                     const glm::dvec3& rayDir, const MeshShading& shading);

}  // namespace easel
