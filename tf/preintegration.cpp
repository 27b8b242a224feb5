#include "tf/preintegration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <glm/vec3.hpp>

#include "data/error.h"
#include "tf/opacity_correction.h"

// Method (buildPreIntegrationTable).
//
// A segment from value sf to sb of length d spends d / |sb - sf| mm per unit of value, so with
// the value axis cut into the table's n-1 elementary intervals [y_j, y_j+1], the segment from
// y_f to y_f+k is the front-to-back composition of the k intervals it crosses, each traversed
// over d / k mm. All entries on one diagonal k therefore share their pieces: per diagonal we
// classify the n-1 intervals once (both directions) and form every window of k consecutive
// intervals with a two-stack sliding window of the (associative, non-invertible) "over"
// operator: at most three compositions per entry and no division by transmittance, so it stays
// stable when segments are opaque. Total O(n * (lut entries + n)).
//
// Each interval is split at the lut's own entries (where alpha and rgb stop being linear) and
// further where extinction changes quickly. On each sub-piece extinction is taken constant at
// its EXACT mean (closed form of the mean of -ln(1 - alpha) for linear alpha), so optical
// depths and hence opacities are exact; colour is linear and integrated exactly against that
// constant extinction. The only approximation is the shape of the attenuation inside a
// sub-piece, which matters only where colour varies too: second order in the sub-piece width,
// which is why sub-pieces are refined in extinction (geometric near alpha = 0 and alpha = 1).

namespace easel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Refinement of a lut piece into sub-pieces of near-constant extinction. On a sub-piece whose
// extinction changes by the relative amount rho and colour by dc, treating extinction as
// constant shifts where along it the light is absorbed; the colour error is at most about
// 0.2 * dc * rho (at optical depth ~2.4; less for thinner and for thicker pieces), whatever the
// segment length. Cutting a lut piece into N sub-pieces uniform in ln(tau + kTauFloor) divides
// both by N, so N = sqrt(0.2 * dc * total rho / kColourTolerance): only pieces where colour and
// extinction both change fast (sharp edges, which are few) get many cuts. kTauFloor keeps the
// relative change finite at alpha = 0; past kTauCap (alpha within 1.5e-8 of 1, reachable from a
// float table only by interpolating towards exactly 1) the tail is one piece. kSubPieceBudget
// bounds the total for pathological tables (alternating opaque and clear entries).
constexpr double kTauFloor = 0.005;
constexpr double kTauCap = 18.0;
constexpr double kColourTolerance = 1e-5;
constexpr int kMaxSubPieces = 512;
constexpr int kSubPieceBudget = 8;  // times (lut entries + table entries)

struct Rgba {
  glm::dvec3 c;
  double a;
};

// Front-to-back "over" of premultiplied segments.
inline Rgba over(const Rgba& front, const Rgba& back) {
  const double t = 1.0 - front.a;
  return {front.c + t * back.c, front.a + t * back.a};
}

double unit01(double x) { return x > 0.0 ? (x < 1.0 ? x : 1.0) : 0.0; }  // NaN -> 0

void validate(const TfLut& lut, double segmentLength, double unitDistance, const char* who) {
  const std::string w = who;
  if (lut.rgba.size() < 2)
    throw Error(w + ": the transfer-function table needs at least 2 entries, it has " +
                std::to_string(lut.rgba.size()));
  if (!std::isfinite(lut.lo) || !std::isfinite(lut.hi) || !(lut.hi > lut.lo))
    throw Error(w + ": the transfer-function table's range [" + std::to_string(lut.lo) + ", " +
                std::to_string(lut.hi) + "] is empty or not finite");
  if (!std::isfinite(segmentLength) || !(segmentLength > 0.0))
    throw Error(w + ": segment length " + std::to_string(segmentLength) +
                " mm must be finite and > 0");
  if (!std::isfinite(unitDistance) || !(unitDistance > 0.0))
    throw Error(w + ": opacity unit distance " + std::to_string(unitDistance) +
                " mm must be finite and > 0");
}

