#pragma once
// The GPU raycaster: one compute dispatch per frame for one volume (shaders/raycast/).
// Uploads are cached across frames: the volume texture per volume, the min/max grid per volume
// and block size, the occupancy per TF; programs per ShaderKey.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "data/image.h"
#include "renderer/gl/objects.h"
#include "renderer/raycast/boundary_upload.h"
#include "renderer/raycast/condition_upload.h"
#include "renderer/raycast/roi_upload.h"
#include "renderer/raycast/shift_upload.h"
#include "renderer/raycast/frame_output.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/raycast/skip_grid.h"
#include "renderer/raycast/tf_upload.h"
#include "renderer/render_job.h"
#include "renderer/shader/program_cache.h"

namespace easel {

struct RaycastStats {
  // Reconstructed samples, read back from the shader's counter (a 32-bit atomic: it wraps past
  // 4.29e9 samples, e.g. 2048^2 rays of over 1000 samples each).
  std::uint64_t samples = 0;
  double dispatchMilliseconds = 0.0;  // wall clock of the dispatch until glFinish returns
  ShaderKey key;
  // Of the skip grid under this TF; -1 when skipping was not asked for. Above
  // kSkippingPaysBelow the frame ran without skipping (key.emptySpaceSkipping false).
  double occupiedBrickFraction = -1.0;
};

// Above this fraction of occupied bricks, empty-space skipping is left out of the frame's shader.
inline constexpr double kSkippingPaysBelow = 0.85;

class GpuRaycaster {
 public:
  // A GL 4.5 context must be current for the lifetime of this object.
  GpuRaycaster();
  ~GpuRaycaster();
  GpuRaycaster(const GpuRaycaster&) = delete;
  GpuRaycaster& operator=(const GpuRaycaster&) = delete;

  Image render(const RenderJob& job, RaycastStats* stats = nullptr);

  // Where to write every assembled shader variant as it is compiled (empty: nowhere).
  void setShaderDumpDir(std::string dir) { programs_.setDumpDir(std::move(dir)); }
  // Names of the programs compiled so far.
  std::vector<std::string> compiledVariants() const { return programs_.names(); }

 private:
  struct VolumeUpload;
  VolumeUpload& upload(const Volume& volume, ChannelLayout layout);
  // Returns the fraction of occupied bricks; keeps an occupancy texture only if skipping will be
  // used (fraction <= kSkippingPaysBelow) and frees it otherwise.
  double uploadOccupancy(VolumeUpload& vu, const RenderJob& job, int block,
                         const FrameConditions& conditions);

  shader::ProgramCache<ShaderKey> programs_{"raycast/raycast.comp.glsl"};
  std::unique_ptr<VolumeUpload> volume_;
  TfUpload tf_;
  ConditionUpload conditions_;
  BoundaryUpload boundary_;
  ShiftUpload shift_;
  RoiUpload roi_;
  FrameOutput output_{"raycast"};
  gl::Buffer params_;
};

}  // namespace easel
