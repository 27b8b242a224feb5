#pragma once
// Rotation-minimising frames along a polyline (parallel transport by double reflection, Wang et
// al. 2008): the frame turns only as much as the curve does, so tubes neither twist along
// straight runs nor flip where the curve's Frenet frame would.
#include <glm/vec3.hpp>
#include <vector>

namespace easel {

struct CurveFrame {
  glm::dvec3 tangent{0.0};  // unit; at an interior vertex the bisector of its two segments
  glm::dvec3 normal{0.0};   // unit, perpendicular to tangent; binormal = cross(tangent, normal)
};

// One frame per point. `points` must have at least 2 entries and no two consecutive equal
// (throws easel::Error otherwise). At a 180-degree turn (the segments' directions cancel) the
// vertex takes the incoming segment's direction as its tangent.
std::vector<CurveFrame> rotationMinimisingFrames(const std::vector<glm::dvec3>& points);

}  // namespace easel