// The lut at fractional index x (0 <= x <= m-1), alpha and rgb clamped to [0, 1] so that
// premultiplied colour can never exceed opacity.
struct Sample {
  double a;
  glm::dvec3 c;
};
Sample lutAt(const TfLut& lut, double x) {
  const int m = int(lut.rgba.size());
  x = std::clamp(x, 0.0, double(m - 1));
  const int i = std::min(int(x), m - 2);
  const double t = x - i;
  const glm::dvec4 v = glm::dvec4(lut.rgba[std::size_t(i)]) * (1.0 - t) +
                       glm::dvec4(lut.rgba[std::size_t(i + 1)]) * t;
  return {unit01(v.a), glm::dvec3(unit01(v.r), unit01(v.g), unit01(v.b))};
}

double extinction(double alpha) { return alpha >= 1.0 ? kInf : -std::log1p(-alpha); }

// Mean of -ln(1 - alpha) for alpha linear from a to b, in units of 1/unitDistance. With
// w = 1 - alpha, r = (wb - wa) / (wb + wa): mean ln w = ln w_mid + g(r), g(r) = ((1+r)ln(1+r) -
// (1-r)ln(1-r)) / 2r - 1, whose series avoids the cancellation of nearly equal ends; alpha is
// used directly (log1p) so that tiny opacities keep their relative precision.
double meanExtinction(double a, double b) {
  if (a == b) return extinction(a);
  const double top = std::max(a, b);
  if (top >= 1.0) {
    // The singularity at w = 0 is integrable: mean ln w over [0, W] is ln W - 1.
    const double bottom = std::min(a, b);
    return bottom >= 1.0 ? kInf : 1.0 - std::log1p(-bottom);
  }
  const double r = (a - b) / (2.0 - a - b);
  const double r2 = r * r;
  double g;
  if (r2 < 1e-2) {
    g = -r2 * (1.0 / 6.0 + r2 * (1.0 / 20.0 + r2 * (1.0 / 42.0 + r2 * (1.0 / 72.0 + r2 / 110.0))));
  } else {
    g = ((1.0 + r) * std::log1p(r) - (1.0 - r) * std::log1p(-r)) / (2.0 * r) - 1.0;
  }
  return std::max(0.0, -(std::log1p(-0.5 * (a + b)) + g));
}

// A piece of an elementary interval with constant extinction: q = (its fraction of the
// interval) * (mean extinction), colour linear from lo (lower value end) to hi.
struct SubPiece {
  double q;
  glm::dvec3 lo, hi;
};

// A stretch of an elementary interval between consecutive lut entries (or the interval's ends),
// where alpha and rgb are linear: `frac` of the interval, from sa (lower value) to sb.
struct Portion {
  Sample sa, sb;
  double frac;
};

// How many sub-pieces a portion needs (see kColourTolerance), at most kMaxSubPieces; `scale` < 1
// thins them when the whole table would exceed the budget.
int portionSteps(const Portion& p, double scale) {
  const glm::dvec3 dc = p.sb.c - p.sa.c;
  const double colourChange = std::max({std::fabs(dc.r), std::fabs(dc.g), std::fabs(dc.b)});
  // Constant colour is exact for any extinction profile (C = rgb * A): no refinement needed.
  if (colourChange <= 1e-12 || p.sa.a == p.sb.a) return 1;
  auto u = [](double alpha) { return std::log1p(std::min(extinction(alpha), kTauCap) / kTauFloor); };
  const double rho = std::fabs(u(p.sb.a) - u(p.sa.a));
  const double want = std::sqrt(0.2 * colourChange * rho / kColourTolerance);
  return std::clamp(int(std::ceil(want * scale - 1e-9)), 1, kMaxSubPieces);
}

