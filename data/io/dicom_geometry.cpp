#include "data/io/dicom_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <numbers>

#include "data/error.h"

namespace easel::dicom {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", std::abs(v) < 1e-9 ? 0.0 : v);
  return buf;
}

std::string vec(const glm::dvec3& v) {
  return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")";
}

// Messages name files by their base name: the series directory is already the error's path.
std::string name(const SliceHeader& h) { return std::filesystem::path(h.path).filename().string(); }

double maxAbsDiff(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z});
}

void checkImageSize(const std::vector<SliceHeader>& s, const std::string& where) {
  const SliceHeader& a = s.front();
  for (const SliceHeader& b : s) {
    if (b.rows != a.rows || b.columns != a.columns) {
      throw InputError(where, "slices differ in image size: " + name(a) + " is " +
                                  std::to_string(a.columns) + "x" + std::to_string(a.rows) +
                                  " but " + name(b) + " is " + std::to_string(b.columns) + "x" +
                                  std::to_string(b.rows));
    }
  }
}

// In-plane spacing {between rows, between columns}; the first file's, checked on all others.
std::pair<double, double> pixelSpacing(const std::vector<SliceHeader>& s, const std::string& where,
                                       std::vector<std::string>& warnings) {
  const SliceHeader& a = s.front();
  if (!a.rowSpacing || !a.colSpacing || *a.rowSpacing <= 0.0 || *a.colSpacing <= 0.0) {
    warnings.push_back("no valid PixelSpacing in " + name(a) + ": assuming 1 mm pixels");
    return {1.0, 1.0};
  }
  for (const SliceHeader& b : s) {
    const bool same = b.rowSpacing && b.colSpacing &&
                      std::abs(*b.rowSpacing - *a.rowSpacing) <= 1e-3 * *a.rowSpacing &&
                      std::abs(*b.colSpacing - *a.colSpacing) <= 1e-3 * *a.colSpacing;
    if (!same) {
      throw InputError(
          where, "slices differ in PixelSpacing: " + name(a) + " has " + num(*a.rowSpacing) + "\\" +
                     num(*a.colSpacing) + " but " + name(b) + " has " +
                     (b.rowSpacing && b.colSpacing ? num(*b.rowSpacing) + "\\" + num(*b.colSpacing)
                                                   : std::string("none")));
    }
  }
  return {*a.rowSpacing, *a.colSpacing};
}

struct Orientation {
  glm::dvec3 row, col, normal;
};

Orientation orientation(const std::vector<SliceHeader>& s, const std::string& where) {
  for (const SliceHeader& h : s) {
    if (!h.position || !h.rowDir || !h.colDir) {
      throw InputError(where, name(h) +
                                  " has no ImagePositionPatient/ImageOrientationPatient: the " +
                                  std::to_string(s.size()) + " slices cannot be ordered in space");
    }
  }
  const SliceHeader& a = s.front();
  if (glm::length(*a.rowDir) < 0.5 || glm::length(*a.colDir) < 0.5) {
    throw InputError(where, name(a) + " has a degenerate ImageOrientationPatient " +
                                vec(*a.rowDir) + " " + vec(*a.colDir));
  }
  Orientation o;
  o.row = glm::normalize(*a.rowDir);
  o.col = glm::normalize(*a.colDir);
  if (std::abs(glm::dot(o.row, o.col)) > 1e-2) {
    throw InputError(where, name(a) + " has non-orthogonal ImageOrientationPatient rows " +
                                vec(o.row) + " and " + vec(o.col));
  }
  o.normal = glm::normalize(glm::cross(o.row, o.col));
  for (const SliceHeader& b : s) {
    if (glm::length(*b.rowDir) < 0.5 || glm::length(*b.colDir) < 0.5 ||
        maxAbsDiff(glm::normalize(*b.rowDir), o.row) > 1e-3 ||
        maxAbsDiff(glm::normalize(*b.colDir), o.col) > 1e-3) {
      throw InputError(
          where, "mixed slice orientations: " + name(a) + " has ImageOrientationPatient " +
                     vec(o.row) + " " + vec(o.col) + " but " + name(b) + " has " + vec(*b.rowDir) +
                     " " + vec(*b.colDir) + " (a localiser or several stacks in one series?)");
    }
  }
  return o;
}

