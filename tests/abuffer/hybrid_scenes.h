#pragma once
// Small hybrid scenes for the A-buffer tests: quads facing a camera on the y axis, random small
// triangles, and a constant cube volume.
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "data/mesh.h"
#include "fusion/abuffer/hybrid_job.h"
#include "tests/fusion/fused_scenes.h"

namespace easel::test {

// The quad x in [x0, x1], z in [z0, z1] in the plane y: triangles {0, 1, 2} (below the diagonal
// from (x0, z0) to (x1, z1)) and {0, 2, 3} (above it).
inline Mesh quadY(double y, double x0 = -1000.3, double x1 = 1200.7, double z0 = -1100.9,
                  double z1 = 900.2) {
  Mesh m;
  m.positions = {glm::vec3(x0, y, z0), glm::vec3(x1, y, z0), glm::vec3(x1, y, z1),
                 glm::vec3(x0, y, z1)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// A hybrid scene owning its meshes and volumes.
struct HybridScene {
  FusedScene volumes;
  std::vector<std::unique_ptr<Mesh>> meshes;
  HybridJob job;

  TranslucentMesh& addMesh(Mesh m, glm::dvec4 colour) {
    meshes.push_back(std::make_unique<Mesh>(std::move(m)));
    job.meshes.push_back(
        {meshes.back().get(), colour, "mesh " + std::to_string(job.meshes.size())});
    return job.meshes.back();
  }
  // Tables baked at job.fused.settings.tfTableSize: set the settings first.
  FusedVolume& addVolume(Volume v, const TransferFunction& tf,
                         const glm::dmat4& placement = glm::dmat4(1.0)) {
    volumes.job.settings = job.fused.settings;
    volumes.add(std::move(v), placement, tf);
    job.fused.volumes = volumes.job.volumes;
    return job.fused.volumes.back();
  }
};

// A camera at y = -100 looking along +y (z up), and settings without early termination.
inline void axisCamera(HybridJob& job, int size, bool orthographic) {
  job.fused.camera.eye = {0.0, -100.0, 0.0};
  job.fused.camera.target = {0.0, 0.0, 0.0};
  job.fused.camera.up = {0.0, 0.0, 1.0};
  job.fused.camera.orthographic = orthographic;
  job.fused.camera.orthoHeight = 40.0;
  job.fused.camera.fovYDegrees = 30.0;
  job.fused.settings.width = job.fused.settings.height = size;
  job.fused.settings.step = 0.5;
  job.fused.settings.earlyTermination = 1.0;
  job.fused.settings.background = {0.05, 0.1, 0.2, 1.0};
  job.fused.settings.tfTableSize = 256;
}

// `count` random triangles with edges of about `size` mm around points of the box [lo, hi].
inline Mesh randomTriangles(std::mt19937& rng, int count, glm::dvec3 lo, glm::dvec3 hi,
                            double size) {
  std::uniform_real_distribution<double> u(0.0, 1.0), e(-1.0, 1.0);
  Mesh m;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 c = lo + (hi - lo) * glm::dvec3(u(rng), u(rng), u(rng));
    const std::uint32_t b = std::uint32_t(m.positions.size());
    for (int k = 0; k < 3; ++k)
      m.positions.push_back(glm::vec3(c + size * glm::dvec3(e(rng), e(rng), e(rng))));
    m.triangles.push_back({b, b + 1, b + 2});
  }
  return m;
}

}  // namespace easel::test
