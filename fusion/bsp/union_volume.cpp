#include "fusion/bsp/union_volume.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace easel::fusion {

namespace {

using Real = long double;
using Vec = std::array<Real, 3>;

Real dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec scaled(const Vec& a, Real s) { return {a[0] * s, a[1] * s, a[2] * s}; }
Real length(const Vec& a) { return std::sqrt(dot(a, a)); }

// dot(n, x) <= b with |n| = 1, in coordinates centred on the scene.
struct HalfSpace {
  Vec n;
  Real b;
};

struct Point2 {
  Real x, y;
};

// The box as six half-spaces, derived here from the matrix itself (not OrientedBox::planes):
// index coordinate a of x is (row a of L^-1) . (x - t), and row a of L^-1 is
// cross(column a+1, column a+2) / det.
std::array<HalfSpace, 6> halfSpaces(const OrientedBox& box, const Vec& centre) {
  Vec col[3], t;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) col[c][r] = box.indexToWorld[c][r];
    t[c] = Real(box.indexToWorld[3][c]) - centre[c];
  }
  const Real det = dot(col[0], cross(col[1], col[2]));
  std::array<HalfSpace, 6> h;
  for (int a = 0; a < 3; ++a) {
    const Vec row = scaled(cross(col[(a + 1) % 3], col[(a + 2) % 3]), 1 / det);
    const Real len = length(row);
    const Vec n = scaled(row, 1 / len);
    // lo <= row.(x - t) <= hi
    h[2 * a + 1] = {n, (Real(box.hi[a]) + dot(row, t)) / len};
    h[2 * a] = {scaled(n, -1), -(Real(box.lo[a]) + dot(row, t)) / len};
  }
  return h;
}

// Keeps the part of a convex polygon where a.x + b.y <= c.
std::vector<Point2> clip(const std::vector<Point2>& poly, Real a, Real b, Real c) {
  std::vector<Point2> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % n];
    const Real fp = a * p.x + b * p.y - c, fq = a * q.x + b * q.y - c;
    if (fp <= 0) out.push_back(p);
    if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) {
      const Real s = fp / (fp - fq);
      out.push_back({p.x + s * (q.x - p.x), p.y + s * (q.y - p.y)});
    }
  }
  return out;
}

Real shoelace(const std::vector<Point2>& poly) {
  Real twice = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % poly.size()];
    twice += p.x * q.y - q.x * p.y;
  }
  return twice / 2;
}

class Oracle {
 public:
  Oracle(Real scale) : scale_(scale) {}

  // Volume of the intersection of the half-spaces; `kept` receives those with a facet of
  // non-zero area (the others are redundant and can be left out of every superset).
  Real volume(const std::vector<HalfSpace>& h, std::vector<HalfSpace>& kept) const {
    kept.clear();
    Real sum = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const Real area = facetArea(h, i);
      if (area > areaFloor()) {
        sum += h[i].b * area;  // h_i: the plane's distance from the (scene-centred) origin
        kept.push_back(h[i]);
      }
    }
    return sum / 3;
  }
  Real volumeFloor() const { return 1e-15L * scale_ * scale_ * scale_; }

 private:
  Real areaFloor() const { return 1e-18L * scale_ * scale_; }

  Real facetArea(const std::vector<HalfSpace>& h, std::size_t i) const {
    const Vec& n = h[i].n;
    // An orthonormal basis (u, v) of the facet's plane, origin at the foot of the scene centre.
    const int axis = std::abs(n[0]) <= std::abs(n[1]) && std::abs(n[0]) <= std::abs(n[2])
                         ? 0
                         : (std::abs(n[1]) <= std::abs(n[2]) ? 1 : 2);
    Vec e{0, 0, 0};
    e[axis] = 1;
    Vec u = cross(n, e);
    u = scaled(u, 1 / length(u));
    const Vec v = cross(n, u);
    const Vec p0 = scaled(n, h[i].b);
    const Real r = 2 * scale_;
    std::vector<Point2> poly{{-r, -r}, {r, -r}, {r, r}, {-r, r}};
    for (std::size_t j = 0; j < h.size() && !poly.empty(); ++j) {
      if (j == i) continue;
      const Real a = dot(h[j].n, u), b = dot(h[j].n, v), c = h[j].b - dot(h[j].n, p0);
      if (std::hypot(a, b) <= 1e-12L) {
        // Parallel planes: a constraint on the whole plane or none; of two coincident planes
        // facing the same way only the first keeps its facet (else it would count twice).
        const bool coincident = std::abs(c) <= 1e-12L * scale_;
        if ((!coincident && c < 0) || (coincident && dot(h[j].n, n) > 0 && j < i)) return 0;
        continue;
      }
      poly = clip(poly, a, b, c);
    }
    return poly.size() < 3 ? 0 : shoelace(poly);
  }

  Real scale_;
};

void accumulate(const Oracle& oracle, const std::vector<std::array<HalfSpace, 6>>& boxes,
                std::size_t first, const std::vector<HalfSpace>& current, int sign, Real& total) {
  std::vector<HalfSpace> h, kept;
  for (std::size_t j = first; j < boxes.size(); ++j) {
    h = current;
    h.insert(h.end(), boxes[j].begin(), boxes[j].end());
    const Real v = oracle.volume(h, kept);
    if (v <= oracle.volumeFloor()) continue;  // empty: so is every superset
    total += sign * v;
    accumulate(oracle, boxes, j + 1, kept, -sign, total);
  }
}

}  // namespace

double unionVolume(std::span<const OrientedBox> boxes) {
  if (boxes.empty()) return 0.0;
  Vec lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const OrientedBox& b : boxes) {
    for (int c = 0; c < 8; ++c) {
      const Vec idx{Real(c & 1 ? b.hi.x : b.lo.x), Real(c & 2 ? b.hi.y : b.lo.y),
                    Real(c & 4 ? b.hi.z : b.lo.z)};
      for (int r = 0; r < 3; ++r) {
        Real w = b.indexToWorld[3][r];
        for (int k = 0; k < 3; ++k) w += Real(b.indexToWorld[k][r]) * idx[k];
        lo[r] = std::min(lo[r], w);
        hi[r] = std::max(hi[r], w);
      }
    }
  }
  const Vec centre{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  const Real scale = length({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  std::vector<std::array<HalfSpace, 6>> h;
  for (const OrientedBox& b : boxes) h.push_back(halfSpaces(b, centre));
  Real total = 0;
  accumulate(Oracle(scale), h, 0, {}, 1, total);
  return double(total);
}

}  // namespace easel::fusion
