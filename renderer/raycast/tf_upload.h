#pragma once
// The transfer function on the GPU, in whichever form the frame's ShaderKey samples it: a 1D or
// 2D table texture, the widgets as SSBOs (analytic evaluation), and the pre-integration table.
// Each is uploaded only when its contents change, and forms the frame does not use are freed.
#include <vector>

#include <glm/vec4.hpp>

#include "renderer/gl/objects.h"
#include "renderer/raycast/raycast_params.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/render_job.h"

namespace easel {

class TfUpload {
 public:
  // Uploads what `key` needs and fills the TF fields of `params` (tfRange, tfRangeY, tfInfo).
  void prepare(const RenderJob& job, const ShaderKey& key, RaycastParams& params);
  // Binds the prepared objects to the units/bindings the shaders declare.
  void bind(const ShaderKey& key) const;

 private:
  void table1D(const TfLut& lut);
  void table2D(const TfLut2D& lut);
  void widgets(const TransferFunction& tf);
  void preIntegration(const std::vector<glm::vec4>& rgba, int n);

  gl::Texture table1D_, table2D_, pre_;
  std::vector<glm::vec4> table1DContents_, table2DContents_, preContents_;
  int table2DWidth_ = 0;
  gl::Buffer widgets_, points_;
  std::vector<glm::vec4> widgetContents_, pointContents_;
};

}  // namespace easel
