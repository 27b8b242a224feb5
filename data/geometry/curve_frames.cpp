// rotationMinimisingFrames: the first normal is the coordinate axis least aligned with the first
// tangent, made perpendicular; each next one is the previous reflected twice (in the plane
// bisecting the segment, then in the plane bisecting the reflected and the next tangent).
#include "data/geometry/curve_frames.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "data/error.h"

namespace easel {

namespace {

glm::dvec3 perpendicularTo(const glm::dvec3& t) {
  const glm::dvec3 a = glm::abs(t);
  const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                          : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                   : glm::dvec3(0, 0, 1);
  return glm::normalize(axis - glm::dot(axis, t) * t);
}

glm::dvec3 reflect(const glm::dvec3& v, const glm::dvec3& across, double lengthSquared) {
  return v - (2.0 / lengthSquared) * glm::dot(across, v) * across;
}

}  // namespace

std::vector<CurveFrame> rotationMinimisingFrames(const std::vector<glm::dvec3>& points) {
  const std::size_t n = points.size();
  if (n < 2) throw Error("rotationMinimisingFrames: a curve needs at least 2 points");
  std::vector<glm::dvec3> dir(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const glm::dvec3 d = points[i + 1] - points[i];
    const double len = glm::length(d);
    if (!(len > 0.0) || !std::isfinite(len))
      throw Error("rotationMinimisingFrames: segment " + std::to_string(i) +
                  " has zero or non-finite length");
    dir[i] = d / len;
  }
  std::vector<CurveFrame> frames(n);
  frames[0].tangent = dir[0];
  frames[n - 1].tangent = dir[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const glm::dvec3 sum = dir[i - 1] + dir[i];
    const double len = glm::length(sum);
    frames[i].tangent = len > 1e-6 ? sum / len : dir[i - 1];
  }
  frames[0].normal = perpendicularTo(frames[0].tangent);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const glm::dvec3 v1 = points[i + 1] - points[i];
    const double c1 = glm::dot(v1, v1);
    const glm::dvec3 rL = reflect(frames[i].normal, v1, c1);
    const glm::dvec3 tL = reflect(frames[i].tangent, v1, c1);
    const glm::dvec3 v2 = frames[i + 1].tangent - tL;
    const double c2 = glm::dot(v2, v2);
    glm::dvec3 r = c2 > 1e-24 ? reflect(rL, v2, c2) : rL;
    // Keep it exactly perpendicular and unit against round-off over long streamlines.
    const glm::dvec3& t = frames[i + 1].tangent;
    r -= glm::dot(r, t) * t;
    const double len = glm::length(r);
    frames[i + 1].normal = len > 1e-12 ? r / len : perpendicularTo(t);
  }
  return frames;
}

}  // namespace easel
