#include "classify/registration/quadrature_filters.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "classify/gaussian_kernels.h"
#include "classify/parallel_for.h"
#include "data/error.h"

namespace easel {

namespace {

struct Kernel1D {
  int radius = 0;
  std::vector<float> re, im;  // indexed t + radius; im empty: a real kernel
  std::complex<double> sum;   // of the float taps, for the DC term
};

Kernel1D makeKernel(const GaussianKernels& g, double frequency) {
  Kernel1D k;
  k.radius = g.radius;
  const std::size_t n = g.g.size();
  k.re.resize(n);
  if (frequency != 0.0) k.im.resize(n);
  double sr = 0.0, si = 0.0;
  for (int t = -g.radius; t <= g.radius; ++t) {
    const std::size_t i = std::size_t(t + g.radius);
    k.re[i] = float(g.g[i] * std::cos(frequency * t));
    sr += k.re[i];
    if (!k.im.empty()) {
      k.im[i] = float(g.g[i] * std::sin(frequency * t));
      si += k.im[i];
    }
  }
  k.sum = {sr, si};
  return k;
}

// A plane of complex values; im empty while the values are real.
struct Plane {
  std::vector<float> re, im;
};

// out = in convolved with k along `axis`, clamped edges. Templated on whether the input and the
// kernel are complex so the inner loops stay branch-free and vectorise.
template <bool InComplex, bool KComplex>
void convolveRows(const std::array<int, 3>& d, int axis, const Plane& in, const Kernel1D& k,
                  Plane& out, int threads) {
  constexpr bool OutComplex = InComplex || KComplex;
  const int nx = d[0], ny = d[1], nz = d[2];
  const int r = k.radius;
  const std::size_t n = std::size_t(nx) * std::size_t(ny) * std::size_t(nz);
  out.re.assign(n, 0.0f);
  if (OutComplex)
    out.im.assign(n, 0.0f);
  else
    out.im.clear();
  const float* kr = k.re.data();
  const float* ki = KComplex ? k.im.data() : nullptr;
  parallelFor(ny * nz, threads, [&](int row) {
    const int j = row % ny, kk = row / ny;
    const std::size_t base = std::size_t(row) * std::size_t(nx);
    float* orr = out.re.data() + base;
    float* oii = OutComplex ? out.im.data() + base : nullptr;
    // One kernel tap t over the row: out += k(t) * in, complex where either is.
    const auto addTap = [&](int t, const float* sr, const float* si) {
      const float a = kr[t + r];
      if constexpr (KComplex) {
        const float b = ki[t + r];
        for (int i = 0; i < nx; ++i) {
          if constexpr (InComplex) {
            orr[i] += a * sr[i] - b * si[i];
            oii[i] += a * si[i] + b * sr[i];
          } else {
            orr[i] += a * sr[i];
            oii[i] += b * sr[i];
          }
        }
      } else {
        for (int i = 0; i < nx; ++i) {
          orr[i] += a * sr[i];
          if constexpr (InComplex) oii[i] += a * si[i];
        }
      }
    };
    if (axis == 0) {
      // Padded copies of the row, so the tap loop needs no clamping.
      const int m = nx + 2 * r;
      const std::size_t padded = std::size_t(m);
      std::vector<float> br(padded), bi(InComplex ? padded : 0);
      for (int p = 0; p < m; ++p) {
        const std::size_t src = base + std::size_t(std::clamp(p - r, 0, nx - 1));
        br[std::size_t(p)] = in.re[src];
        if constexpr (InComplex) bi[std::size_t(p)] = in.im[src];
      }
      for (int t = -r; t <= r; ++t)
        addTap(t, br.data() + (r - t), InComplex ? bi.data() + (r - t) : nullptr);
      return;
    }
    const int len = axis == 1 ? ny : nz;
    const int pos = axis == 1 ? j : kk;
    for (int t = -r; t <= r; ++t) {
      const int q = std::clamp(pos - t, 0, len - 1);
      const std::size_t src =
          axis == 1 ? (std::size_t(kk) * std::size_t(ny) + std::size_t(q)) * std::size_t(nx)
                    : (std::size_t(q) * std::size_t(ny) + std::size_t(j)) * std::size_t(nx);
      addTap(t, in.re.data() + src, InComplex ? in.im.data() + src : nullptr);
    }
  });
}

Plane convolve(const std::array<int, 3>& d, int axis, const Plane& in, const Kernel1D& k,
               int threads) {
  Plane out;
  const bool inC = !in.im.empty(), kC = !k.im.empty();
  if (inC && kC)
    convolveRows<true, true>(d, axis, in, k, out, threads);
  else if (inC)
    convolveRows<true, false>(d, axis, in, k, out, threads);
  else if (kC)
    convolveRows<false, true>(d, axis, in, k, out, threads);
  else
    convolveRows<false, false>(d, axis, in, k, out, threads);
  return out;
}

void checkInputs(const ScalarGrid& image, const QuadratureFilterParams& params) {
  if (image.dims[0] <= 0 || image.dims[1] <= 0 || image.dims[2] <= 0 ||
      image.v.size() !=
          std::size_t(image.dims[0]) * std::size_t(image.dims[1]) * std::size_t(image.dims[2]))
    throw Error("quadratureFilter: empty grid or dims not matching its values");
  if (!(params.omega > 0.0 && params.omega < M_PI))
    throw Error("quadratureFilter: centre frequency must lie in (0, pi) rad/voxel, got " +
                std::to_string(params.omega));
  if (!(params.sigma >= 0.0) || !std::isfinite(params.sigma))
    throw Error("quadratureFilter: sigma must be >= 0 and finite, got " +
                std::to_string(params.sigma));
}

// The image less its mean: the filters ignore the mean anyway, and a large offset (HU) would
// otherwise cost float precision in the DC term's cancellation.
Plane centred(const ScalarGrid& image) {
  double sum = 0.0;
  for (float x : image.v) sum += x;
  const double mean = sum / double(image.v.size());
  Plane p;
  p.re.resize(image.v.size());
  for (std::size_t i = 0; i < image.v.size(); ++i) p.re[i] = float(double(image.v[i]) - mean);
  return p;
}

// The Gaussian term of every filter: G_sigma * f.
Plane gaussianPart(const std::array<int, 3>& d, const Plane& f, const GaussianKernels& g,
                   int threads) {
  const Kernel1D k = makeKernel(g, 0.0);
  Plane p = convolve(d, 0, f, k, threads);
  p = convolve(d, 1, p, k, threads);
  return convolve(d, 2, p, k, threads);
}

// q <- q - c G f, c the DC of the separable complex kernel over that of the Gaussian.
ComplexGrid finish(const std::array<int, 3>& d, Plane&& q, const Plane& gf,
                   const std::array<Kernel1D, 3>& kernels, const GaussianKernels& g) {
  const std::complex<double> s = kernels[0].sum * kernels[1].sum * kernels[2].sum;
  // Over the float taps actually applied, so the cancellation is exact up to rounding.
  const double gsum = makeKernel(g, 0.0).sum.real();
  const float c = float(s.real() / (gsum * gsum * gsum));
  ComplexGrid out;
  out.dims = d;
  out.re = std::move(q.re);
  out.im = std::move(q.im);
  if (out.im.empty()) out.im.assign(out.re.size(), 0.0f);
  for (std::size_t i = 0; i < out.re.size(); ++i) out.re[i] -= c * gf.re[i];
  return out;
}

std::array<Kernel1D, 3> kernelsFor(const glm::dvec3& n, double omega, const GaussianKernels& g) {
  return {makeKernel(g, omega * n.x), makeKernel(g, omega * n.y), makeKernel(g, omega * n.z)};
}

}  // namespace

std::array<glm::dvec3, 6> quadratureDirections() {
  const double a = 2.0, b = 1.0 + std::sqrt(5.0);
  const double len = std::sqrt(a * a + b * b);
  return {glm::dvec3(a, b, 0) / len,  glm::dvec3(a, -b, 0) / len, glm::dvec3(0, a, b) / len,
          glm::dvec3(0, a, -b) / len, glm::dvec3(b, 0, a) / len,  glm::dvec3(-b, 0, a) / len};
}

QuadratureResponses quadratureFilter(const ScalarGrid& image, const QuadratureFilterParams& params,
                                     int threads) {
  checkInputs(image, params);
  const GaussianKernels g = gaussianKernels(params.resolvedSigma());
  const std::array<int, 3> d = image.dims;
  const Plane f = centred(image);
  const Plane gf = gaussianPart(d, f, g, threads);
  QuadratureResponses out;
  out.omega = params.omega;
  out.directions = quadratureDirections();
  for (int pair = 0; pair < 3; ++pair) {
    const glm::dvec3& n0 = out.directions[std::size_t(2 * pair)];
    const glm::dvec3& n1 = out.directions[std::size_t(2 * pair + 1)];
    // The axis where the pair's components differ in sign; the other two kernels are shared.
    int differ = 0;
    for (int a = 0; a < 3; ++a)
      if (n0[a] != n1[a]) differ = a;
    std::array<int, 2> shared{};
    int s = 0;
    for (int a = 0; a < 3; ++a)
      if (a != differ) shared[std::size_t(s++)] = a;
    const std::array<Kernel1D, 3> k0 = kernelsFor(n0, params.omega, g);
    const std::array<Kernel1D, 3> k1 = kernelsFor(n1, params.omega, g);
    // The real kernel first keeps that pass real-to-real.
    if (!k0[std::size_t(shared[0])].im.empty()) std::swap(shared[0], shared[1]);
    Plane p = convolve(d, shared[0], f, k0[std::size_t(shared[0])], threads);
    p = convolve(d, shared[1], p, k0[std::size_t(shared[1])], threads);
    out.q[std::size_t(2 * pair)] =
        finish(d, convolve(d, differ, p, k0[std::size_t(differ)], threads), gf, k0, g);
    out.q[std::size_t(2 * pair + 1)] =
        finish(d, convolve(d, differ, p, k1[std::size_t(differ)], threads), gf, k1, g);
  }
  return out;
}

ComplexGrid quadratureFilter(const ScalarGrid& image, const glm::dvec3& direction,
                             const QuadratureFilterParams& params, int threads) {
  checkInputs(image, params);
  const double len =
      std::sqrt(direction.x * direction.x + direction.y * direction.y + direction.z * direction.z);
  if (!(len > 0.0) || !std::isfinite(len))
    throw Error("quadratureFilter: the direction must be non-zero and finite");
  const glm::dvec3 n = direction / len;
  const GaussianKernels g = gaussianKernels(params.resolvedSigma());
  const std::array<int, 3> d = image.dims;
  const Plane f = centred(image);
  const Plane gf = gaussianPart(d, f, g, threads);
  const std::array<Kernel1D, 3> k = kernelsFor(n, params.omega, g);
  std::array<int, 3> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return k[std::size_t(x)].im.empty() && !k[std::size_t(y)].im.empty();
  });
  Plane p = f;
  for (int a : order) p = convolve(d, a, p, k[std::size_t(a)], threads);
  return finish(d, std::move(p), gf, k, g);
}

std::vector<float> phaseAngle(const ComplexGrid& q) {
  std::vector<float> out(q.re.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::atan2(q.im[i], q.re[i]);
  return out;
}

std::vector<float> magnitude(const ComplexGrid& q) {
  std::vector<float> out(q.re.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::hypot(q.re[i], q.im[i]);
  return out;
}

}  // namespace easel
