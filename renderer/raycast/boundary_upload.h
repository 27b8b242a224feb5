#pragma once
// Boundary-aware reconstruction on the GPU (shaders/classify/boundary_aware.glsl): the feature
// tables (visual and probability rows) and the support volumes, uploaded when they change and
// freed when a frame does not reconstruct boundary-aware.
#include <memory>
#include <vector>

#include "renderer/gl/objects.h"
#include "renderer/raycast/raycast_params.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/render_job.h"

namespace easel {

class BoundaryUpload {
 public:
  // Uploads what `key` needs and fills boundaryKernel, boundaryBands and the support grid
  // (nmdMap.xy, nmdDims; spatial conditions, which use them too, are refused with it).
  void prepare(const RenderJob& job, const ShaderKey& key, RaycastParams& params);
  void bind(const ShaderKey& key) const;

 private:
  std::shared_ptr<const BoundaryAwareData> data_;  // what the textures hold
  gl::Texture features_;
  std::vector<gl::Texture> support_, probabilities_;
};

}  // namespace easel
