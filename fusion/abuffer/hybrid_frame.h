#pragma once
// From a scene with translucent meshes to a hybrid job (fusion/abuffer/hybrid_job.h): the
// volumes and meshes loaded as for fused rendering, every mesh (opaque ones too) drawn through
// the A-buffer. The CLI, the viewer and the benchmarks share it.
#include "data/scene/scene.h"
#include "fusion/abuffer/hybrid_job.h"
#include "fusion/render/fused_frame.h"

namespace easel {

// Whether the scene needs the A-buffer: a mesh with colour alpha below 1.
bool needsABuffer(const Scene& scene);

struct HybridFrame {
  FusedFrame loaded;  // owns the volumes and meshes; loaded.job.meshes is emptied into job
  HybridJob job;
};

// Throws easel::Error / InputError naming the scene entry (HybridJob::checkSupported).
HybridFrame prepareHybridFrame(const Scene& scene);

}  // namespace easel