void addPortion(const Portion& p, int steps, std::vector<SubPiece>& out) {
  const Sample& sa = p.sa;
  const Sample& sb = p.sb;
  // Cut points uniform in ln(1 + tau / kTauFloor): geometric in alpha near 0 and in 1 - alpha
  // near 1, where extinction varies fastest relative to itself.
  double cuts[kMaxSubPieces + 2];
  int ncut = 0;
  cuts[ncut++] = 0.0;
  if (steps > 1) {
    const double ua = std::log1p(std::min(extinction(sa.a), kTauCap) / kTauFloor);
    const double ub = std::log1p(std::min(extinction(sb.a), kTauCap) / kTauFloor);
    for (int i = 1; i <= steps; ++i) {
      const double ui = ua + (ub - ua) * double(i) / steps;
      const double alpha = -std::expm1(-kTauFloor * std::expm1(ui));
      const double s = (alpha - sa.a) / (sb.a - sa.a);
      if (s > cuts[ncut - 1] + 1e-12 && s < 1.0 - 1e-12) cuts[ncut++] = s;
    }
  }
  cuts[ncut++] = 1.0;
  const glm::dvec3 dc = sb.c - sa.c;
  for (int i = 0; i + 1 < ncut; ++i) {
    const double s0 = cuts[i], s1 = cuts[i + 1];
    const double a0 = i == 0 ? sa.a : sa.a + (sb.a - sa.a) * s0;
    const double a1 = i + 2 == ncut ? sb.a : sa.a + (sb.a - sa.a) * s1;
    out.push_back({p.frac * (s1 - s0) * meanExtinction(a0, a1), sa.c + dc * s0, sa.c + dc * s1});
  }
}

// int_0^1 s K e^{-K s} ds given A = 1 - e^{-K}: the colour weight of a linear ramp.
inline double rampMoment(double k, double a) {
  if (k < 1e-2) return k * (0.5 - k * (1.0 / 3.0 - k * (1.0 / 8.0 - k * (1.0 / 30.0 - k / 144.0))));
  if (k == kInf) return 0.0;
  return a / k - (1.0 - a);
}

// out[f] = e[f] over e[f+1] over ... over e[f+k-1] for every full window, via per-block
// suffix and prefix aggregates (a window straddles at most two blocks of size k).
void slidingOver(const std::vector<Rgba>& e, int k, std::vector<Rgba>& suf, std::vector<Rgba>& pre,
                 std::vector<Rgba>& out) {
  const int count = int(e.size());
  for (int b0 = 0; b0 < count; b0 += k) {
    const int b1 = std::min(b0 + k, count) - 1;
    pre[std::size_t(b0)] = e[std::size_t(b0)];
    for (int i = b0 + 1; i <= b1; ++i) pre[std::size_t(i)] = over(pre[std::size_t(i - 1)], e[std::size_t(i)]);
    suf[std::size_t(b1)] = e[std::size_t(b1)];
    for (int i = b1 - 1; i >= b0; --i) suf[std::size_t(i)] = over(e[std::size_t(i)], suf[std::size_t(i + 1)]);
  }
  for (int f = 0; f + k <= count; ++f) {
    out[std::size_t(f)] = f % k == 0 ? suf[std::size_t(f)]
                                     : over(suf[std::size_t(f)], pre[std::size_t(f + k - 1)]);
  }
}

glm::vec4 store(const glm::dvec3& c, double a) {
  a = unit01(a);
  auto ch = [a](double x) { return float(std::clamp(x, 0.0, a)); };
  return glm::vec4(ch(c.r), ch(c.g), ch(c.b), float(a));
}

glm::dvec4 postClassified(const Sample& s, double stepInUnits) {
  const double a = correctedOpacity(s.a, stepInUnits);
  return glm::dvec4(s.c * a, a);
}

}  // namespace

glm::dvec4 PreIntegrationTable::sample(double front, double back) const {
  const double fx = std::clamp((front - lo) / (hi - lo) * (n - 1), 0.0, double(n - 1));
  const double fy = std::clamp((back - lo) / (hi - lo) * (n - 1), 0.0, double(n - 1));
  const int i = std::min(int(fx), n - 2), j = std::min(int(fy), n - 2);
  const double tx = fx - i, ty = fy - j;
  auto at = [&](int x, int y) { return glm::dvec4(rgba[std::size_t(y) * std::size_t(n) + std::size_t(x)]); };
  return (at(i, j) * (1.0 - tx) + at(i + 1, j) * tx) * (1.0 - ty) +
         (at(i, j + 1) * (1.0 - tx) + at(i + 1, j + 1) * tx) * ty;
}

