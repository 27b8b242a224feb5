#pragma once
// Small fused scenes for the fusion tests: volumes built in memory, each with its own transform
// and transfer function, and a box mesh.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "data/mesh.h"
#include "data/phantom/phantom.h"
#include "fusion/render/fused_job.h"
#include "tests/raycast/scenes.h"

namespace easel::test {

// Rotation by `degrees` about `axis` through the origin, then a translation.
inline glm::dmat4 rigid(double degrees, glm::dvec3 axis, glm::dvec3 translation) {
  return glm::translate(glm::dmat4(1.0), translation) *
         glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis));
}

inline TransferFunction tintedTf(glm::dvec3 colour, double opacity = 0.12) {
  return TransferFunction({{30.0, {colour, 0.0}},
                           {90.0, {colour, 0.3 * opacity}},
                           {200.0, {colour, opacity}},
                           {260.0, {glm::min(colour + 0.3, glm::dvec3(1.0)), std::min(1.0, 4.0 * opacity)}}});
}

// A constant volume of `value` in a 20 mm cube at 1 mm centred on the origin (box [-10, 10]).
inline Volume constantCube(double value = 100.0) {
  Volume v({20, 20, 20}, VoxelType::F32);
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 20; ++i) v.setStored(i, j, k, value);
  v.setGeometry({1.0, 1.0, 1.0}, {-9.5, -9.5, -9.5}, glm::dmat3(1.0));
  return v;
}

// One colour and opacity for every value in [0, 200].
inline TransferFunction flatTf(glm::dvec3 colour, double opacity) {
  return TransferFunction({{0.0, {colour, opacity}}, {200.0, {colour, opacity}}});
}

struct FusedScene {
  std::vector<std::unique_ptr<Volume>> volumes;
  std::vector<std::unique_ptr<Mesh>> meshes;
  FusedJob job;

  // Adds a volume with this placement (applied after its own voxel-to-world) and TF.
  FusedVolume& add(Volume v, const glm::dmat4& placement, const TransferFunction& tf) {
    v.voxelToWorld = placement * v.voxelToWorld;
    volumes.push_back(std::make_unique<Volume>(std::move(v)));
    FusedVolume fv;
    fv.volume = volumes.back().get();
    fv.name = "volume " + std::to_string(job.volumes.size());
    job.volumes.push_back(fv);
    setTransferFunction(job, int(job.volumes.size()) - 1, tf);
    return job.volumes.back();
  }
  void frame(glm::dvec3 viewDir = {0.3, 1.0, -0.4}) {
    Bounds all{glm::dvec3(1e30), glm::dvec3(-1e30)};
    for (const auto& v : volumes) {
      all.min = glm::min(all.min, v->worldBounds().min);
      all.max = glm::max(all.max, v->worldBounds().max);
    }
    job.camera = Camera::framing(all, viewDir, {0.0, 0.0, 1.0}, 35.0);
  }
};

inline void smallSettings(FusedJob& job, int size = 96) {
  job.settings.width = job.settings.height = size;
  job.settings.step = 0.5;
  job.settings.earlyTermination = 0.99;
  job.settings.background = {0.05, 0.05, 0.1, 1.0};
  job.settings.tfTableSize = 256;
}

// Two blobs (48x40x44, 1 mm), the second rotated 30 degrees and shifted so they overlap in part.
inline FusedScene overlappingBlobs(int size = 96) {
  FusedScene s;
  smallSettings(s.job, size);
  s.add(blobVolume(), glm::dmat4(1.0), tintedTf({0.9, 0.5, 0.2}));
  s.add(blobVolume(), rigid(30.0, {0.2, 0.3, 1.0}, {18.0, 10.0, -6.0}), tintedTf({0.2, 0.6, 1.0}));
  s.frame();
  return s;
}

// A torso phantom (56^3 at 3 mm) with a high-resolution vessel phantom (48^3 at 0.6 mm) inside.
inline FusedScene nestedPhantoms(int size = 96) {
  FusedScene s;
  smallSettings(s.job, size);
  s.job.settings.step = 1.0;
  PhantomOptions torso;
  torso.dims = {56, 56, 56};
  torso.spacing = {3.0, 3.0, 3.0};
  torso.noiseHU = 0.0;
  s.add(makePhantom("torso", torso), glm::dmat4(1.0),
        TransferFunction({{150.0, {0.9, 0.85, 0.7, 0.0}}, {400.0, {1.0, 0.95, 0.85, 0.5}}}));
  PhantomOptions vessels;
  vessels.dims = {48, 48, 48};
  vessels.spacing = {0.6, 0.6, 0.6};
  vessels.noiseHU = 0.0;
  s.add(makePhantom("vessels", vessels), rigid(25.0, {0.1, 0.2, 1.0}, {8.0, -10.0, 4.0}),
        TransferFunction({{100.0, {0.8, 0.1, 0.1, 0.0}},
                          {200.0, {0.9, 0.2, 0.15, 0.3}},
                          {450.0, {1.0, 0.9, 0.8, 0.9}}}));
  s.frame({0.0, 1.0, -0.2});
  return s;
}

// An axis-aligned box [lo, hi] as 12 triangles.
inline Mesh boxMesh(glm::dvec3 lo, glm::dvec3 hi) {
  Mesh m;
  for (int c = 0; c < 8; ++c)
    m.positions.push_back(glm::vec3(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z));
  const std::uint32_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return m;
}

}  // namespace easel::test
