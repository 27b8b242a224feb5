#pragma once
// The quadrature filter set of the Morphons (Knutsson & Andersson 2005): six complex filters
// along the icosahedral directions, whose responses' local phase locates structure (edges, lines)
// independently of its contrast, and whose phase differences between two images measure their
// local shift along each direction.
//
// Each filter is a DC-free Gabor function in the grid's index space,
//
//   h_k(x) = G_sigma(x) (exp(i omega n_k.x) - c_k),   c_k = sum G exp(i omega n_k.x) / sum G,
//
// which factors into three 1D complex kernels along the index axes (plus the Gaussian term, shared
// by all six): about 1/10 of the cost of the lognormal frequency-domain filters of the papers, with
// no FFT and clamped edges instead of wrap-around. c_k is taken over the discrete, truncated
// kernels, so a constant image gives exactly zero (to rounding). Over the positive half-space
// n_k.w > 0 the response to exp(i w.x) is (nearly) exp(i w.x) H_k(w) with H_k real and positive:
// the response's phase is the signal's phase. Grids with an axis of 1 voxel work too: that axis's
// kernel sums to a real factor, so the 2D responses keep their phase.
//
// Applied as convolutions, out(x) = sum_t h(t) in(x - t), multi-threaded over rows.
#include <array>
#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

#include "classify/scalar_grid.h"

namespace easel {

// n_k = normalised (a, b, 0), (a, -b, 0), (0, a, b), (0, a, -b), (b, 0, a), (-b, 0, a) with
// a = 2, b = 1 + sqrt 5: six directions, every pair at the same angle (|n_j.n_k| = 1/sqrt 5), and
// sum n_k n_k^T = 2 I, so no direction is favoured.
std::array<glm::dvec3, 6> quadratureDirections();

struct QuadratureFilterParams {
  // Centre frequency, rad per voxel: pi/4 is a period of 8 voxels, so phase differences measure
  // shifts up to 4 voxels unambiguously, and the kernels (radius 4 sigma) stay at 23 taps.
  double omega = 0.78539816339744831;
  // Spatial sigma, voxels; 0: 2 / omega, a half-maximum bandwidth of 2 octaves (the papers'
  // lognormal filters use 2). Narrower bands (larger sigma omega) leak less into the negative
  // half-space but localise worse.
  double sigma = 0.0;
  double resolvedSigma() const { return sigma > 0.0 ? sigma : 2.0 / omega; }
};

// A complex response on a grid's lattice, x fastest.
struct ComplexGrid {
  std::array<int, 3> dims{0, 0, 0};
  std::vector<float> re, im;
  std::size_t count() const { return re.size(); }
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(dims[1]) + std::size_t(j)) * std::size_t(dims[0]) +
           std::size_t(i);
  }
};

// The responses of one image to the six filters of quadratureDirections(), in that order.
struct QuadratureResponses {
  double omega = 0.0;
  std::array<glm::dvec3, 6> directions{};
  std::array<ComplexGrid, 6> q;
};

// All six responses. Pairs of directions that share two of their three 1D kernels share those
// passes. Throws easel::Error for an empty grid or invalid parameters (omega not in (0, pi),
// sigma negative or not finite).
QuadratureResponses quadratureFilter(const ScalarGrid& image, const QuadratureFilterParams& params,
                                     int threads = 0);
// One filter along `direction` (normalised here; non-zero), for tests and other filter sets.
ComplexGrid quadratureFilter(const ScalarGrid& image, const glm::dvec3& direction,
                             const QuadratureFilterParams& params, int threads = 0);

// Local phase atan2(im, re) in (-pi, pi] (0 where the response is 0) and magnitude.
std::vector<float> phaseAngle(const ComplexGrid& q);
std::vector<float> magnitude(const ComplexGrid& q);

}  // namespace easel
