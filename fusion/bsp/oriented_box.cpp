#include "fusion/bsp/oriented_box.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace easel::fusion {

double Plane::signedDistance(const glm::dvec3& x) const { return glm::dot(normal, x) - offset; }

namespace {

glm::dvec3 toWorld(const glm::dmat4& m, const glm::dvec3& idx) {
  return glm::dvec3(m * glm::dvec4(idx, 1.0));
}

}  // namespace

std::array<glm::dvec3, 8> OrientedBox::corners() const {
  std::array<glm::dvec3, 8> c;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 idx{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
    c[i] = toWorld(indexToWorld, idx);
  }
  return c;
}

// Planes 2a and 2a+1 are the lo and hi faces of index axis a. The outward normal of the hi face
// is the world gradient of index coordinate a, i.e. row a of the inverse linear part, which is
// cross(column a+1, column a+2) / det: the sign of det keeps it outward under reflections, and
// the cross product avoids forming the inverse. Dividing by the length (not glm::normalize's
// multiply by inversesqrt) keeps axis-aligned normals exactly +-1, so that coplanar faces of
// axis-aligned boxes give bitwise equal planes.
std::array<Plane, 6> OrientedBox::planes() const {
  const glm::dmat3 lin(indexToWorld);
  const double sign = glm::determinant(lin) < 0.0 ? -1.0 : 1.0;
  const glm::dvec3 mid = 0.5 * (lo + hi);
  std::array<Plane, 6> p;
  for (int a = 0; a < 3; ++a) {
    glm::dvec3 n = sign * glm::cross(lin[(a + 1) % 3], lin[(a + 2) % 3]);
    n /= glm::length(n);
    glm::dvec3 loFace = mid, hiFace = mid;
    loFace[a] = lo[a];
    hiFace[a] = hi[a];
    p[2 * a].normal = -n;
    p[2 * a].offset = glm::dot(-n, toWorld(indexToWorld, loFace));
    p[2 * a + 1].normal = n;
    p[2 * a + 1].offset = glm::dot(n, toWorld(indexToWorld, hiFace));
  }
  return p;
}

bool OrientedBox::contains(const glm::dvec3& p) const {
  const glm::dvec3 idx = glm::dvec3(glm::inverse(indexToWorld) * glm::dvec4(p, 1.0));
  for (int a = 0; a < 3; ++a) {
    if (!(idx[a] >= lo[a] && idx[a] <= hi[a])) return false;
  }
  return true;
}

}  // namespace easel::fusion
