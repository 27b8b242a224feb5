#pragma once
// The brute-force CPU reference of fused rendering (the ground truth of fusion/render/
// fused_job.h's image model, double precision): every ray visits every lattice sample between
// the first box entry and the last box exit, and every volume is tested against its own full
// box at every sample. No BSP, no shrunk extents: what the BSP renderer skips must not matter.
#include "data/image.h"
#include "fusion/render/fused_job.h"
#include "renderer/reference/reference_raycaster.h"

namespace easel {

// Up to `threads` workers (0: hardware concurrency); the result does not depend on it.
Image renderFusedReference(const FusedJob& job, ReferenceStats* stats = nullptr, int threads = 0);

// One ray: composited colour before the background (premultiplied) and depth, for tests.
RayResult traceFusedReferenceRay(const FusedJob& job, const Ray& worldRay);

}  // namespace easel
