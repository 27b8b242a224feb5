#include "classify/gaussian_kernels.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "data/error.h"

namespace easel {

GaussianKernels gaussianKernels(double sigmaVoxels) {
  if (!(sigmaVoxels > 0.0) || !std::isfinite(sigmaVoxels))
    throw Error("gaussianKernels: sigma must be positive and finite, got " +
                std::to_string(sigmaVoxels) + " voxels");
  GaussianKernels k;
  k.radius = std::max(1, int(std::ceil(4.0 * sigmaVoxels)));
  const int n = 2 * k.radius + 1;
  k.g.assign(std::size_t(n), 0.0);
  k.d1.assign(std::size_t(n), 0.0);
  k.d2.assign(std::size_t(n), 0.0);
  const double side = std::exp(-1.0 / (2.0 * sigmaVoxels * sigmaVoxels));
  // Below this the moments M2, M4 - M2^2 are too small to divide by accurately.
  if (side < 1e-12) {
    const std::size_t c = std::size_t(k.radius);
    k.g[c] = 1.0;
    k.d1[c - 1] = -0.5;
    k.d1[c + 1] = 0.5;
    k.d2[c - 1] = 1.0;
    k.d2[c] = -2.0;
    k.d2[c + 1] = 1.0;
    return k;
  }
  double sum = 0.0;
  for (int t = -k.radius; t <= k.radius; ++t) {
    const double v = std::exp(-double(t) * t / (2.0 * sigmaVoxels * sigmaVoxels));
    k.g[std::size_t(t + k.radius)] = v;
    sum += v;
  }
  double m2 = 0.0, m4 = 0.0;
  for (int t = -k.radius; t <= k.radius; ++t) {
    double& v = k.g[std::size_t(t + k.radius)];
    v /= sum;
    const double t2 = double(t) * t;
    m2 += t2 * v;
    m4 += t2 * t2 * v;
  }
  const double c2 = 2.0 / (m4 - m2 * m2);
  for (int t = -k.radius; t <= k.radius; ++t) {
    const std::size_t i = std::size_t(t + k.radius);
    k.d1[i] = double(t) * k.g[i] / m2;
    k.d2[i] = c2 * (double(t) * t - m2) * k.g[i];
  }
  return k;
}

}  // namespace easel
