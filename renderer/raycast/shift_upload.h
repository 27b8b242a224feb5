#pragma once
// Vessel shifts on the GPU (shaders/tf/shift_tables.glsl): the shift field as an R32F 3D texture
// filtered linearly on its own lattice, uploaded when the field changes and freed when a frame
// has no shifts. The two-group tables go through TfUpload like a conditioned function's.
#include <memory>

#include "classify/scalar_grid.h"
#include "renderer/gl/objects.h"
#include "renderer/raycast/raycast_params.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/render_job.h"

namespace easel {

class ShiftUpload {
 public:
  // Uploads the field when `key` reads it and fills params.shiftMap / shiftParams.
  void prepare(const RenderJob& job, const ShaderKey& key, RaycastParams& params);
  void bind(const ShaderKey& key) const;

 private:
  std::shared_ptr<const ScalarGrid> field_;  // what the texture holds
  gl::Texture texture_;
};

}  // namespace easel
