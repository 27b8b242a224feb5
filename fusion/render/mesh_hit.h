#pragma once
// The CPU reference of the opaque-mesh pass: the nearest triangle a ray hits, in double precision
// (Moller-Trumbore, every triangle tested), and the colour fusion composites behind the volumes.
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "data/camera.h"
#include "fusion/render/fused_job.h"

namespace easel {

struct MeshHit {
  double t = std::numeric_limits<double>::infinity();  // +inf: no surface on this ray
  glm::dvec3 colour{0.0};                              // shaded, in [0, 1]
  bool hit() const { return t < std::numeric_limits<double>::infinity(); }
};

// Moller-Trumbore in double precision, two-sided, edges and vertices included: the ray
// parameter where `ray` meets triangle (a, b, c), or false for a miss, a ray parallel to the
// triangle's plane or a degenerate triangle. t may be negative (behind the origin).
inline bool rayTriangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b,
                        const glm::dvec3& c, double* t) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 pv = glm::cross(ray.dir, e2);
  const double det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-300) return false;  // parallel, or a degenerate triangle
  const double inv = 1.0 / det;
  const glm::dvec3 s = ray.origin - a;
  const double u = glm::dot(s, pv) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(ray.dir, q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  *t = glm::dot(e2, q) * inv;
  return true;
}

// Ray parameters t >= 0 only, as the rasterised pass (nothing behind the eye or view plane).
MeshHit nearestMeshHit(const FusedJob& job, const Ray& ray);

// Headlight Lambert on the face normal, two-sided: colour * (ambient + diffuse |n . dir|),
// clamped to 1 (shaders/fusion/mesh.frag.glsl).
glm::dvec3 shadeMesh(const glm::dvec3& colour, const glm::dvec3& faceNormal,
                     const glm::dvec3& rayDir, const MeshShading& shading);

}  // namespace easel
