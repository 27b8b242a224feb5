#include "data/scene/clipping.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

#include "data/error.h"

namespace easel {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

std::string cropBoxProblem(const CropBox& box) {
  if (!finite(box.min) || !finite(box.max)) return "coordinates must be finite numbers";
  for (int a = 0; a < 3; ++a)
    if (box.min[a] > box.max[a])
      return "min[" + std::to_string(a) + "] = " + num(box.min[a]) + " > max[" +
             std::to_string(a) + "] = " + num(box.max[a]) +
             " (min is the corner with the smallest coordinates)";
  return {};
}

std::string clipPlaneProblem(const ClipPlane& plane) {
  if (!finite(plane.point) || !finite(plane.normal))
    return "point and normal must be finite numbers";
  // A zero normal (or one whose length underflows) leaves the kept side undefined.
  if (!(glm::length(plane.normal) > 0.0))
    return "the normal has zero length (it points to the part that is kept)";
  return {};
}

std::string clipPlaneCountProblem(std::size_t planes) {
  if (planes <= std::size_t(kMaxClipPlanes)) return {};
  return std::to_string(planes) + " planes, at most " + std::to_string(kMaxClipPlanes) +
         " are supported";
}

std::string Clipping::problem() const {
  if (cropBox)
    if (const std::string p = cropBoxProblem(*cropBox); !p.empty()) return "crop_box: " + p;
  if (const std::string p = clipPlaneCountProblem(planes.size()); !p.empty())
    return "clip_planes: " + p;
  for (std::size_t i = 0; i < planes.size(); ++i)
    if (const std::string p = clipPlaneProblem(planes[i]); !p.empty())
      return "clip_planes[" + std::to_string(i) + "]: " + p;
  return {};
}

void Clipping::validate(const std::string& where) const {
  if (const std::string p = problem(); !p.empty()) throw Error(where + ": " + p);
}

ClipInterval clipInterval(const Clipping& c, const glm::dvec3& o, const glm::dvec3& d,
                          double t0, double t1) {
  if (c.cropBox) {
    for (int a = 0; a < 3; ++a) {
      const double lo = c.cropBox->min[a], hi = c.cropBox->max[a];
      if (d[a] == 0.0) {
        // Parallel to the slab: all kept or nothing (a ray on a face is inside: closed box).
        if (o[a] < lo || o[a] > hi) return {0.0, -1.0};
        continue;
      }
      double ta = (lo - o[a]) / d[a], tb = (hi - o[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
  }
  for (const ClipPlane& p : c.planes) {
    // dot(o + t d - point, n) >= 0  <=>  f0 + t * rate >= 0.
    const double f0 = glm::dot(o - p.point, p.normal);
    const double rate = glm::dot(d, p.normal);
    if (rate > 0.0) {
      t0 = std::max(t0, -f0 / rate);
    } else if (rate < 0.0) {
      t1 = std::min(t1, -f0 / rate);
    } else if (f0 < 0.0) {
      return {0.0, -1.0};  // parallel, on the removed side
    }
  }
  return {t0, t1};
}

}  // namespace easel
