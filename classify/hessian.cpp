// gaussianSmooth(), hessian() and the slice engine (classify/hessian.h).
#include "classify/hessian.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <vector>

#include "classify/gaussian_kernels.h"
#include "classify/vesselness.h"
#include "data/error.h"

namespace easel {
namespace {

// Weights for t = 0 .. radius of a symmetric (g, d2) or antisymmetric (d1) kernel: the passes
// fold in(+t) and in(-t) together, halving the multiplications.
struct HalfKernel {
  std::vector<double> w;
  bool odd = false;
};

HalfKernel half(const std::vector<double>& full, int radius, bool odd) {
  HalfKernel h;
  h.odd = odd;
  h.w.assign(full.begin() + radius, full.end());
  return h;
}

struct AxisKernels {
  int radius = 0;
  HalfKernel g, d1, d2;
};

AxisKernels axisKernels(double sigmaMm, double spacing) {
  const GaussianKernels k = gaussianKernels(sigmaMm / spacing);
  return {k.radius, half(k.g, k.radius, false), half(k.d1, k.radius, true),
          half(k.d2, k.radius, false)};
}

glm::dvec3 checkedSpacing(const ScalarGrid& in, const char* where) {
  const glm::dvec3 s = in.spacing();
  for (int a = 0; a < 3; ++a)
    if (!(s[a] > 0.0) || !std::isfinite(s[a])) {
      std::ostringstream m;
      m << where << ": the grid's spacing along index axis " << a << " is " << s[a]
        << " mm (voxelToWorld column " << a << "); it must be positive and finite";
      throw Error(m.str());
    }
  if (in.v.size() != std::size_t(in.dims[0]) * std::size_t(in.dims[1]) * std::size_t(in.dims[2]))
    throw Error(std::string(where) + ": the grid holds " + std::to_string(in.v.size()) +
                " values, not dims' product");
  return s;
}

void checkSigma(double sigmaMm, const char* where) {
  if (!(sigmaMm > 0.0) || !std::isfinite(sigmaMm))
    throw Error(std::string(where) + ": sigma must be positive and finite, got " +
                std::to_string(sigmaMm) + " mm");
}

// out[p] (for the non-null outputs) = sum_t w(t) in(p, clamp(k + t)) over slices of `plane`
// values: the z pass, from the float grid.
void zPass(const float* data, std::size_t plane, int nz, int k, const AxisKernels& kz, double* og,
           double* od1, double* od2) {
  const float* c = data + std::size_t(k) * plane;
  const double g0 = kz.g.w[0], e0 = kz.d2.w[0];
  for (std::size_t p = 0; p < plane; ++p) og[p] = g0 * c[p];
  if (od1) std::fill(od1, od1 + plane, 0.0);
  if (od2)
    for (std::size_t p = 0; p < plane; ++p) od2[p] = e0 * c[p];
  for (int t = 1; t <= kz.radius; ++t) {
    const float* a = data + std::size_t(std::min(k + t, nz - 1)) * plane;
    const float* b = data + std::size_t(std::max(k - t, 0)) * plane;
    const double gt = kz.g.w[std::size_t(t)];
    if (!od1) {
      for (std::size_t p = 0; p < plane; ++p) og[p] += gt * (double(a[p]) + double(b[p]));
      continue;
    }
    const double dt = kz.d1.w[std::size_t(t)], et = kz.d2.w[std::size_t(t)];
    for (std::size_t p = 0; p < plane; ++p) {
      const double s = double(a[p]) + double(b[p]), d = double(a[p]) - double(b[p]);
      og[p] += gt * s;
      od1[p] += dt * d;
      od2[p] += et * s;
    }
  }
}

// out = the kernel along y of one slice (ny rows of nx).
void yPass(const double* in, int nx, int ny, const AxisKernels& ky, const HalfKernel& w,
           double* out) {
  const std::size_t n = std::size_t(nx);
  for (int j = 0; j < ny; ++j) {
    double* o = out + std::size_t(j) * n;
    const double* c = in + std::size_t(j) * n;
    for (std::size_t i = 0; i < n; ++i) o[i] = w.w[0] * c[i];
    for (int t = 1; t <= ky.radius; ++t) {
      const double* a = in + std::size_t(std::min(j + t, ny - 1)) * n;
      const double* b = in + std::size_t(std::max(j - t, 0)) * n;
      const double wt = w.w[std::size_t(t)];
      if (w.odd)
        for (std::size_t i = 0; i < n; ++i) o[i] += wt * (a[i] - b[i]);
      else
        for (std::size_t i = 0; i < n; ++i) o[i] += wt * (a[i] + b[i]);
    }
  }
}

// The kernel along x, in place, times `scale`; `pad` has room for nx + 2 radius values.
void xPass(double* slice, int nx, int ny, const AxisKernels& kx, const HalfKernel& w, double scale,
           std::vector<double>& pad) {
  const int r = kx.radius;
  pad.resize(std::size_t(nx + 2 * r));
  for (int j = 0; j < ny; ++j) {
    double* row = slice + std::size_t(j) * std::size_t(nx);
    std::copy(row, row + nx, pad.begin() + r);
    std::fill(pad.begin(), pad.begin() + r, row[0]);
    std::fill(pad.begin() + r + nx, pad.end(), row[nx - 1]);
    const double* c = pad.data() + r;
    for (int i = 0; i < nx; ++i) row[i] = w.w[0] * c[i];
    for (int t = 1; t <= r; ++t) {
      const double wt = w.w[std::size_t(t)];
      if (w.odd)
        for (int i = 0; i < nx; ++i) row[i] += wt * (c[i + t] - c[i - t]);
      else
        for (int i = 0; i < nx; ++i) row[i] += wt * (c[i + t] + c[i - t]);
    }
    if (scale != 1.0)
      for (int i = 0; i < nx; ++i) row[i] *= scale;
  }
}

struct Buffers {
  std::vector<double> z0, z1, z2, xx, yy, zz, xy, xz, yz, pad;
  void size(std::size_t plane, bool derivatives) {
    for (auto* b : {&z0, &xx})
      if (b->size() < plane) b->resize(plane);
    if (!derivatives) return;
    for (auto* b : {&z1, &z2, &yy, &zz, &xy, &xz, &yz})
      if (b->size() < plane) b->resize(plane);
  }
};

}  // namespace

void forEachHessianSlice(const ScalarGrid& in, double sigmaMm, int threads,
                         const Progress& progress, const ProgressSpan& span,
                         const std::function<void(const HessianSlice&)>& slice) {
  checkSigma(sigmaMm, "hessian");
  const glm::dvec3 s = checkedSpacing(in, "hessian");
  const AxisKernels kx = axisKernels(sigmaMm, s.x), ky = axisKernels(sigmaMm, s.y),
                    kz = axisKernels(sigmaMm, s.z);
  const int nx = in.dims[0], ny = in.dims[1], nz = in.dims[2];
  const std::size_t plane = std::size_t(nx) * std::size_t(ny);
  // Derivatives per millimetre (1 / spacing per index step), times sigma^2.
  const double s2 = sigmaMm * sigmaMm;
  forEachSlice<Buffers>(nz, threads, progress, span, [&](int k, Buffers& b) {
    b.size(plane, true);
    zPass(in.v.data(), plane, nz, k, kz, b.z0.data(), b.z1.data(), b.z2.data());
    yPass(b.z0.data(), nx, ny, ky, ky.g, b.xx.data());
    yPass(b.z0.data(), nx, ny, ky, ky.d1, b.xy.data());
    yPass(b.z0.data(), nx, ny, ky, ky.d2, b.yy.data());
    yPass(b.z1.data(), nx, ny, ky, ky.g, b.xz.data());
    yPass(b.z1.data(), nx, ny, ky, ky.d1, b.yz.data());
    yPass(b.z2.data(), nx, ny, ky, ky.g, b.zz.data());
    xPass(b.xx.data(), nx, ny, kx, kx.d2, s2 / (s.x * s.x), b.pad);
    xPass(b.xy.data(), nx, ny, kx, kx.d1, s2 / (s.x * s.y), b.pad);
    xPass(b.yy.data(), nx, ny, kx, kx.g, s2 / (s.y * s.y), b.pad);
    xPass(b.xz.data(), nx, ny, kx, kx.d1, s2 / (s.x * s.z), b.pad);
    xPass(b.yz.data(), nx, ny, kx, kx.g, s2 / (s.y * s.z), b.pad);
    xPass(b.zz.data(), nx, ny, kx, kx.g, s2 / (s.z * s.z), b.pad);
    slice(
        {k, nx, ny, b.xx.data(), b.yy.data(), b.zz.data(), b.xy.data(), b.xz.data(), b.yz.data()});
  });
}

ScalarGrid gaussianSmooth(const ScalarGrid& in, double sigmaMm, int threads,
                          const Progress& progress) {
  if (sigmaMm == 0.0) return in;
  checkSigma(sigmaMm, "gaussianSmooth");
  const glm::dvec3 s = checkedSpacing(in, "gaussianSmooth");
  const AxisKernels kx = axisKernels(sigmaMm, s.x), ky = axisKernels(sigmaMm, s.y),
                    kz = axisKernels(sigmaMm, s.z);
  const int nx = in.dims[0], ny = in.dims[1], nz = in.dims[2];
  const std::size_t plane = std::size_t(nx) * std::size_t(ny);
  ScalarGrid out = makeGrid(in.dims, in.voxelToWorld);
  forEachSlice<Buffers>(nz, threads, progress, {0.0, 1.0, "gaussian smoothing"},
                        [&](int k, Buffers& b) {
                          b.size(plane, false);
                          zPass(in.v.data(), plane, nz, k, kz, b.z0.data(), nullptr, nullptr);
                          yPass(b.z0.data(), nx, ny, ky, ky.g, b.xx.data());
                          xPass(b.xx.data(), nx, ny, kx, kx.g, 1.0, b.pad);
                          float* o = out.v.data() + std::size_t(k) * plane;
                          for (std::size_t p = 0; p < plane; ++p) o[p] = float(b.xx[p]);
                        });
  return out;
}

HessianGrids hessian(const ScalarGrid& in, double sigmaMm, int threads, const Progress& progress) {
  checkSigma(sigmaMm, "hessian");
  HessianGrids h;
  for (ScalarGrid* g : {&h.xx, &h.yy, &h.zz, &h.xy, &h.xz, &h.yz})
    *g = makeGrid(in.dims, in.voxelToWorld);
  forEachHessianSlice(in, sigmaMm, threads, progress, {0.0, 1.0, "hessian"},
                      [&](const HessianSlice& sl) {
                        const std::size_t plane = std::size_t(sl.nx) * std::size_t(sl.ny);
                        const std::size_t o = std::size_t(sl.k) * plane;
                        for (std::size_t p = 0; p < plane; ++p) {
                          h.xx.v[o + p] = float(sl.xx[p]);
                          h.yy.v[o + p] = float(sl.yy[p]);
                          h.zz.v[o + p] = float(sl.zz[p]);
                          h.xy.v[o + p] = float(sl.xy[p]);
                          h.xz.v[o + p] = float(sl.xz[p]);
                          h.yz.v[o + p] = float(sl.yz[p]);
                        }
                      });
  return h;
}

}  // namespace easel
