#include "renderer/reference/reconstruct.h"

#include <algorithm>
#include <cmath>

#include "data/trilinear.h"

namespace easel {

double sampleNearest(const Volume& v, const glm::dvec3& p, int c) {
  return v.valueClamped(int(std::floor(p.x + 0.5)), int(std::floor(p.y + 0.5)),
                        int(std::floor(p.z + 0.5)), c);
}

// data/trilinear.h: clamp-to-edge as the GPU samples, all 8 taps summed.
double sampleTrilinear(const Volume& v, const glm::dvec3& p, int c) {
  return trilinearClamped(v.dims(), p, [&](int i, int j, int k) { return v.value(i, j, k, c); });
}

void bsplineWeights(double f, double w[4]) {
  const double f2 = f * f, f3 = f2 * f;
  const double g = 1.0 - f;
  w[0] = g * g * g / 6.0;
  w[1] = (3.0 * f3 - 6.0 * f2 + 4.0) / 6.0;
  w[2] = (-3.0 * f3 + 3.0 * f2 + 3.0 * f + 1.0) / 6.0;
  w[3] = f3 / 6.0;
}

double sampleBSpline64(const Volume& v, const glm::dvec3& p, int channel) {
  const glm::dvec3 b = glm::floor(p);
  const glm::dvec3 f = p - b;
  double wx[4], wy[4], wz[4];
  bsplineWeights(f.x, wx);
  bsplineWeights(f.y, wy);
  bsplineWeights(f.z, wz);
  const int i = int(b.x), j = int(b.y), k = int(b.z);
  double acc = 0.0;
  for (int c = 0; c < 4; ++c)
    for (int bb = 0; bb < 4; ++bb)
      for (int a = 0; a < 4; ++a)
        acc += wx[a] * wy[bb] * wz[c] * v.valueClamped(i + a - 1, j + bb - 1, k + c - 1, channel);
  return acc;
}

double sampleBSpline8(const Volume& v, const glm::dvec3& p, int c) {
  // Per axis the 4 weighted taps collapse into 2 linear fetches at offsets h0, h1 with weights
  // g0 = w0 + w1, g1 = w2 + w3 (all weights of a B-spline are positive, so this is exact).
  const glm::dvec3 b = glm::floor(p);
  const glm::dvec3 f = p - b;
  glm::dvec3 g0, h0, h1;
  for (int a = 0; a < 3; ++a) {
    double w[4];
    bsplineWeights(f[a], w);
    g0[a] = w[0] + w[1];
    h0[a] = b[a] - 1.0 + w[1] / g0[a];
    h1[a] = b[a] + 1.0 + w[3] / (w[2] + w[3]);
  }
  const glm::dvec3 g1 = glm::dvec3(1.0) - g0;
  double acc = 0.0;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const glm::dvec3 q(dx ? h1.x : h0.x, dy ? h1.y : h0.y, dz ? h1.z : h0.z);
        const double w = (dx ? g1.x : g0.x) * (dy ? g1.y : g0.y) * (dz ? g1.z : g0.z);
        acc += w * sampleTrilinear(v, q, c);
      }
  return acc;
}

}  // namespace easel
