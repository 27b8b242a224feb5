// Sato's measures and the single- and multi-scale filters (classify/vesselness.h); the options
// are scene settings (data/scene/vessel_settings.cpp).
#include "classify/vesselness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "classify/hessian.h"
#include "data/error.h"

namespace easel {

double satoItk(glm::dvec3 e, double alpha1, double alpha2) {
  // As ITK: min(-l2, -l1) is -l2 for ascending eigenvalues.
  const double lc = std::min(-e[1], -e[0]);
  if (!(lc > 0.0)) return 0.0;
  const double a = e[2] <= 0.0 ? alpha1 : alpha2;
  const double q = e[2] / (a * lc);
  return lc * std::exp(-0.5 * q * q);
}

double satoGamma(glm::dvec3 e, double gamma, double alpha) {
  const double l1 = e[0], l2 = e[1], l3 = e[2];
  if (!(l2 < 0.0)) return 0.0;
  const double a2 = -l2;
  double along;
  if (l3 <= 0.0)
    along = 1.0 + l3 / a2;
  else if (l3 < a2 / alpha)
    along = 1.0 - alpha * l3 / a2;
  else
    return 0.0;
  // gamma = 1 is the common case; pow is the bulk of the cost otherwise.
  if (gamma == 1.0) return -l1 * (l2 / l1) * along;
  return -l1 * std::pow(l2 / l1, gamma) * std::pow(along, gamma);
}

namespace {

int signChanges(double a, double b, double c, double d) {
  int n = 0;
  double last = a;
  for (double x : {b, c, d})
    if (x != 0.0) {
      n += (x < 0.0) != (last < 0.0);
      last = x;
    }
  return n;
}

// Whether the Hessian has two eigenvalues of the vessel's sign, which both measures need (l2 < 0
// for bright vessels). Descartes' rule of signs on the characteristic polynomial counts them
// exactly, all roots being real, for a fraction of the cost of the eigenvalues: in CT about
// half of the voxels are rejected here. Rounding can only misjudge voxels with an eigenvalue
// near 0 (where l2 ~ 0 makes the response ~0 either way).
bool mayRespond(double xx, double yy, double zz, double xy, double xz, double yz, bool dark) {
  const double c2 = xx + yy + zz;
  const double c1 = xx * yy + xx * zz + yy * zz - xy * xy - xz * xz - yz * yz;
  const double c0 = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
  // det(lambda I - H) = lambda^3 - c2 lambda^2 + c1 lambda - c0. Negative roots: sign changes of
  // its value at -lambda, (1, c2, c1, c0); positive roots: those of (1, -c2, c1, -c0).
  return dark ? signChanges(1.0, -c2, c1, -c0) >= 2 : signChanges(1.0, c2, c1, c0) >= 2;
}

struct Measure {
  const VesselnessOptions& o;
  double operator()(double xx, double yy, double zz, double xy, double xz, double yz) const {
    if (!mayRespond(xx, yy, zz, xy, xz, yz, o.polarity == VesselPolarity::Dark)) return 0.0;
    glm::dvec3 e = symmetricEigenvalues(xx, yy, zz, xy, xz, yz);
    // The eigenvalues of -H, ascending.
    if (o.polarity == VesselPolarity::Dark) e = glm::dvec3(-e[2], -e[1], -e[0]);
    return o.measure == VesselnessMeasure::SatoItk ? satoItk(e, o.alpha1, o.alpha2)
                                                   : satoGamma(e, o.gamma, o.alpha);
  }
};

std::string scaleStage(double sigma) {
  char b[64];
  std::snprintf(b, sizeof b, "vesselness (sigma %.2f mm)", sigma);
  return b;
}

// out = response at sigma (first) or max(out, response).
void accumulateScale(const ScalarGrid& in, double sigma, const VesselnessOptions& o, bool first,
                     const Progress& progress, const ProgressSpan& span, ScalarGrid& out) {
  const Measure measure{o};
  forEachHessianSlice(in, sigma, o.threads, progress, span, [&](const HessianSlice& s) {
    const std::size_t plane = std::size_t(s.nx) * std::size_t(s.ny);
    float* dst = out.v.data() + std::size_t(s.k) * plane;
    for (std::size_t p = 0; p < plane; ++p) {
      const float r = float(measure(s.xx[p], s.yy[p], s.zz[p], s.xy[p], s.xz[p], s.yz[p]));
      dst[p] = first ? r : std::max(dst[p], r);
    }
  });
}

}  // namespace

ScalarGrid vesselnessAtScale(const ScalarGrid& in, double sigmaMm, const VesselnessOptions& options,
                             const Progress& progress) {
  options.validate("vesselnessAtScale");
  ScalarGrid out = makeGrid(in.dims, in.voxelToWorld);
  accumulateScale(in, sigmaMm, options, true, progress, {0.0, 1.0, scaleStage(sigmaMm)}, out);
  return out;
}

ScalarGrid vesselness(const ScalarGrid& in, const VesselnessOptions& options,
                      const Progress& progress) {
  options.validate("vesselness");
  ScalarGrid out = makeGrid(in.dims, in.voxelToWorld);
  const std::vector<double> sigmas = options.sigmas();
  const double n = double(sigmas.size());
  for (std::size_t i = 0; i < sigmas.size(); ++i)
    accumulateScale(in, sigmas[i], options, i == 0, progress,
                    {double(i) / n, double(i + 1) / n, scaleStage(sigmas[i])}, out);
  return out;
}

}  // namespace easel
