#include "fusion/bsp/convex_polyhedron.h"

#include <algorithm>
#include <array>
#include <limits>

#include <glm/geometric.hpp>

namespace easel::fusion {

namespace {

// Face loops of the index-space cube (corner bits x=1, y=2, z=4), in planes() order; each is
// re-oriented below against its outward plane, so reflecting matrices need no special case.
constexpr std::array<std::array<int, 4>, 6> kBoxFaces{
    {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};

glm::dvec3 newellNormal(const std::vector<glm::dvec3>& v, std::span<const int> loop) {
  glm::dvec3 n{0.0};
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const glm::dvec3& a = v[loop[i]];
    const glm::dvec3& b = v[loop[(i + 1) % loop.size()]];
    n += glm::cross(a, b);
  }
  return n;
}

}  // namespace

ConvexPolyhedron ConvexPolyhedron::fromBox(const OrientedBox& box) {
  ConvexPolyhedron p;
  const auto corners = box.corners();
  const auto planes = box.planes();
  p.vertices.assign(corners.begin(), corners.end());
  std::array<int, 24> indices;
  const std::array<int, 6> ends{4, 8, 12, 16, 20, 24};
  for (int f = 0; f < 6; ++f) {
    const auto loop = indices.begin() + 4 * f;
    std::copy(kBoxFaces[f].begin(), kBoxFaces[f].end(), loop);
    if (glm::dot(newellNormal(p.vertices, {loop, 4}), planes[f].normal) < 0.0) {
      std::reverse(loop, loop + 4);
    }
    p.planes.push_back(planes[f]);
  }
  p.faces.assign(indices, ends);
  return p;
}

// Sum of signed tetrahedra from the vertex mean: taking the apex inside (rather than at the
// world origin) keeps the terms small for cells far from the origin.
double ConvexPolyhedron::volume() const {
  if (vertices.empty()) return 0.0;
  const glm::dvec3 c = centroid();
  double six = 0.0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const std::span<const int> f = faces[i];
    const glm::dvec3 a = vertices[f[0]] - c;
    for (std::size_t k = 1; k + 1 < f.size(); ++k) {
      six += glm::dot(a, glm::cross(vertices[f[k]] - c, vertices[f[k + 1]] - c));
    }
  }
  return six / 6.0;
}

glm::dvec3 ConvexPolyhedron::centroid() const {
  glm::dvec3 s{0.0};
  for (const auto& v : vertices) s += v;
  return vertices.empty() ? s : s / double(vertices.size());
}

bool ConvexPolyhedron::contains(const glm::dvec3& p, double eps) const {
  if (planes.empty()) return false;
  for (const Plane& pl : planes) {
    if (pl.signedDistance(p) > eps) return false;
  }
  return true;
}

std::optional<std::pair<double, double>> ConvexPolyhedron::clipRay(const glm::dvec3& o,
                                                                   const glm::dvec3& d) const {
  if (planes.empty()) return std::nullopt;
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();
  for (const Plane& pl : planes) {
    const double s = pl.signedDistance(o);
    const double rate = glm::dot(pl.normal, d);
    if (rate == 0.0) {
      if (s > 0.0) return std::nullopt;  // parallel and outside
      continue;
    }
    const double t = -s / rate;
    if (rate > 0.0) {
      t1 = std::min(t1, t);  // leaving through this face
    } else {
      t0 = std::max(t0, t);
    }
    if (t0 > t1) return std::nullopt;
  }
  return std::make_pair(t0, t1);
}

}  // namespace easel::fusion