struct Placed {
  int index;
  double along;  // position projected on the slice normal
};

// Drops exact re-sends of one instance; refuses distinct instances at one position.
std::vector<Placed> dropDuplicates(const std::vector<Placed>& sorted,
                                   const std::vector<SliceHeader>& s, double eps,
                                   const std::string& where, std::vector<std::string>& warnings) {
  std::vector<Placed> kept;
  std::vector<std::string> clashes;
  int clashCount = 0;
  for (const Placed& p : sorted) {
    if (kept.empty() || p.along - kept.back().along >= eps) {
      kept.push_back(p);
      continue;
    }
    const SliceHeader& a = s[kept.back().index];
    const SliceHeader& b = s[p.index];
    if (!a.sopInstanceUid.empty() && a.sopInstanceUid == b.sopInstanceUid) {
      warnings.push_back("dropped " + name(b) + ": a duplicate of " + name(a) +
                         " (same SOPInstanceUID " + a.sopInstanceUid + ", same position)");
      continue;
    }
    ++clashCount;
    if (clashes.size() < 3) {
      clashes.push_back(name(a) + " and " + name(b) + " at " + num(p.along) + " mm");
    }
  }
  if (clashCount > 0) {
    std::string msg = "duplicated slice positions (different SOPInstanceUIDs): ";
    for (std::size_t i = 0; i < clashes.size(); ++i) msg += (i ? "; " : "") + clashes[i];
    if (clashCount > 3) msg += "; and " + std::to_string(clashCount - 3) + " more";
    msg += " (several acquisitions, echoes or phases in one series are not supported)";
    throw InputError(where, msg);
  }
  return kept;
}

// Every step along the normal must match the series spacing; reports gaps and uneven steps.
void checkSteps(const std::vector<Placed>& kept, const std::vector<SliceHeader>& s,
                const std::string& where) {
  std::vector<double> steps;
  for (std::size_t k = 1; k < kept.size(); ++k) steps.push_back(kept[k].along - kept[k - 1].along);
  std::vector<double> sorted = steps;
  std::sort(sorted.begin(), sorted.end());
  // Lower median: a gap makes a step larger, so the smaller middle value is the true spacing.
  const double spacing = sorted[(sorted.size() - 1) / 2];
  std::vector<std::string> problems;
  int problemCount = 0;
  bool anyGap = false;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const double r = steps[k] / spacing;
    if (std::abs(r - 1.0) <= kSpacingTolerance) continue;
    ++problemCount;
    const bool gap = r > 1.5;
    anyGap = anyGap || gap;
    if (problems.size() >= 3) continue;
    const SliceHeader& a = s[kept[k].index];
    const SliceHeader& b = s[kept[k + 1].index];
    std::string p = (gap ? "gap of " : "step of ") + num(steps[k]) + " mm between " +
                    num(kept[k].along) + " mm (" + name(a) + ") and " + num(kept[k + 1].along) +
                    " mm (" + name(b) + ")";
    if (gap) {
      const long missing = std::lround(r) - 1;
      p += ", about " + std::to_string(missing) + " slice" + (missing == 1 ? "" : "s") + " missing";
    }
    problems.push_back(p);
  }
  if (problemCount == 0) return;
  std::string msg = anyGap ? "missing slices: " : "non-uniform slice spacing: ";
  for (std::size_t i = 0; i < problems.size(); ++i) msg += (i ? "; " : "") + problems[i];
  if (problemCount > 3) msg += "; and " + std::to_string(problemCount - 3) + " more";
  msg += " (series spacing " + num(spacing) + " mm, positions along the slice normal; " +
         std::to_string(kept.size()) + " slices)";
  throw InputError(where, msg);
}

}  // namespace

