#include "fusion/render/fused_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fusion/render/fused_sample.h"
#include "fusion/render/mesh_hit.h"
#include "renderer/reference/ray_box.h"

namespace easel {

namespace {

FusedSampling prepare(const FusedJob& job) {
  job.checkSupported();
  return prepareFusedSampling(job);
}

RayResult trace(const FusedJob& job, const FusedSampling& prep, const Ray& ray) {
  RayResult r;
  r.depth = std::numeric_limits<double>::infinity();
  const MeshHit mesh = nearestMeshHit(job, ray);
  // The union of the volumes' spans (t is shared by world and index space: the maps are affine).
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const FusedSampleVolume& v : prep.volumes) {
    const glm::dvec3 o(v.worldToIndex * glm::dvec4(ray.origin, 1.0));
    const glm::dvec3 d(v.worldToIndex * glm::dvec4(ray.dir, 0.0));
    const RaySpan s = intersectIndexBox(o, d, v.volume->dims());
    if (!s.hit()) continue;
    t0 = std::min(t0, s.t0);
    t1 = std::max(t1, s.t1);
  }
  if (job.settings.clipping.active() && t1 >= t0) {
    const ClipInterval c = clipInterval(job.settings.clipping, ray.origin, ray.dir, t0, t1);
    t0 = c.t0, t1 = c.t1;
  }
  glm::dvec3 colour(0.0);
  double alpha = 0.0;
  if (t1 >= t0) {
    const std::int64_t k0 = std::int64_t(std::ceil(t0 / prep.dt));
    const std::int64_t k1 = std::int64_t(std::floor(t1 / prep.dt));
    for (std::int64_t k = k0; k <= k1; ++k) {
      const double t = double(k) * prep.dt;
      if (t >= mesh.t) break;  // the opaque surface ends the ray
      ++r.samples;
      FusedSample s;
      if (!mixVolumesAt(job, prep, ray.origin + ray.dir * t, ray.dir, ~0u, &s)) continue;
      colour += (1.0 - alpha) * s.alpha * s.rgb;
      alpha += (1.0 - alpha) * s.alpha;
      if (alpha >= 0.5 && !std::isfinite(r.depth)) r.depth = t;
      if (alpha >= job.settings.earlyTermination) break;
    }
  }
  if (mesh.hit()) {
    colour += (1.0 - alpha) * mesh.colour;
    alpha = 1.0;
    if (!std::isfinite(r.depth)) r.depth = mesh.t;
  }
  r.rgba = glm::dvec4(colour, alpha);
  return r;
}

}  // namespace

RayResult traceFusedReferenceRay(const FusedJob& job, const Ray& worldRay) {
  return trace(job, prepare(job), worldRay);
}

Image renderFusedReference(const FusedJob& job, ReferenceStats* stats, int threads) {
  const FusedSampling prep = prepare(job);
  return renderRays(
      job.camera, job.settings, [&](const Ray& ray) { return trace(job, prep, ray); }, stats,
      threads);
}

}  // namespace easel
