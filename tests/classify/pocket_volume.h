#pragma once
// A small int16 scene for spatial conditions, cheap on llvmpipe: a soft-tissue ellipsoid in air
// holding a contrast-filled (300 HU) ball with three air pockets, on a rotated, anisotropic grid.
#include <cmath>

#include "data/volume.h"

namespace easel::test {

inline Volume pocketVolume(int n = 40) {
  Volume v({n, n, n}, VoxelType::I16);
  const double h = 0.5 * (n - 1);
  const glm::dvec3 pockets[3] = {{0.2, 0.1, 0.0}, {-0.25, 0.0, 0.15}, {0.0, -0.22, -0.2}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const glm::dvec3 p((i - h) / h, (j - h) / h, (k - h) / h);
        double hu = -1000.0;
        if (p.x * p.x / 0.8 + p.y * p.y / 0.6 + p.z * p.z / 0.9 < 1.0) hu = 40.0;
        if (glm::dot(p, p) < 0.5 * 0.5) hu = 300.0;
        for (const glm::dvec3& c : pockets)
          if (glm::dot(p - c, p - c) < 0.1 * 0.1) hu = -1000.0;
        v.setStored(i, j, k, hu);
      }
  const double c = std::cos(0.3), s = std::sin(0.3);
  v.setGeometry(
      {1.0, 1.1, 0.9}, {-20.0, -22.0, -18.0},
      glm::dmat3(glm::dvec3(c, 0.0, s), glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(-s, 0.0, c)));
  v.source = "pocket test volume";
  return v;
}

}  // namespace easel::test
