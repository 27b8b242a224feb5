#pragma once
// Regions of interest on the GPU (shaders/classify/roi.glsl): the signed distance grid as a
// FieldTexture, freed when a frame has none.
#include "renderer/raycast/field_texture.h"
#include "renderer/raycast/raycast_params.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/render_job.h"

namespace easel {

class RoiUpload {
 public:
  // Uploads the distances when `key` reads them and fills params.roiMap / roiParams.
  void prepare(const RenderJob& job, const ShaderKey& key, RaycastParams& params);
  void bind(const ShaderKey& key) const;

 private:
  FieldTexture texture_;
};

}  // namespace easel
