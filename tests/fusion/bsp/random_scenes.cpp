#include "tests/fusion/bsp/random_scenes.h"

#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

namespace easel::fusion::testing {

namespace {

double uniform(std::mt19937_64& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}
int integer(std::mt19937_64& rng, int a, int b) {
  return std::uniform_int_distribution<int>(a, b)(rng);
}

glm::dmat3 randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  const glm::dquat q = glm::normalize(glm::dquat(g(rng), g(rng), g(rng), g(rng)));
  return glm::mat3_cast(q);
}

glm::dmat3 rotationAbout(const glm::dvec3& axis, double angle) {
  return glm::mat3_cast(glm::angleAxis(angle, glm::normalize(axis)));
}

glm::dvec3 randomDirection(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
}

glm::dmat4 affine(const glm::dmat3& lin, const glm::dvec3& t) {
  glm::dmat4 m(lin);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

glm::dvec3 centre(const OrientedBox& b) {
  return glm::dvec3(b.indexToWorld * glm::dvec4(0.5 * (b.lo + b.hi), 1.0));
}

OrientedBox generalBox(std::mt19937_64& rng) {
  glm::dmat3 shear(1.0);
  shear[1][0] = uniform(rng, -0.3, 0.3);
  shear[2][0] = uniform(rng, -0.3, 0.3);
  shear[2][1] = uniform(rng, -0.3, 0.3);
  glm::dmat3 scale(1.0);
  for (int a = 0; a < 3; ++a) scale[a][a] = uniform(rng, 0.4, 1.6);
  OrientedBox b;
  b.lo = glm::dvec3(-0.5);
  b.hi = glm::dvec3(integer(rng, 3, 14), integer(rng, 3, 14), integer(rng, 3, 14)) - 0.5;
  const glm::dmat3 lin = randomRotation(rng) * shear * scale;
  // Centre the box near a random point so that most boxes overlap.
  const glm::dvec3 c{uniform(rng, -6, 6), uniform(rng, -6, 6), uniform(rng, -6, 6)};
  b.indexToWorld = affine(lin, c - lin * (0.5 * (b.lo + b.hi)));
  return b;
}

OrientedBox coplanar(std::mt19937_64& rng, const OrientedBox& grid) {
  OrientedBox b = grid;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = integer(rng, -6, 4) - 0.5;
    b.hi[a] = b.lo[a] + integer(rng, 1, 8);
  }
  return b;
}

OrientedBox touching(std::mt19937_64& rng, const OrientedBox& other) {
  OrientedBox b = other;
  const int axis = integer(rng, 0, 2);
  const double len = other.hi[axis] - other.lo[axis];
  for (int a = 0; a < 3; ++a) {
    if (a == axis) continue;
    b.lo[a] = other.lo[a] + integer(rng, -3, 3);
    b.hi[a] = b.lo[a] + integer(rng, 2, 10);
  }
  const bool above = integer(rng, 0, 1) == 1;
  if (integer(rng, 0, 1) == 0) {
    // The same matrix, the index range next door.
    const double w = integer(rng, 1, 6);
    b.lo[axis] = above ? other.hi[axis] : other.lo[axis] - w;
    b.hi[axis] = above ? other.hi[axis] + w : other.lo[axis];
  } else {
    // The same index range, the matrix shifted by one box length: coplanar only up to rounding.
    const glm::dvec3 shift = glm::dvec3(other.indexToWorld[axis]) * (above ? len : -len);
    b.indexToWorld[3] += glm::dvec4(shift, 0.0);
  }
  return b;
}

OrientedBox duplicate(std::mt19937_64& rng, const OrientedBox& other) {
  OrientedBox b = other;
  if (integer(rng, 0, 1) == 0) return b;
  // The same box with index axis a reversed: a reflecting matrix with negative determinant.
  const int a = integer(rng, 0, 2);
  const glm::dvec3 col(b.indexToWorld[a]);
  const double lo = b.lo[a], hi = b.hi[a];
  b.indexToWorld[a] = glm::dvec4(-col, 0.0);
  b.lo[a] = -hi;
  b.hi[a] = -lo;
  return b;
}

OrientedBox nested(std::mt19937_64& rng, const OrientedBox& outer) {
  if (integer(rng, 0, 1) == 0) {
    // The same grid, a sub-range, sharing the outer box's faces now and then.
    OrientedBox b = outer;
    for (int a = 0; a < 3; ++a) {
      const double len = outer.hi[a] - outer.lo[a];
      const double t0 = integer(rng, 0, 2) == 0 ? 0.0 : uniform(rng, 0.0, 0.6);
      const double t1 = integer(rng, 0, 2) == 0 ? 1.0 : uniform(rng, t0 + 0.2, 1.0);
      b.lo[a] = outer.lo[a] + t0 * len;
      b.hi[a] = t1 == 1.0 ? outer.hi[a] : outer.lo[a] + t1 * len;
    }
    return b;
  }
  // A rotated cube around the outer box's centre, small enough to fit inside: its circumsphere
  // within the outer box's inscribed sphere (bounded below by the smallest face distance).
  double inner = INFINITY;
  const glm::dvec3 c = centre(outer);
  for (const Plane& p : outer.planes()) inner = std::min(inner, -p.signedDistance(c));
  const double half = 0.9 * inner / std::sqrt(3.0);
  OrientedBox b;
  b.lo = glm::dvec3(-half);
  b.hi = glm::dvec3(half);
  b.indexToWorld = affine(randomRotation(rng), c);
  return b;
}

OrientedBox nearlyParallel(std::mt19937_64& rng, const OrientedBox& other) {
  OrientedBox b = other;
  const glm::dvec3 c = centre(other);
  const glm::dmat3 r = rotationAbout(randomDirection(rng), 1e-7);
  const glm::dmat3 lin = r * glm::dmat3(other.indexToWorld);
  const glm::dvec3 t = c + r * (glm::dvec3(other.indexToWorld[3]) - c);
  b.indexToWorld = affine(lin, t);
  if (integer(rng, 0, 1) == 0) b.hi[integer(rng, 0, 2)] += integer(rng, 1, 3);
  return b;
}

OrientedBox thin(std::mt19937_64& rng) {
  OrientedBox b = generalBox(rng);
  // 1e-3 of a scene ~25 units across, measured across the faces of axis a, whatever the shear.
  const int a = integer(rng, 0, 2);
  b.hi[a] = b.lo[a] + 1.0;
  glm::dmat3 lin(b.indexToWorld);
  const glm::dvec3 n = glm::normalize(glm::cross(lin[(a + 1) % 3], lin[(a + 2) % 3]));
  lin[a] *= 0.025 / std::abs(glm::dot(lin[a], n));
  b.indexToWorld = affine(lin, glm::dvec3(b.indexToWorld[3]));
  return b;
}

OrientedBox related(std::mt19937_64& rng, SceneFamily f, const std::vector<OrientedBox>& boxes) {
  const OrientedBox& other = boxes[integer(rng, 0, int(boxes.size()) - 1)];
  switch (f) {
    case SceneFamily::Coplanar: return coplanar(rng, boxes.front());
    case SceneFamily::Touching: return touching(rng, other);
    case SceneFamily::Duplicates: return duplicate(rng, other);
    case SceneFamily::Nested: return nested(rng, other);
    case SceneFamily::NearlyParallel: return nearlyParallel(rng, other);
    case SceneFamily::Thin: return generalBox(rng);
    case SceneFamily::General: return generalBox(rng);
    case SceneFamily::Mixed: break;
  }
  constexpr SceneFamily kPick[] = {SceneFamily::Touching, SceneFamily::Duplicates,
                                   SceneFamily::Nested, SceneFamily::NearlyParallel};
  return related(rng, kPick[integer(rng, 0, 3)], boxes);
}

}  // namespace

