#pragma once
// Vessel shifts on the GPU (shaders/tf/shift_tables.glsl): the shift field as a FieldTexture,
// freed when a frame has no shifts. The two-group tables go through TfUpload like a
// conditioned function's.
#include "renderer/raycast/field_texture.h"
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
  FieldTexture texture_;
};

}  // namespace easel
