#include "classify/vessel_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <numbers>
#include <sstream>

#include "classify/parallel_for.h"
#include "data/error.h"

namespace easel {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string dimsText(const std::array<int, 3>& d) {
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
}

void requireThreshold(double threshold, const char* what) {
  if (!(threshold > 0.0 && threshold <= 1.0))
    throw Error(std::string(what) + ": visibility threshold " + number(threshold) +
                " is outside (0, 1]");
}

double ratio(double num, double den) { return den > 0.0 ? num / den : kNaN; }

// Two unit vectors completing the unit tangent t to an orthonormal frame.
void perpendicularBasis(glm::dvec3 t, glm::dvec3* u, glm::dvec3* v) {
  const glm::dvec3 a = std::abs(t.x) <= std::abs(t.y) && std::abs(t.x) <= std::abs(t.z)
                           ? glm::dvec3(1, 0, 0)
                       : std::abs(t.y) <= std::abs(t.z) ? glm::dvec3(0, 1, 0)
                                                        : glm::dvec3(0, 0, 1);
  *u = glm::normalize(glm::cross(t, a));
  *v = glm::cross(t, *u);
}

struct RaySetup {
  const OpacityAt* opacity;
  double threshold, step, tolerance, cap;
};

// Distance from p along unit d to where the opacity first drops below the threshold; the cap
// (and *saturated) when it never does before the cap.
double rayLength(const RaySetup& s, glm::dvec3 p, glm::dvec3 d, bool* saturated) {
  auto visible = [&](double r) { return (*s.opacity)(p + r * d) >= s.threshold; };
  double lo = 0.0;
  for (long k = 1;; ++k) {
    // k * step rather than a running sum, so long rays do not drift.
    const double r = std::min(double(k) * s.step, s.cap);
    if (!visible(r)) {
      double hi = r;
      while (hi - lo > s.tolerance) {
        const double mid = 0.5 * (lo + hi);
        (visible(mid) ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    lo = r;
    if (r >= s.cap) {
      *saturated = true;
      return s.cap;
    }
  }
}

struct PointResult {
  bool visible = false;
  bool measured = false;
  int saturated = 0;
  double diameter = 0.0;
};

std::vector<glm::dvec3> unitTangents(const CentrelineBranch& b) {
  const std::size_t n = b.points.size();
  std::vector<glm::dvec3> t(n, glm::dvec3(0.0));
  for (std::size_t i = 0; i < n; ++i) {
    glm::dvec3 raw;
    if (!b.tangents.empty()) {
      raw = b.tangents[i];
    } else if (n >= 2) {
      raw = b.points[std::min(i + 1, n - 1)] - b.points[i > 0 ? i - 1 : 0];
    } else {
      continue;  // one point and no tangent: nothing to measure across
    }
    const double len = glm::length(raw);
    // A zero or non-finite tangent leaves the point unmeasured rather than failing the run.
    if (len > 0.0 && std::isfinite(len)) t[i] = raw / len;
  }
  return t;
}

void requireUsable(const CentrelineBranch& b) {
  const std::string where = "vessel metrics: branch '" + b.name + "'";
  if (!(b.trueRadius > 0.0) || !std::isfinite(b.trueRadius))
    throw Error(where + ": true radius " + number(b.trueRadius) + " mm is not positive");
  if (!b.tangents.empty() && b.tangents.size() != b.points.size())
    throw Error(where + ": " + std::to_string(b.tangents.size()) + " tangents for " +
                std::to_string(b.points.size()) + " points");
  for (std::size_t i = 0; i < b.points.size(); ++i) {
    const glm::dvec3& p = b.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(where + ": point " + std::to_string(i) + " is not finite");
  }
}

}  // namespace

double visibilityThreshold(double widgetPeakOpacity) {
  if (!(widgetPeakOpacity > 0.0 && widgetPeakOpacity <= 1.0))
    throw Error("vessel metrics: widget peak opacity " + number(widgetPeakOpacity) +
                " is outside (0, 1]");
  return 0.5 * widgetPeakOpacity;
}

std::vector<BranchMetrics> measureBranches(const std::vector<CentrelineBranch>& branches,
                                           const OpacityAt& opacity, double threshold,
                                           const LumenOptions& o) {
  requireThreshold(threshold, "vessel metrics");
  if (!(o.step > 0.0) || !std::isfinite(o.step))
    throw Error("vessel metrics: ray step " + number(o.step) + " mm is not positive");
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
    throw Error("vessel metrics: bisection tolerance " + number(o.tolerance) +
                " mm is not positive");
  if (o.directions < 1)
    throw Error("vessel metrics: " + std::to_string(o.directions) + " ray directions (need >= 1)");
  if (!(o.capFactor >= 0.0 && o.capOffset >= 0.0 && o.capFactor + o.capOffset > 0.0) ||
      !std::isfinite(o.capFactor) || !std::isfinite(o.capOffset))
    throw Error("vessel metrics: ray cap " + number(o.capFactor) + " * radius + " +
                number(o.capOffset) + " mm is not positive");
  if (!branches.empty() && !opacity) throw Error("vessel metrics: no opacity function");

  struct Job {
    std::size_t branch, point;
  };
  std::vector<Job> jobs;
  std::vector<std::vector<glm::dvec3>> tangents(branches.size());
  for (std::size_t b = 0; b < branches.size(); ++b) {
    requireUsable(branches[b]);
    tangents[b] = unitTangents(branches[b]);
    for (std::size_t p = 0; p < branches[b].points.size(); ++p) jobs.push_back({b, p});
  }
  if (jobs.size() > std::size_t(std::numeric_limits<int>::max()))
    throw Error("vessel metrics: too many centreline points (" + std::to_string(jobs.size()) + ")");

  std::vector<PointResult> results(jobs.size());
  parallelFor(int(jobs.size()), o.threads, [&](int j) {
    const CentrelineBranch& b = branches[jobs[std::size_t(j)].branch];
    const std::size_t p = jobs[std::size_t(j)].point;
    PointResult& r = results[std::size_t(j)];
    const glm::dvec3 centre = b.points[p];
    r.visible = opacity(centre) >= threshold;  // false for NaN
    const glm::dvec3 t = tangents[jobs[std::size_t(j)].branch][p];
    if (!r.visible || t == glm::dvec3(0.0)) return;
    glm::dvec3 u, v;
    perpendicularBasis(t, &u, &v);
    const RaySetup setup{&opacity, threshold, o.step, o.tolerance,
                         o.capFactor * b.trueRadius + o.capOffset};
    double sum = 0.0;
    for (int m = 0; m < o.directions; ++m) {
      const double a = 2.0 * std::numbers::pi * double(m) / double(o.directions);
      bool saturated = false;
      sum += rayLength(setup, centre, std::cos(a) * u + std::sin(a) * v, &saturated);
      r.saturated += saturated ? 1 : 0;
    }
    r.measured = true;
    r.diameter = 2.0 * sum / double(o.directions);
  });

  std::vector<BranchMetrics> out(branches.size());
  for (std::size_t b = 0; b < branches.size(); ++b) {
    out[b].name = branches[b].name;
    out[b].points = int(branches[b].points.size());
    out[b].trueDiameter = 2.0 * branches[b].trueRadius;
  }
  // Summed in point order, so the result does not depend on the thread count.
  std::vector<double> diameterSum(branches.size(), 0.0);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    BranchMetrics& m = out[jobs[j].branch];
    const PointResult& r = results[j];
    m.visible += r.visible ? 1 : 0;
    if (!r.measured) continue;
    ++m.measured;
    m.rays += o.directions;
    m.saturatedRays += r.saturated;
    diameterSum[jobs[j].branch] += r.diameter;
  }
  for (std::size_t b = 0; b < branches.size(); ++b) {
    BranchMetrics& m = out[b];
    m.visibleFraction = ratio(m.visible, m.points);
    m.apparentDiameter = ratio(diameterSum[b], m.measured);
    m.diameterRatio = m.measured > 0 ? m.apparentDiameter / m.trueDiameter : kNaN;
  }
  return out;
}

VesselMetricsSummary summarizeBranches(const std::vector<BranchMetrics>& metrics) {
  VesselMetricsSummary s;
  double errorSum = 0.0, ratioSum = 0.0;
  for (const BranchMetrics& m : metrics) {
    ++s.branches;
    s.points += m.points;
    s.visible += m.visible;
    s.rays += m.rays;
    s.saturatedRays += m.saturatedRays;
    if (m.measured <= 0) continue;
    ++s.measuredBranches;
    errorSum += std::abs(m.apparentDiameter - m.trueDiameter);
    ratioSum += m.diameterRatio;
  }
  s.visibleFraction = ratio(s.visible, s.points);
  s.meanAbsDiameterError = ratio(errorSum, s.measuredBranches);
  s.meanDiameterRatio = ratio(ratioSum, s.measuredBranches);
  return s;
}

std::vector<CentrelineBranch> centrelinesOfSegments(const std::vector<VesselSegment>& segments,
                                                    double spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw Error("vessel metrics: centreline spacing " + number(spacing) + " mm is not positive");
  std::vector<CentrelineBranch> out;
  out.reserve(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const VesselSegment& s = segments[i];
    CentrelineBranch b;
    b.name = "segment " + std::to_string(i);
    b.trueRadius = s.radius;
    const glm::dvec3 axis = s.end - s.start;
    const double length = glm::length(axis);
    const double usable = length - 2.0 * s.radius;
    if (length > 0.0 && usable >= 0.0) {
      const glm::dvec3 dir = axis / length;
      // The 1e-9 keeps a sample that lands on the far end of the usable stretch by arithmetic.
      const long count = long(std::floor(usable / spacing + 1e-9)) + 1;
      for (long m = 0; m < count; ++m) {
        b.points.push_back(s.start + dir * (s.radius + double(m) * spacing));
        b.tangents.push_back(dir);
      }
    }
    out.push_back(std::move(b));
  }
  return out;
}

MaskMetrics measureMask(const Volume& grid, const Volume& mask, const OpacityAt& opacity,
                        double threshold, const std::string& name,
                        const MaskMetricsOptions& options) {
  const std::string where = "vessel metrics: mask '" + name + "'";
  requireThreshold(threshold, where.c_str());
  if (!(options.margin >= 0.0) || !std::isfinite(options.margin))
    throw Error(where + ": margin " + number(options.margin) + " mm is negative or not finite");
  if (mask.type() != VoxelType::U8 || mask.components() != 1)
    throw Error(where + " is " + voxelTypeName(mask.type()) + " with " +
                std::to_string(mask.components()) +
                " component(s); expected a single-component uint8 label mask");
  if (mask.dims() != grid.dims())
    throw Error(where + " is " + dimsText(mask.dims()) +
                " voxels but the grid it is measured on is " + dimsText(grid.dims()));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r)
      if (!(std::abs(mask.voxelToWorld[c][r] - grid.voxelToWorld[c][r]) <= 1e-3))
        throw Error(where + ": voxelToWorld differs from the grid's (row " + std::to_string(r) +
                    ", column " + std::to_string(c) + ": " + number(mask.voxelToWorld[c][r]) +
                    " vs " + number(grid.voxelToWorld[c][r]) + ")");

  MaskMetrics out;
  out.name = name;
  const std::array<int, 3> d = mask.dims();
  if (mask.voxelCount() == 0) {
    out.visibleFraction = out.equivalentDiameterRatio = kNaN;
    return out;
  }
  if (!opacity) throw Error(where + ": no opacity function");
  const std::uint8_t* in = mask.as<std::uint8_t>();
  auto index = [&](int i, int j, int k) {
    return std::size_t(i) +
           std::size_t(d[0]) * (std::size_t(j) + std::size_t(d[1]) * std::size_t(k));
  };

  // Ball of offsets within the margin, by slice offset. The extent along axis a of
  // {o : |L o| <= margin} is margin * |row a of L^-1|.
  const glm::dmat3 L(mask.voxelToWorld);
  const glm::dmat3 Linv = glm::inverse(L);
  int reach[3];
  for (int a = 0; a < 3; ++a) {
    const double row = glm::length(glm::dvec3(Linv[0][a], Linv[1][a], Linv[2][a]));
    reach[a] = int(std::min(std::floor(options.margin * row + 1e-9), double(d[a])));
  }
  struct Offset {
    int di, dj;
  };
  std::vector<std::vector<Offset>> ball(std::size_t(2 * reach[2] + 1));
  for (int c = -reach[2]; c <= reach[2]; ++c)
    for (int b = -reach[1]; b <= reach[1]; ++b)
      for (int a = -reach[0]; a <= reach[0]; ++a)
        if ((a || b || c) && glm::length(L * glm::dvec3(a, b, c)) <= options.margin * (1 + 1e-12))
          ball[std::size_t(c + reach[2])].push_back({a, b});

  // Sources of the band: on an orthogonal grid the nearest mask voxel to an outside voxel always
  // has an outside in-grid face neighbour (a step towards the outside voxel would be closer), so
  // the surface suffices; with shear that argument fails, and every mask voxel is a source.
  const bool orthogonal = std::abs(glm::dot(glm::normalize(L[0]), glm::normalize(L[1]))) < 1e-9 &&
                          std::abs(glm::dot(glm::normalize(L[0]), glm::normalize(L[2]))) < 1e-9 &&
                          std::abs(glm::dot(glm::normalize(L[1]), glm::normalize(L[2]))) < 1e-9;
  std::vector<std::vector<std::pair<int, int>>> sources(static_cast<std::size_t>(d[2]));
  parallelFor(d[2], options.threads, [&](int k) {
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        if (!in[index(i, j, k)]) continue;
        auto outside = [&](int ii, int jj, int kk) {
          return ii >= 0 && jj >= 0 && kk >= 0 && ii < d[0] && jj < d[1] && kk < d[2] &&
                 !in[index(ii, jj, kk)];
        };
        const bool surface = !orthogonal || outside(i - 1, j, k) || outside(i + 1, j, k) ||
                             outside(i, j - 1, k) || outside(i, j + 1, k) || outside(i, j, k - 1) ||
                             outside(i, j, k + 1);
        if (surface) sources[std::size_t(k)].push_back({i, j});
      }
  });