std::string familyName(SceneFamily f) {
  switch (f) {
    case SceneFamily::General: return "General";
    case SceneFamily::Coplanar: return "Coplanar";
    case SceneFamily::Touching: return "Touching";
    case SceneFamily::Duplicates: return "Duplicates";
    case SceneFamily::Nested: return "Nested";
    case SceneFamily::NearlyParallel: return "NearlyParallel";
    case SceneFamily::Thin: return "Thin";
    case SceneFamily::Mixed: return "Mixed";
  }
  return "Unknown";
}

std::vector<OrientedBox> randomScene(std::mt19937_64& rng, int n, SceneFamily family) {
  std::vector<OrientedBox> boxes;
  if (family == SceneFamily::Coplanar) {
    boxes.push_back(generalBox(rng));
    boxes.front() = coplanar(rng, boxes.front());
  } else {
    boxes.push_back(generalBox(rng));
  }
  while (int(boxes.size()) < n) {
    // Some boxes unrelated, so that the degenerate relations meet general ones too.
    const bool relate = family != SceneFamily::General && integer(rng, 0, 9) < 7;
    boxes.push_back(relate ? related(rng, family, boxes) : generalBox(rng));
  }
  if (family == SceneFamily::Thin) boxes[integer(rng, 0, n - 1)] = thin(rng);
  return boxes;
}

}  // namespace easel::fusion::testing
