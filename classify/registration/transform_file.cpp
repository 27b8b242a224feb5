#include "classify/registration/transform_file.h"

#include <cmath>

#include "classify/parallel_for.h"
#include "data/error.h"
#include "data/io/load_volume.h"
#include "data/io/write_volume.h"

namespace easel {

namespace {
// LPS <-> RAS for vectors: x and y change sign (its own inverse).
glm::dvec3 flipXY(const glm::dvec3& v) { return {-v.x, -v.y, v.z}; }
constexpr double kMaxDisplacementMm = 1e4;
}  // namespace

void writeTransformField(const SpatialTransform& t, std::array<int, 3> dims,
                         const glm::dmat4& voxelToWorld, const std::filesystem::path& path) {
  Volume v(dims, VoxelType::F32, 3);
  v.voxelToWorld = voxelToWorld;
  float* out = v.as<float>();
  const bool direct = t.field.storedOn(dims, voxelToWorld);
  parallelFor(dims[2], 0, [&](int k) {
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const glm::dvec3 p(voxelToWorld * glm::dvec4(i, j, k, 1.0));
        glm::dvec3 q = p;
        if (direct)
          q += glm::dvec3(t.field.u[t.field.index(i, j, k)]);
        else
          q += t.field.sampleWorld(p);
        const glm::dvec3 d = flipXY(glm::dvec3(t.affine * glm::dvec4(q, 1.0)) - p);
        const std::size_t n =
            3 * ((std::size_t(k) * std::size_t(dims[1]) + std::size_t(j)) * std::size_t(dims[0]) +
                 std::size_t(i));
        for (int c = 0; c < 3; ++c) out[n + std::size_t(c)] = float(d[c]);
      }
  });
  writeVolume(v, path);
}

SpatialTransform loadTransformField(const std::filesystem::path& path) {
  const Volume v = loadVolume(path);
  if (v.components() != 3)
    throw InputError(path.string(),
                     "a displacement field has 3 components per voxel (x, y, z "
                     "in mm); this file has " +
                         std::to_string(v.components()));
  SpatialTransform t;
  t.field = zeroField(v.dims(), v.voxelToWorld);
  const std::array<int, 3>& d = v.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const glm::dvec3 r(v.value(i, j, k, 0), v.value(i, j, k, 1), v.value(i, j, k, 2));
        for (int c = 0; c < 3; ++c)
          if (!std::isfinite(r[c]) || std::abs(r[c]) > kMaxDisplacementMm)
            throw InputError(path.string(),
                             "voxel (" + std::to_string(i) + ", " + std::to_string(j) + ", " +
                                 std::to_string(k) + ") holds displacement " +
                                 std::to_string(r[c]) +
                                 " mm; a displacement field must be finite and within 10 m");
        t.field.u[t.field.index(i, j, k)] = glm::vec3(flipXY(r));
      }
  return t;
}

}  // namespace easel