  // Each output slice is written by one thread only.
  std::vector<std::uint8_t> near(mask.voxelCount(), 0);
  if (options.margin > 0.0) {
    parallelFor(d[2], options.threads, [&](int k) {
      for (int c = -reach[2]; c <= reach[2]; ++c) {
        const int ks = k - c;
        if (ks < 0 || ks >= d[2]) continue;
        const auto& offsets = ball[std::size_t(c + reach[2])];
        for (const auto& [si, sj] : sources[std::size_t(ks)])
          for (const Offset& o : offsets) {
            const int i = si + o.di, j = sj + o.dj;
            if (i < 0 || j < 0 || i >= d[0] || j >= d[1]) continue;
            const std::size_t n = index(i, j, k);
            if (!in[n]) near[n] = 1;
          }
      }
    });
  }

  std::vector<std::size_t> inMask(std::size_t(d[2]), 0), visibleIn(std::size_t(d[2]), 0),
      visibleNear(std::size_t(d[2]), 0);
  parallelFor(d[2], options.threads, [&](int k) {
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const std::size_t n = index(i, j, k);
        if (!in[n] && !near[n]) continue;
        const glm::dvec3 world(mask.voxelToWorld * glm::dvec4(i, j, k, 1.0));
        const bool visible = opacity(world) >= threshold;  // false for NaN
        if (in[n]) {
          ++inMask[std::size_t(k)];
          visibleIn[std::size_t(k)] += visible ? 1 : 0;
        } else {
          visibleNear[std::size_t(k)] += visible ? 1 : 0;
        }
      }
  });
  for (int k = 0; k < d[2]; ++k) {
    out.maskVoxels += inMask[std::size_t(k)];
    out.visibleInMask += visibleIn[std::size_t(k)];
    out.visibleNear += visibleNear[std::size_t(k)];
  }
  out.visibleFraction = ratio(double(out.visibleInMask), double(out.maskVoxels));
  out.equivalentDiameterRatio =
      out.maskVoxels > 0
          ? std::sqrt(double(out.visibleInMask + out.visibleNear) / double(out.maskVoxels))
          : kNaN;
  return out;
}

}  // namespace easel
