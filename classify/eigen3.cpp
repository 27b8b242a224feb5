// Eigenvalues of a symmetric 3x3: the trigonometric solution of the characteristic cubic
// (Smith 1961, as in Kopp 2008, "Efficient numerical diagonalization of hermitian 3x3
// matrices"). With m = trace / 3 and p = |A - m I|_F^2 / 6, the eigenvalues are
// m + 2 sqrt(p) cos(phi + 2 pi j / 3), phi = acos(det((A - m I) / sqrt(p)) / 2) / 3.
//
// Near a double root acos is ill-conditioned (its argument is 1 - O(gap^2)), which alone would
// leave the close pair good to only sqrt(eps) ~ 1e-8: diag(2, 1, 1) came out as 1 +- 6e-9. So
// when the pair is close (|argument| > 0.9; below, acos's error stays near round-off) the isolated
// eigenvalue, which the flat cosine there gives accurately, is kept and the pair is taken from the
// 2x2 block of A on the plane orthogonal to its eigenvector, whose eigenvalues are well
// conditioned. A triple root (p = 0) returns m.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>

#include "classify/vesselness.h"

namespace easel {
namespace {

// The two eigenvalues of `a` (unit entries scale) other than the simple eigenvalue `isolated`,
// ascending, or false when its eigenvector is not determined (a near-triple root).
bool deflatedPair(const glm::dmat3& a, double isolated, double* lo, double* hi) {
  const glm::dvec3 r0 = a[0] - glm::dvec3(isolated, 0, 0), r1 = a[1] - glm::dvec3(0, isolated, 0),
                   r2 = a[2] - glm::dvec3(0, 0, isolated);
  // A - isolated I has rank 2; its null vector is the cross product of two independent rows.
  glm::dvec3 v = glm::cross(r0, r1);
  for (const glm::dvec3& c : {glm::cross(r0, r2), glm::cross(r1, r2)})
    if (glm::dot(c, c) > glm::dot(v, v)) v = c;
  const double n2 = glm::dot(v, v);
  if (!(n2 > 1e-40)) return false;
  v /= std::sqrt(n2);
  // An orthonormal basis (u, w) of the plane orthogonal to v.
  const glm::dvec3 av = glm::abs(v);
  const glm::dvec3 e = av.x <= av.y && av.x <= av.z ? glm::dvec3(1, 0, 0)
                       : av.y <= av.z               ? glm::dvec3(0, 1, 0)
                                                    : glm::dvec3(0, 0, 1);
  const glm::dvec3 u = glm::normalize(glm::cross(v, e));
  const glm::dvec3 w = glm::cross(v, u);
  const glm::dvec3 au = a * u, aw = a * w;
  const double p = glm::dot(u, au), q = glm::dot(w, aw),
               s = 0.5 * (glm::dot(u, aw) + glm::dot(w, au));
  const double mean = 0.5 * (p + q), half = std::hypot(0.5 * (p - q), s);
  *lo = mean - half;
  *hi = mean + half;
  return true;
}

}  // namespace

glm::dvec3 symmetricEigenvalues(double xx, double yy, double zz, double xy, double xz, double yz) {
  // Scaled to a largest entry of 1, so that p^(3/2) neither overflows nor underflows.
  const double scale = std::max(
      {std::abs(xx), std::abs(yy), std::abs(zz), std::abs(xy), std::abs(xz), std::abs(yz)});
  if (scale == 0.0) return glm::dvec3(0.0);
  if (!std::isfinite(scale)) return glm::dvec3(std::numeric_limits<double>::quiet_NaN());
  const double inv = 1.0 / scale;
  xx *= inv, yy *= inv, zz *= inv, xy *= inv, xz *= inv, yz *= inv;
  const double m = (xx + yy + zz) / 3.0;
  const double a = xx - m, b = yy - m, c = zz - m;
  const double p = (a * a + b * b + c * c + 2.0 * (xy * xy + xz * xz + yz * yz)) / 6.0;
  // The spread is below the resolution of m (the largest entry is 1): a triple root.
  if (p < 1e-32) return glm::dvec3(m * scale);
  const double sp = std::sqrt(p), is = 1.0 / sp;
  const double ba = a * is, bb = b * is, bc = c * is, bxy = xy * is, bxz = xz * is, byz = yz * is;
  const double det =
      ba * (bb * bc - byz * byz) - bxy * (bxy * bc - byz * bxz) + bxz * (bxy * byz - bb * bxz);
  const double r = std::clamp(0.5 * det, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  // phi in [0, pi/3]: cos(phi) is the largest of the three cosines, cos(phi + 2 pi/3) the least.
  double l3 = m + 2.0 * sp * std::cos(phi);
  double l1 = m + 2.0 * sp * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
  double l2 = 3.0 * m - l1 - l3;
  if (std::abs(r) > 0.9) {
    const glm::dmat3 mat(xx, xy, xz, xy, yy, yz, xz, yz, zz);
    double lo, hi;
    // r > 0: l1, l2 are the close pair and l3 is isolated; r < 0: the other way round.
    if (r > 0.0 && deflatedPair(mat, l3, &lo, &hi))
      l1 = lo, l2 = hi;
    else if (r < 0.0 && deflatedPair(mat, l1, &lo, &hi))
      l2 = lo, l3 = hi;
  }
  // Rounding can swap a near-equal pair.
  if (l2 < l1) std::swap(l1, l2);
  if (l3 < l2) std::swap(l2, l3);
  if (l2 < l1) std::swap(l1, l2);
  return glm::dvec3(l1, l2, l3) * scale;
}

}  // namespace easel
