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

std::string Clipping::problem() const {
  if (cropBox) {
    if (!finite(cropBox->min) || !finite(cropBox->max))
      return "crop_box: coordinates must be finite numbers";
    for (int a = 0; a < 3; ++a)
      if (cropBox->min[a] > cropBox->max[a])
        return "crop_box: min[" + std::to_string(a) + "] = " + num(cropBox->min[a]) +
               " > max[" + std::to_string(a) + "] = " + num(cropBox->max[a]) +
               " (min is the corner with the smallest coordinates)";
  }
  if (planes.size() > std::size_t(kMaxClipPlanes))
    return "clip_planes: " + std::to_string(planes.size()) + " planes, at most " +
           std::to_string(kMaxClipPlanes) + " are supported";
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const std::string name = "clip_planes[" + std::to_string(i) + "]";
    if (!finite(planes[i].point) || !finite(planes[i].normal))
      return name + ": point and normal must be finite numbers";
    // A zero normal (or one whose length underflows) leaves the kept side undefined.
    if (!(glm::length(planes[i].normal) > 0.0))
      return name + ": the normal has zero length (it points to the part that is kept)";
  }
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
