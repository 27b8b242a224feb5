#pragma once
// The transfer function on the GPU, in whichever form the frame's ShaderKey samples it: a 1D or
// 2D table texture, the widgets as SSBOs (analytic evaluation), a conditioned function's group
// tables, and the pre-integration table.
// Each is uploaded only when its contents change, and forms the frame does not use are freed.
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "renderer/gl/objects.h"
#include "renderer/raycast/raycast_params.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/render_job.h"
#include "tf/condition_tables.h"

namespace easel {

class TfUpload {
 public:
  // Uploads what `key` needs and fills the TF fields of `params` (tfRange, tfRangeY, tfInfo).
  // `groupTables`: a conditioned function's tables (FrameConditions), read for GroupTables keys.
  void prepare(const RenderJob& job, const ShaderKey& key, const ConditionTables& groupTables,
               RaycastParams& params);
  // Binds the prepared objects to the units/bindings the shaders declare.
  void bind(const ShaderKey& key) const;

 private:
  // What the CPU-built tables (2D, pre-integration) are made from. They are rebuilt only when
  // these change: baking them is far more work than a frame's upload check, and it would
  // otherwise run every frame.
  struct TableInputs {
    TransferFunction tf;
    std::vector<glm::vec4> lut;
    double lutLo = 0.0, lutHi = 0.0;
    int tableSize = 0, preIntegrationSize = 0;
    bool perSample = false;
    double worldStep = 0.0, unitDistance = 0.0;
    double valueMin = 0.0, valueMax = 0.0;
    friend bool operator==(const TableInputs&, const TableInputs&) = default;
  };
  static TableInputs inputsOf(const RenderJob& job);

  void table1D(const TfLut& lut);
  void table2D(const RenderJob& job, const TableInputs& inputs);
  void widgets(const TransferFunction& tf);
  void uploadGroupTables(const ConditionTables& tables);
  void preIntegration(const RenderJob& job, const TableInputs& inputs);

  gl::Texture table1D_, table2D_, pre_;
  std::vector<glm::vec4> table1DContents_;
  TableInputs table2DInputs_, preInputs_;
  glm::ivec2 table2DSize_{0, 0};
  glm::dvec4 table2DRange_{0.0};  // xlo, xhi, ylo, yhi
  int preSize_ = 0;
  glm::dvec2 preRange_{0.0};      // lo, hi
  gl::Texture groups_;  // conditioned functions (tf/condition_tables.h)
  std::vector<glm::vec4> groupContents_;
  glm::ivec2 groupSize_{0, 0};
  gl::Buffer widgets_, points_;
  std::vector<glm::vec4> widgetContents_, pointContents_;
};

}  // namespace easel
