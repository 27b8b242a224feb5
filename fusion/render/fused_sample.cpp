#include "fusion/render/fused_sample.h"

#include <cmath>
#include <glm/matrix.hpp>

#include "renderer/reference/sample_shading.h"
#include "tf/opacity_correction.h"

namespace easel {

FusedSampling prepareFusedSampling(const FusedJob& job) {
  FusedSampling p;
  p.dt = job.volumes.empty() ? 0.0 : job.worldStep();
  p.perSample = job.settings.opacityCorrection == OpacityCorrection::PerSample;
  for (int i = 0; i < int(job.volumes.size()); ++i) {
    const FusedVolume& v = job.volumes[std::size_t(i)];
    FusedSampleVolume pv;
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

bool mixVolumesAt(const FusedJob& job, const FusedSampling& prep, const glm::dvec3& pw,
                  const glm::dvec3& rayDir, std::uint32_t volumeMask, FusedSample* out) {
  const Kernel kernel = job.settings.kernel;
  double a = 0.0, total = 0.0;
  glm::dvec3 weighted(0.0);
  for (std::size_t i = 0; i < prep.volumes.size(); ++i) {
    if (!(volumeMask >> i & 1u)) continue;
    const FusedSampleVolume& v = prep.volumes[i];
    const glm::dvec3 p(v.worldToIndex * glm::dvec4(pw, 1.0));
    if (!insideIndexBox(p, v.volume->dims())) continue;
    const double value = reconstructValue(*v.volume, kernel, p);
    if (!std::isfinite(value)) continue;  // this volume is transparent here
    const glm::dvec4 c = v.table.sample(value);
    const double ai = v.weight * (prep.perSample ? correctedOpacity(c.a, v.stepInUnits) : c.a);
    if (!(ai > 0.0)) continue;
    glm::dvec3 rgb(c);
    if (job.settings.shading)
      rgb = shadeHeadlight(rgb, gradientWorld(*v.volume, kernel, v.gradientToWorld, p), rayDir,
                           job.shadingParams);
    a += (1.0 - a) * ai;  // 1 - prod(1 - a_i), without cancellation for tiny a_i
    weighted += ai * rgb;
    total += ai;
  }
  if (!(total > 0.0)) return false;
  out->rgb = weighted / total;
  out->alpha = a;
  return true;
}

}  // namespace easel
