#include "renderer/reference/truth_render.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/matrix.hpp>

#include "data/error.h"
#include "renderer/reference/ray_box.h"
#include "renderer/reference/ray_compositor.h"
#include "tf/opacity_correction.h"

namespace easel {

namespace {

void check(const RenderJob& job) {
  if (!job.volume)
    throw Error("truth render: the job has no volume; it needs one for the sample lattice");
  if (job.tf.widgets().empty())
    throw Error(
        "truth render: the transfer function has no widgets; it classifies analytically, so "
        "build the job with setTransferFunction rather than from a table alone");
  if (!(job.settings.step > 0.0))
    throw Error("truth render: the render step must be positive, got " +
                std::to_string(job.settings.step));
  // Its rays are not cut: an error figure against it would count the cut as error.
  if (job.settings.clipping.active())
    throw Error("truth render: the job clips (crop box or clip planes); the truth render does "
                "not: remove the clipping to measure against it");
}

// trace() of reference_raycaster.cpp with the reconstruction replaced by the true value: the
// same lattice, correction and compositor, so that the two differ only by what reconstruction
// does.
RayResult trace(const RenderJob& job, const glm::dmat4& worldToIndex, const Ray& ray,
                const TrueValueFunction& trueValue) {
  const glm::dvec3 o(worldToIndex * glm::dvec4(ray.origin, 1.0));
  const glm::dvec3 d(worldToIndex * glm::dvec4(ray.dir, 0.0));
  RayResult r;
  r.depth = std::numeric_limits<double>::infinity();
  const RaySpan span = intersectIndexBox(o, d, job.volume->dims());
  if (!span.hit()) return r;

  const double dt = job.worldStep();
  const double stepInUnits = job.stepInUnits();
  const SampleLattice lattice = sampleLattice(span, dt);
  RayCompositor compositor(job.settings.earlyTermination);
  for (std::int64_t k = lattice.first; k <= lattice.last; ++k) {
    const double t = double(k) * dt;
    ++r.samples;
    // The index map is affine, so the same t gives the world point of the index sample.
    const double value = trueValue(ray.origin + ray.dir * t);
    if (!std::isfinite(value)) continue;
    const glm::dvec4 c = job.tf.evaluate(value, 0.0);
    const double a = correctedOpacity(c.a, stepInUnits);
    if (a <= 0.0) continue;
    compositor.add(glm::dvec3(c), a, t);
    if (compositor.done()) break;
  }
  r.rgba = compositor.rgba();
  r.depth = compositor.depth();
  return r;
}

}  // namespace

RayResult traceTruthRay(const RenderJob& job, const Ray& worldRay,
                        const TrueValueFunction& trueValue) {
  check(job);
  return trace(job, glm::inverse(job.volume->voxelToWorld), worldRay, trueValue);
}

Image renderTruth(const RenderJob& job, const TrueValueFunction& trueValue, int threads) {
  check(job);
  const glm::dmat4 worldToIndex = glm::inverse(job.volume->voxelToWorld);
  return renderRays(
      job.camera, job.settings,
      [&](const Ray& ray) { return trace(job, worldToIndex, ray, trueValue); }, nullptr, threads);
}

}  // namespace easel
