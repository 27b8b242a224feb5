#include "fusion/render/fused_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/matrix.hpp>

#include "fusion/render/mesh_hit.h"
#include "renderer/reference/ray_box.h"
#include "renderer/reference/sample_shading.h"
#include "tf/opacity_correction.h"

namespace easel {

namespace {

struct PreparedVolume {
  const Volume* volume = nullptr;
  TfLut table;                 // corrected for the common step unless per-sample
  glm::dmat4 worldToIndex;
  glm::dmat3 gradientToWorld;
  double stepInUnits = 1.0;
  double weight = 1.0;
};

struct Prepared {
  std::vector<PreparedVolume> volumes;
  double dt = 0.0;
  bool perSample = false;
};

Prepared prepare(const FusedJob& job) {
  job.checkSupported();
  Prepared p;
  p.dt = job.worldStep();
  p.perSample = job.settings.opacityCorrection == OpacityCorrection::PerSample;
  for (int i = 0; i < int(job.volumes.size()); ++i) {
    const FusedVolume& v = job.volumes[std::size_t(i)];
    PreparedVolume pv;
    pv.volume = v.volume;
    pv.table = job.classificationTable(i);
    pv.worldToIndex = glm::inverse(v.volume->voxelToWorld);
    pv.gradientToWorld = glm::transpose(glm::dmat3(pv.worldToIndex));
    pv.stepInUnits = p.dt / v.opacityUnitDistance;
    pv.weight = v.weight;
    p.volumes.push_back(std::move(pv));
  }
  return p;
}

bool insideIndexBox(const glm::dvec3& p, const std::array<int, 3>& d) {
  for (int a = 0; a < 3; ++a)
    if (!(p[a] >= -0.5 && p[a] <= d[std::size_t(a)] - 0.5)) return false;
  return true;
}

RayResult trace(const FusedJob& job, const Prepared& prep, const Ray& ray) {
  RayResult r;
  r.depth = std::numeric_limits<double>::infinity();
  const MeshHit mesh = nearestMeshHit(job, ray);
  // The union of the volumes' spans (t is shared by world and index space: the maps are affine).
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const PreparedVolume& v : prep.volumes) {
    const glm::dvec3 o(v.worldToIndex * glm::dvec4(ray.origin, 1.0));
    const glm::dvec3 d(v.worldToIndex * glm::dvec4(ray.dir, 0.0));
    const RaySpan s = intersectIndexBox(o, d, v.volume->dims());
    if (!s.hit()) continue;
    t0 = std::min(t0, s.t0);
    t1 = std::max(t1, s.t1);
  }
  const Kernel kernel = job.settings.kernel;
  glm::dvec3 colour(0.0);
  double alpha = 0.0;
  if (t1 >= t0) {
    const std::int64_t k0 = std::int64_t(std::ceil(t0 / prep.dt));
    const std::int64_t k1 = std::int64_t(std::floor(t1 / prep.dt));
    for (std::int64_t k = k0; k <= k1; ++k) {
      const double t = double(k) * prep.dt;
      if (t >= mesh.t) break;  // the opaque surface ends the ray
      const glm::dvec3 pw = ray.origin + ray.dir * t;
      ++r.samples;
      double a = 0.0, total = 0.0;
      glm::dvec3 weighted(0.0);
      for (const PreparedVolume& v : prep.volumes) {
        const glm::dvec3 p(v.worldToIndex * glm::dvec4(pw, 1.0));
        if (!insideIndexBox(p, v.volume->dims())) continue;
        const double value = reconstructValue(*v.volume, kernel, p);
        if (!std::isfinite(value)) continue;  // this volume is transparent here
        const glm::dvec4 c = v.table.sample(value);
        const double ai =
            v.weight * (prep.perSample ? correctedOpacity(c.a, v.stepInUnits) : c.a);
        if (!(ai > 0.0)) continue;
        glm::dvec3 rgb(c);
        if (job.settings.shading)
          rgb = shadeHeadlight(rgb, gradientWorld(*v.volume, kernel, v.gradientToWorld, p),
                               ray.dir, job.shadingParams);
        a += (1.0 - a) * ai;  // 1 - prod(1 - a_i), without cancellation for tiny a_i
        weighted += ai * rgb;
        total += ai;
      }
      if (!(total > 0.0)) continue;
      colour += (1.0 - alpha) * a * (weighted / total);
      alpha += (1.0 - alpha) * a;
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
  const Prepared prep = prepare(job);
  return renderRays(
      job.camera, job.settings, [&](const Ray& ray) { return trace(job, prep, ray); }, stats,
      threads);
}

}  // namespace easel
