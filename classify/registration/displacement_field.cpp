#include "classify/registration/displacement_field.h"

#include <glm/mat4x4.hpp>

#include "data/trilinear.h"

namespace easel {

glm::dvec3 DisplacementField::sampleIndex(const glm::dvec3& q) const {
  if (u.empty()) return glm::dvec3(0.0);
  glm::dvec3 r;
  for (int c = 0; c < 3; ++c)
    r[c] = trilinearClamped(dims, q, [&](int i, int j, int k) { return u[index(i, j, k)][c]; });
  return r;
}

glm::dvec3 DisplacementField::sampleWorld(const glm::dvec3& p) const {
  if (u.empty()) return glm::dvec3(0.0);
  return sampleIndex(glm::dvec3(glm::inverse(voxelToWorld) * glm::dvec4(p, 1.0)));
}

DisplacementField zeroField(std::array<int, 3> dims, const glm::dmat4& voxelToWorld) {
  DisplacementField f;
  f.dims = dims;
  f.voxelToWorld = voxelToWorld;
  f.u.assign(std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]), glm::vec3(0.0f));
  return f;
}

glm::dvec3 SpatialTransform::map(const glm::dvec3& p) const {
  return glm::dvec3(affine * glm::dvec4(p + field.sampleWorld(p), 1.0));
}

}  // namespace easel
