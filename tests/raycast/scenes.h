#pragma once
// Small synthetic scenes for raycaster tests: cheap on llvmpipe, with features at every scale.
#include <cmath>

#include "renderer/render_job.h"

namespace easel::test {

// A 48^3 float volume: a soft ball with a denser shell and a bar, 1.2 x 1 x 0.8 mm voxels,
// rotated so that no axis is aligned with the camera.
inline Volume blobVolume(VoxelType type = VoxelType::F32) {
  Volume v({48, 40, 44}, type);
  for (int k = 0; k < 44; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 48; ++i) {
        const double x = (i - 23.5) / 20.0, y = (j - 19.5) / 17.0, z = (k - 21.5) / 19.0;
        const double r = std::sqrt(x * x + y * y + z * z);
        double val = 0.0;
        if (r < 1.0) val = 60.0 + 120.0 * std::exp(-20.0 * (r - 0.8) * (r - 0.8));
        if (std::abs(y) < 0.15 && std::abs(z) < 0.15 && std::abs(x) < 0.9) val = 220.0;
        v.setStored(i, j, k, val);
      }
  const double c = std::cos(0.4), s = std::sin(0.4);
  glm::dmat3 dir(glm::dvec3(c, s, 0.0), glm::dvec3(-s, c, 0.0), glm::dvec3(0.0, 0.0, 1.0));
  v.setGeometry({1.2, 1.0, 0.8}, {-28.0, -18.0, -17.0}, dir);
  v.source = "test blob";
  return v;
}

inline TransferFunction blobTf() {
  return TransferFunction({{20.0, {0.2, 0.3, 0.8, 0.0}},
                           {70.0, {0.3, 0.6, 0.9, 0.02}},
                           {150.0, {0.9, 0.7, 0.3, 0.15}},
                           {230.0, {1.0, 1.0, 0.9, 0.7}}});
}

inline RenderJob blobJob(const Volume& v, int size = 96) {
  RenderJob job;
  job.volume = &v;
  job.lut = blobTf().bake(256);
  job.camera = Camera::framing(v.worldBounds(), {0.3, 1.0, -0.4}, {0.0, 0.0, 1.0}, 35.0);
  job.settings.width = job.settings.height = size;
  job.settings.step = 0.5;
  job.settings.emptySpaceSkipping = false;
  job.settings.earlyTermination = 0.99;
  job.settings.background = {0.05, 0.05, 0.1, 1.0};
  return job;
}

}  // namespace easel::test
