#pragma once
// Sampled Gaussian derivative kernels for the separable filters of vesselness (gaussianSmooth,
// hessian). Applied as correlations, out(i) = sum_t in(i + t) w(t) for t in [-radius, radius].
//
// Normalisation, chosen so that the discrete operators are exact on low-order polynomials in the
// interior (a sampled, truncated Gaussian is not, and the error would change with sigma):
//  - g(t) = exp(-t^2 / (2 sigma^2)) / sum: preserves constants (and, being symmetric, linears).
//  - d1(t) = t g(t) / M2, with M2 = sum t^2 g(t): sum d1 = 0 and sum t d1 = 1, so a linear
//    signal a + b i gives exactly b.
//  - d2(t) = 2 (t^2 - M2) g(t) / (M4 - M2^2), with M4 = sum t^4 g(t): sum d2 = 0, sum t d2 = 0 and
//    sum t^2 d2 = 2, so i^2 gives exactly 2 (and a cubic's second derivative is exact too).
// These equal the continuous -G', G'' shapes up to the constant factors, which the truncation
// at 4 sigma and the sampling otherwise bias (by up to ~1% at 4 sigma).
//
// radius = max(1, ceil(4 sigma)). Below sigma ~ 0.13 voxel the sampled Gaussian's side taps
// underflow, and the kernels are their sigma -> 0 limits: the identity, the central difference
// (-1/2, 0, 1/2) and (1, -2, 1).
#include <vector>

namespace easel {

struct GaussianKernels {
  int radius = 0;
  // Indexed t + radius.
  std::vector<double> g, d1, d2;
};

// Kernels for sigma in voxels (> 0 and finite; throws easel::Error otherwise).
GaussianKernels gaussianKernels(double sigmaVoxels);

}  // namespace easel
