#pragma once
// The hybrid renderer: volumes and translucent meshes in one image through an A-buffer whose
// per-pixel work follows each pixel's depth complexity (fusion/abuffer/abuffer_options.h).
// One frame: build (meshes and proxies into per-pixel lists, the pool grown and the frame
// rebuilt until nothing overflows), classify (pixels into buckets by depth complexity), resolve
// (one program per non-empty bucket, compiled for its array size, over its pixels only).
#include <cstdint>
#include <glm/vec4.hpp>
#include <memory>
#include <string>
#include <vector>

#include "data/image.h"
#include "fusion/abuffer/abuffer_build.h"
#include "fusion/abuffer/abuffer_options.h"
#include "fusion/abuffer/fragment_pool.h"
#include "fusion/abuffer/hybrid_job.h"
#include "fusion/abuffer/pixel_buckets.h"
#include "fusion/abuffer/resolve_shader_key.h"
#include "fusion/render/fused_volume_uploads.h"
#include "renderer/raycast/frame_output.h"
#include "renderer/shader/program_cache.h"

namespace easel {

struct BucketReport {
  BucketSpec bucket;
  std::uint32_t population = 0;      // pixels, read back from the GPU
  std::uint32_t dispatchGroups = 0;  // of the indirect dispatch, read back
  std::string program;               // the resolve variant that ran it
};

struct ABufferStats {
  ABufferMethod method = ABufferMethod::PpAOPpDP;
  std::uint64_t fragments = 0;   // produced by the build: the sum of depth complexities
  std::size_t poolCapacity = 0;  // fragments
  int poolGrowths = 0;           // builds repeated this frame after an overflow
  std::uint64_t dropped = 0;     // fragments the truncating buckets did not resolve
  std::uint32_t maxPasses = 0;   // the most ppDP passes of one pixel
  std::uint64_t samples = 0;     // volume samples
  std::vector<std::uint32_t> depthComplexity;  // per pixel, row 0 at the top
  std::vector<std::uint64_t> dch;              // its histogram (depth_complexity.h)
  std::vector<BucketReport> buckets;           // the non-empty ones, in plan order
  // Per pixel: fragments applied, their order hash (hybrid_job.h), passes, fragments held.
  std::vector<glm::uvec4> pixelStats;
  double buildMilliseconds = 0.0, classifyMilliseconds = 0.0, resolveMilliseconds = 0.0;
  double totalMilliseconds() const {
    return buildMilliseconds + classifyMilliseconds + resolveMilliseconds;
  }
};

class ABufferRenderer {
 public:
  // A GL 4.5 context must be current for the lifetime of this object.
  ABufferRenderer();
  ~ABufferRenderer();
  ABufferRenderer(const ABufferRenderer&) = delete;
  ABufferRenderer& operator=(const ABufferRenderer&) = delete;

  // Throws easel::Error for jobs it cannot draw (HybridJob::checkSupported, bad options),
  // LimitError when the pool would pass its cap or the GPU budget.
  Image render(const HybridJob& job, const ABufferOptions& options, ABufferStats* stats = nullptr);

  std::vector<std::string> compiledVariants() const { return programs_.names(); }
  void setShaderDumpDir(std::string dir) { programs_.setDumpDir(std::move(dir)); }
  std::size_t poolCapacity() const { return pool_ ? pool_->capacity() : 0; }

 private:
  std::unique_ptr<FragmentPool> pool_;
  std::size_t poolCapBytes_ = 0;
  std::unique_ptr<ABufferBuild> build_;
  std::unique_ptr<PixelBuckets> buckets_;
  FusedVolumeUploads volumes_;
  shader::ProgramCache<ResolveShaderKey> programs_{"abuffer/resolve.comp.glsl"};
  gl::Buffer params_, pixelStats_, peelStates_, proxyBoxes_;
  FrameOutput output_{"abuffer"};
};

}  // namespace easel
