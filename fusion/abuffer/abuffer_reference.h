#pragma once
// The CPU reference of the hybrid A-buffer (GL-free): the image model of
// fusion/abuffer/hybrid_job.h in double precision, over the complete fragment lists of
// fusion/abuffer/fragment_list.h, optionally truncated to the nearest fragments as the GPU's
// static baseline does. The ground truth the GPU methods (static, ppAO, ppDP) are tested
// against, with per-pixel statistics: depth complexity, how many fragments were resolved and in
// which order (orderHashStep), what a truncation dropped.
#include <cstdint>
#include <vector>

#include "data/camera.h"
#include "data/image.h"
#include "fusion/abuffer/depth_complexity.h"
#include "fusion/abuffer/fragment_list.h"
#include "fusion/abuffer/hybrid_job.h"
#include "renderer/reference/reference_raycaster.h"

namespace easel {

struct HybridReferenceOptions {
  // 0: resolve every fragment; N > 0: only the N nearest by key (the GPU static-N baseline,
  // e.g. 64). The rest are dropped (counted in the stats).
  int keepNearest = 0;
};

// One ray's fragment statistics.
struct HybridRayStats {
  std::uint32_t fragments = 0;  // its depth complexity (before truncation)
  std::uint32_t dropped = 0;    // by keepNearest
  std::uint32_t resolved = 0;   // applied (composited or toggling a volume) before the walk
                                // ended (end of list or early termination)
  std::uint32_t orderHash = kOrderHashSeed;  // orderHashStep over the resolved ones, in order
};

struct HybridReferenceStats {
  ReferenceStats base;              // volume samples taken
  DepthComplexity depthComplexity;  // per pixel, every fragment
  std::vector<std::uint64_t> dch;   // depthComplexityHistogram(depthComplexity)
  std::uint64_t totalFragments = 0;
  std::uint64_t droppedFragments = 0;    // by keepNearest
  std::vector<std::uint32_t> resolved;   // per pixel (row-major, y = 0 at the top)
  std::vector<std::uint32_t> orderHash;  // per pixel
};

// The image (colour over settings.background, depth as in renderRays) on up to `threads`
// workers (0: hardware concurrency); the result does not depend on the thread count. Validates
// the job (HybridJob::checkSupported); easel::Error for a negative keepNearest.
Image renderHybridReference(const HybridJob& job, HybridReferenceStats* stats = nullptr,
                            int threads = 0, const HybridReferenceOptions& options = {});

// One ray, every triangle tested (collectFragments): composited colour before the background
// (premultiplied) and depth, for tests.
RayResult traceHybridReferenceRay(const HybridJob& job, const Ray& worldRay,
                                  const HybridReferenceOptions& options = {},
                                  HybridRayStats* stats = nullptr);

}  // namespace easel