PreIntegrationTable buildPreIntegrationTable(const TfLut& lut, int n, double segmentLength,
                                             double unitDistance) {
  const char* who = "pre-integration table";
  validate(lut, segmentLength, unitDistance, who);
  if (n > kMaxPreIntegrationEntries) {
    char sizes[96];
    std::snprintf(sizes, sizeof sizes, "n*n*16 bytes: %.1f MiB requested, %d MiB at most",
                  double(n) * n * 16.0 / (1024.0 * 1024.0),
                  kMaxPreIntegrationEntries * kMaxPreIntegrationEntries / (1024 * 1024) * 16);
    throw LimitError(std::string(who) + ": " + std::to_string(n) + " entries per axis exceed the limit of " +
                     std::to_string(kMaxPreIntegrationEntries) + " (" + sizes + ")");
  }
  if (n < 2) throw Error(std::string(who) + ": needs at least 2 entries per axis, got " + std::to_string(n));

  PreIntegrationTable table;
  table.lo = lut.lo;
  table.hi = lut.hi;
  table.n = n;
  table.segmentLength = segmentLength;
  table.rgba.assign(std::size_t(n) * std::size_t(n), glm::vec4(0.0f));

  const int m = int(lut.rgba.size());
  const double lutPerEntry = double(m - 1) / double(n - 1);  // lut index step per table entry
  auto xOf = [&](int i) { return i == n - 1 ? double(m - 1) : double(i) * lutPerEntry; };
  const double stepInUnits = segmentLength / unitDistance;

  for (int i = 0; i < n; ++i) {
    const glm::dvec4 p = postClassified(lutAt(lut, xOf(i)), stepInUnits);
    table.rgba[std::size_t(i) * std::size_t(n) + std::size_t(i)] = store(glm::dvec3(p), p.a);
  }

  // Sub-pieces of each elementary interval, independent of the diagonal.
  const int intervals = n - 1;
  std::vector<Portion> portions;
  portions.reserve(std::size_t(m + n));
  std::vector<int> firstPortion(static_cast<std::size_t>(intervals) + 1);
  for (int j = 0; j < intervals; ++j) {
    firstPortion[std::size_t(j)] = int(portions.size());
    const double x0 = xOf(j), x1 = xOf(j + 1);
    double pa = x0;
    Sample sa = lutAt(lut, pa);
    while (pa < x1) {
      const double pb = std::min(std::floor(pa) + 1.0, x1);
      const Sample sb = lutAt(lut, pb);
      portions.push_back({sa, sb, (pb - pa) / (x1 - x0)});
      pa = pb;
      sa = sb;
    }
  }
  firstPortion[std::size_t(intervals)] = int(portions.size());
  std::vector<int> steps(portions.size());
  double total = 0.0;
  for (std::size_t p = 0; p < portions.size(); ++p) total += (steps[p] = portionSteps(portions[p], 1.0));
  const double budget = double(kSubPieceBudget) * double(m + n);
  if (total > budget) {
    for (std::size_t p = 0; p < portions.size(); ++p) steps[p] = portionSteps(portions[p], budget / total);
  }
  std::vector<SubPiece> pieces;
  pieces.reserve(std::size_t(std::min(total, budget)) + portions.size());
  std::vector<int> first(static_cast<std::size_t>(intervals) + 1);
  for (int j = 0; j < intervals; ++j) {
    first[std::size_t(j)] = int(pieces.size());
    for (int p = firstPortion[std::size_t(j)]; p < firstPortion[std::size_t(j) + 1]; ++p)
      addPortion(portions[std::size_t(p)], steps[std::size_t(p)], pieces);
  }
  first[std::size_t(intervals)] = int(pieces.size());

  const std::size_t ni = static_cast<std::size_t>(intervals);
  std::vector<Rgba> fwd(ni), bwd(ni);
  std::vector<Rgba> suf(fwd.size()), pre(fwd.size()), winF(fwd.size()), winB(fwd.size());
  std::vector<double> alphaOf(pieces.size()), momentOf(pieces.size());
  for (int k = 1; k < n; ++k) {
    // Each interval is crossed over segmentLength / k mm.
    const double scale = stepInUnits / double(k);
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      // Opaque stays opaque at any length (inf * an underflowed 0 would be NaN).
      const double kp = pieces[p].q == kInf ? kInf : pieces[p].q * scale;
      const double a = kp == kInf ? 1.0 : -std::expm1(-kp);
      alphaOf[p] = a;
      momentOf[p] = rampMoment(kp, a);
    }
    for (int j = 0; j < intervals; ++j) {
      Rgba f{glm::dvec3(0.0), 0.0}, b{glm::dvec3(0.0), 0.0};
      const int p0 = first[std::size_t(j)], p1 = first[std::size_t(j) + 1];
      for (int p = p0; p < p1; ++p) {
        const SubPiece& s = pieces[std::size_t(p)];
        const double a = alphaOf[std::size_t(p)], h = momentOf[std::size_t(p)];
        f = over(f, {s.lo * a + (s.hi - s.lo) * h, a});
      }
      for (int p = p1 - 1; p >= p0; --p) {
        const SubPiece& s = pieces[std::size_t(p)];
        const double a = alphaOf[std::size_t(p)], h = momentOf[std::size_t(p)];
        b = over(b, {s.hi * a + (s.lo - s.hi) * h, a});
      }
      fwd[std::size_t(j)] = f;
      bwd[std::size_t(intervals - 1 - j)] = b;  // reversed: front (higher value) first
    }
    slidingOver(fwd, k, suf, pre, winF);
    slidingOver(bwd, k, suf, pre, winB);
    for (int lo = 0; lo + k < n; ++lo) {
      const Rgba& up = winF[std::size_t(lo)];
      const Rgba& down = winB[std::size_t(intervals - lo - k)];
      // The backward entry takes the forward opacity: the same transmittances multiplied in the
      // other order agree only to rounding, and opacity must be symmetric exactly.
      table.rgba[std::size_t(lo + k) * std::size_t(n) + std::size_t(lo)] = store(up.c, up.a);
      table.rgba[std::size_t(lo) * std::size_t(n) + std::size_t(lo + k)] = store(down.c, up.a);
    }
  }
  return table;
}