SliceStack arrangeSlices(const std::vector<SliceHeader>& s, const std::string& where) {
  if (s.empty()) throw InputError(where, "the series has no image slices");
  SliceStack out;
  checkImageSize(s, where);
  const auto [rowSpacing, colSpacing] = pixelSpacing(s, where, out.warnings);

  if (s.size() == 1 && (!s[0].position || !s[0].rowDir || !s[0].colDir)) {
    out.order = {0};
    const double t = s[0].spacingBetweenSlices.value_or(s[0].sliceThickness.value_or(1.0));
    out.voxelToWorld = glm::dmat4(1.0);
    out.voxelToWorld[0][0] = colSpacing;
    out.voxelToWorld[1][1] = rowSpacing;
    out.voxelToWorld[2][2] = t > 0.0 ? t : 1.0;
    out.warnings.push_back("no ImagePositionPatient/ImageOrientationPatient in " + name(s[0]) +
                           ": placed at the origin with identity orientation");
    return out;
  }

  const Orientation o = orientation(s, where);
  std::vector<Placed> placed;
  for (int i = 0; i < static_cast<int>(s.size()); ++i) {
    placed.push_back({i, glm::dot(*s[i].position, o.normal)});
  }
  std::sort(placed.begin(), placed.end(), [&](const Placed& a, const Placed& b) {
    return a.along != b.along ? a.along < b.along : s[a.index].path < s[b.index].path;
  });
  const double eps = 0.01 * std::min(rowSpacing, colSpacing);
  const std::vector<Placed> kept = dropDuplicates(placed, s, eps, where, out.warnings);

  glm::dvec3 step;
  if (kept.size() == 1) {
    const SliceHeader& h = s[kept[0].index];
    double t = h.spacingBetweenSlices.value_or(h.sliceThickness.value_or(1.0));
    step = o.normal * (t > 0.0 ? t : 1.0);
  } else {
    checkSteps(kept, s, where);
    const glm::dvec3 first = *s[kept.front().index].position;
    const glm::dvec3 last = *s[kept.back().index].position;
    const glm::dvec3 mean = (last - first) / double(kept.size() - 1);
    const double along = glm::dot(mean, o.normal);
    const glm::dvec3 inPlane = mean - along * o.normal;
    // Every step must be the same vector, not just the same distance along the normal: a
    // drifting in-plane offset cannot be one affine grid.
    for (std::size_t k = 1; k < kept.size(); ++k) {
      const glm::dvec3 d = *s[kept[k].index].position - *s[kept[k - 1].index].position;
      const glm::dvec3 dIn = d - glm::dot(d, o.normal) * o.normal;
      if (glm::length(dIn - inPlane) > kSpacingTolerance * along) {
        throw InputError(where, "slice positions are not on a straight line: the step from " +
                                    name(s[kept[k - 1].index]) + " to " + name(s[kept[k].index]) +
                                    " is " + vec(d) + " but the mean step is " + vec(mean));
      }
    }
    if (glm::length(inPlane) > 1e-4 * along) {
      step = mean;
      const double deg = std::atan2(glm::length(inPlane), along) * 180.0 / std::numbers::pi;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.2f", deg);
      out.warnings.push_back(std::string("gantry tilt of ") + buf +
                             " degrees: slices are offset by " + vec(inPlane) +
                             " mm per slice; kept as a sheared grid (not resampled)");
    } else {
      step = o.normal * along;
    }
  }

  for (const Placed& p : kept) out.order.push_back(p.index);
  out.voxelToWorld = glm::dmat4(1.0);
  out.voxelToWorld[0] = glm::dvec4(o.row * colSpacing, 0.0);
  out.voxelToWorld[1] = glm::dvec4(o.col * rowSpacing, 0.0);
  out.voxelToWorld[2] = glm::dvec4(step, 0.0);
  out.voxelToWorld[3] = glm::dvec4(*s[kept.front().index].position, 1.0);
  return out;
}

}  // namespace easel::dicom
