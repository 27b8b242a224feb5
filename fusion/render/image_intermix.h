#pragma once
// Image-level intermixing, the simple baseline beside the BSP renderer: each volume drawn alone
// by the single-volume raycaster (common step, transparent background), then the finished
// images composited front to back in the order of their box centres' distance from the eye.
// Correct only where the volumes do not overlap along a ray; its error against the fused
// reference is what accumulation-level intermixing buys. Meshes are not drawn by it.
#include <memory>
#include <vector>

#include "data/image.h"
#include "fusion/render/fused_job.h"
#include "renderer/raycast/gpu_raycaster.h"

namespace easel {

class ImageIntermixer {
 public:
  // A GL 4.5 context must be current. `milliseconds` gets the sum of the per-volume dispatches.
  Image render(const FusedJob& job, double* milliseconds = nullptr);

 private:
  std::vector<std::unique_ptr<GpuRaycaster>> raycasters_;  // one per volume: keeps its upload
};

}  // namespace easel