// Reference: the segment is cut at the lut's entries; on each piece w = 1 - alpha and rgb are
// linear in t, the optical depth D(t) has a closed form in long double (psi(w) = w ln w - w),
// and colour, integrated by parts, is rgb_a - rgb_b e^{-D(L)} + (rgb_b - rgb_a) / L int e^{-D},
// whose integrand is continuous (tau's log singularity at alpha = 1 is not), by adaptive Simpson.
namespace {

using LD = long double;

struct PieceDepth {
  LD wa, wb, length, unit;
  // Optical depth from the piece's front to fraction s of it.
  LD operator()(LD s) const {
    const LD ws = wa + (wb - wa) * s;
    if (std::fabs(wb - wa) <= 1e-6L * std::max(wa, wb)) {
      const LD mid = 0.5L * (wa + ws);
      return mid <= 0.0L ? LD(kInf) : -s * length / unit * std::log(mid);
    }
    auto psi = [](LD w) { return w > 0.0L ? w * std::log(w) - w : 0.0L; };
    return -(length / unit) * (psi(ws) - psi(wa)) / (wb - wa);
  }
};

template <class F>
LD simpson(const F& f, LD a, LD b, LD fa, LD fm, LD fb, LD whole, LD tol, int depth) {
  const LD m = 0.5L * (a + b), lm = 0.5L * (a + m), rm = 0.5L * (m + b);
  const LD flm = f(lm), frm = f(rm);
  const LD left = (m - a) / 6.0L * (fa + 4.0L * flm + fm);
  const LD right = (b - m) / 6.0L * (fm + 4.0L * frm + fb);
  const LD delta = left + right - whole;
  if (depth <= 0 || std::fabs(delta) <= 15.0L * tol) return left + right + delta / 15.0L;
  return simpson(f, a, m, fa, flm, fm, left, 0.5L * tol, depth - 1) +
         simpson(f, m, b, fm, frm, fb, right, 0.5L * tol, depth - 1);
}

}  // namespace

