#pragma once
// The CPU reference raycaster: the image model of renderer/render_job.h in double precision,
// with no empty-space skipping. It is the ground truth the GPU raycaster is tested against.
#include <cstdint>
#include <functional>

#include "data/image.h"
#include "renderer/render_job.h"

namespace easel {

struct ReferenceStats {
  std::uint64_t samples = 0;  // reconstructed samples along all rays
};

// Renders with up to `threads` worker threads (0: hardware concurrency); results do not depend
// on the thread count.
Image renderReference(const RenderJob& job, ReferenceStats* stats = nullptr, int threads = 0);

// One ray, for tests: composited colour before the background is applied (rgb premultiplied,
// a = accumulated opacity) and the depth (t where opacity first reaches 0.5, +inf if never).
struct RayResult {
  glm::dvec4 rgba{0.0};
  double depth = 0.0;
  std::uint64_t samples = 0;
};
RayResult traceReferenceRay(const RenderJob& job, const Ray& worldRay);
// The same, telling `observer` about every composited sample: its index-space position and the
// opacity it adds to the pixel, (1 - A) * a (they sum to the ray's opacity). For measures of
// where a picture's opacity comes from (tests/classify/rendered_air_test.cpp).
using SampleObserver = std::function<void(const glm::dvec3& index, double addedOpacity)>;
RayResult traceReferenceRay(const RenderJob& job, const Ray& worldRay,
                            const SampleObserver& observer);

// The pixel loop every CPU reference shares: each pixel's ray through `traceRay`, then the
// background, on up to `threads` workers (0: hardware concurrency), rows handed out in order.
Image renderRays(const Camera& camera, const RenderSettings& settings,
                 const std::function<RayResult(const Ray&)>& traceRay, ReferenceStats* stats,
                 int threads);

}  // namespace easel
