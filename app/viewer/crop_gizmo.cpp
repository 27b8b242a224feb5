#include "app/viewer/crop_gizmo.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace easel {

std::optional<glm::dvec2> projectToScreen(const Camera& camera, const glm::dvec3& world,
                                          int width, int height) {
  const CameraBasis b = cameraBasis(camera);
  const glm::dvec3 rel = world - camera.eye;
  const double depth = glm::dot(rel, b.forward);
  const double h = viewPlaneHeight(camera);
  const double aspect = double(width) / double(height);
  double u = glm::dot(rel, b.right) / (h * aspect);
  double v = glm::dot(rel, b.up) / h;
  if (camera.orthographic) {
    if (depth < 0.0) return std::nullopt;  // rays start on the eye's plane
  } else {
    if (!(depth > 0.0)) return std::nullopt;
    u /= depth;
    v /= depth;
  }
  return glm::dvec2((u + 0.5) * width, (0.5 - v) * height);
}

namespace {

glm::dvec3 faceCentre(const CropBox& box, CropFace face) {
  glm::dvec3 c = 0.5 * (box.min + box.max);
  const int a = cropAxis(face);
  c[a] = isMaxFace(face) ? box.max[a] : box.min[a];
  return c;
}

}  // namespace

std::array<CropHandle, 6> cropHandles(const Camera& camera, int width, int height,
                                      const CropBox& box) {
  std::array<CropHandle, 6> handles{};
  for (int f = 0; f < 6; ++f) {
    const CropFace face = CropFace(f);
    const glm::dvec3 c = faceCentre(box, face);
    handles[std::size_t(f)] = {face, c, projectToScreen(camera, c, width, height)};
  }
  return handles;
}

std::vector<ScreenSegment> cropEdges(const Camera& camera, int width, int height,
                                     const CropBox& box) {
  std::array<std::optional<glm::dvec2>, 8> corner;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p(c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y,
                       c & 4 ? box.max.z : box.min.z);
    corner[std::size_t(c)] = projectToScreen(camera, p, width, height);
  }
  std::vector<ScreenSegment> edges;
  // Corners differing in one bit (one axis) share an edge: 12 pairs.
  for (int c = 0; c < 8; ++c)
    for (int bit : {1, 2, 4}) {
      const int d = c | bit;
      if (d == c) continue;
      const auto& a = corner[std::size_t(c)];
      const auto& b = corner[std::size_t(d)];
      if (a && b) edges.push_back({*a, *b});
    }
  return edges;
}

std::optional<CropFace> hitCropHandle(const Camera& camera, int width, int height,
                                      const CropBox& box, const glm::dvec2& mouse,
                                      double tolerancePixels) {
  const glm::dvec3 eye = camera.eye;
  std::optional<CropFace> best;
  double bestPixels = std::numeric_limits<double>::infinity();
  double bestDepth = std::numeric_limits<double>::infinity();
  for (const CropHandle& h : cropHandles(camera, width, height, box)) {
    if (!h.screen) continue;
    const double pixels = glm::length(*h.screen - mouse);
    if (pixels > tolerancePixels) continue;
    const double depth = glm::length(h.world - eye);
    // Coincident on screen (within a tenth of a pixel): the nearer one is the one seen.
    const bool tie = std::abs(pixels - bestPixels) < 0.1;
    if ((tie && depth < bestDepth) || (!tie && pixels < bestPixels)) {
      best = h.face;
      bestPixels = pixels;
      bestDepth = depth;
    }
  }
  return best;
}

CropBox dragCropFace(const Camera& camera, int width, int height, const CropBox& box,
                     CropFace face, const glm::dvec2& motionPixels, const Bounds& within,
                     double minSize) {
  const int a = cropAxis(face);
  const glm::dvec3 c = faceCentre(box, face);
  // The axis' screen direction at the handle, by a step small against the box (the projection
  // is not linear under perspective, but nearly so over a step).
  const double extent = std::max(glm::length(box.max - box.min), 1.0);
  const double stepMm = 1e-3 * extent;
  glm::dvec3 ahead = c;
  ahead[a] += stepMm;
  const auto p0 = projectToScreen(camera, c, width, height);
  const auto p1 = projectToScreen(camera, ahead, width, height);
  if (!p0 || !p1) return box;
  const glm::dvec2 perMm = (*p1 - *p0) / stepMm;  // pixels per mm along +axis
  const double lengthSquared = glm::dot(perMm, perMm);
  if (!(lengthSquared > 1e-6)) return box;  // seen end-on: motion says nothing about depth
  const double deltaMm = glm::dot(motionPixels, perMm) / lengthSquared;
  CropBox out = box;
  if (isMaxFace(face)) {
    const double lo = box.min[a] + minSize;
    out.max[a] = std::max(std::min(box.max[a] + deltaMm, within.max[a]), lo);
  } else {
    const double hi = box.max[a] - minSize;
    out.min[a] = std::min(std::max(box.min[a] + deltaMm, within.min[a]), hi);
  }
  return out;
}

}  // namespace easel