glm::dvec4 integrateSegment(const TfLut& lut, double front, double back, double segmentLength,
                            double unitDistance) {
  validate(lut, segmentLength, unitDistance, "pre-integration reference");
  if (!std::isfinite(front) || !std::isfinite(back))
    throw Error("pre-integration reference: segment values " + std::to_string(front) + ", " +
                std::to_string(back) + " must be finite");
  const int m = int(lut.rgba.size());
  const double xf = (front - lut.lo) / (lut.hi - lut.lo) * (m - 1);
  const double xb = (back - lut.lo) / (lut.hi - lut.lo) * (m - 1);
  if (xf == xb) return postClassified(lutAt(lut, xf), segmentLength / unitDistance);

  // Break points from front to back: the ends and every lut entry strictly between them (the
  // range's ends 0 and m-1 are entries, so a segment leaving the range breaks there too).
  const double lowIdx = std::max(0.0, std::floor(std::min(xf, xb)) + 1.0);
  const double highIdx = std::min(double(m - 1), std::ceil(std::max(xf, xb)) - 1.0);
  std::vector<double> xs{xf};
  if (xb > xf) {
    for (double i = lowIdx; i <= highIdx; i += 1.0) xs.push_back(i);
  } else {
    for (double i = highIdx; i >= lowIdx; i -= 1.0) xs.push_back(i);
  }
  xs.push_back(xb);

  const LD span = std::fabs(LD(xb) - LD(xf));
  LD transmittance = 1.0L;
  glm::dvec3 colour(0.0);
  // Past 1e-20 of light left nothing behind can change a double result.
  for (std::size_t p = 0; p + 1 < xs.size() && transmittance > 1e-20L; ++p) {
    const LD x0 = xs[p], x1 = xs[p + 1];
    const LD length = LD(segmentLength) * std::fabs(x1 - x0) / span;
    if (!(length > 0.0L)) continue;
    const Sample sa = lutAt(lut, double(x0)), sb = lutAt(lut, double(x1));
    const PieceDepth depth{1.0L - sa.a, 1.0L - sb.a, length, LD(unitDistance)};
    glm::dvec3 pieceColour;
    LD pieceT;
    if (depth.wa <= 0.0L && depth.wb <= 0.0L) {
      pieceColour = sa.c;  // opaque throughout: everything comes from its front
      pieceT = 0.0L;
    } else {
      pieceT = std::exp(-depth(1.0L));
      const glm::dvec3 dc = sb.c - sa.c;
      const double colourChange = std::max({std::fabs(dc.r), std::fabs(dc.g), std::fabs(dc.b)});
      LD meanT = 0.0L;
      if (colourChange > 0.0) {
        // The mean only matters scaled by the colour change and the light still arriving.
        const LD tol = std::max(1e-15L, 1e-14L / (LD(colourChange) * transmittance));
        auto t = [&](LD s) { return std::exp(-depth(s)); };
        const LD f0 = 1.0L, fm = t(0.5L), f1 = pieceT;
        const LD whole = (f0 + 4.0L * fm + f1) / 6.0L;
        meanT = simpson(t, 0.0L, 1.0L, f0, fm, f1, whole, tol, 48);
      }
      pieceColour = sa.c - sb.c * double(pieceT) + dc * double(meanT);
    }
    colour += double(transmittance) * pieceColour;
    transmittance *= pieceT;
  }
  const double a = unit01(double(1.0L - transmittance));
  auto ch = [a](double x) { return std::clamp(x, 0.0, a); };
  return glm::dvec4(ch(colour.r), ch(colour.g), ch(colour.b), a);
}

}  // namespace easel
