#pragma once
// A scalar field on its own lattice (vessel shifts, distances to regions of interest) as an
// R32F 3D texture filtered linearly and clamped to its edges, uploaded only when the field
// changes. Such fields are smooth at the voxel scale, so the sampler's interpolation weights
// (as few as 8 fractional bits) cost a small fraction of a voxel's change, which the GPU tests
// bound; one fetch instead of eight.
#include <glm/mat4x4.hpp>
#include <memory>
#include <string>

#include "classify/scalar_grid.h"
#include "renderer/gl/objects.h"

namespace easel {

class FieldTexture {
 public:
  // Uploads `field` unless it is the one the texture holds; `what` names it in GPU budget
  // errors and --explain ("vessel shift field").
  void update(const std::shared_ptr<const ScalarGrid>& field, const std::string& what);
  void release() { *this = FieldTexture(); }
  GLuint id() const { return texture_.id(); }
  // The field's index q -> normalised texture coordinates (q + 0.5) / dims.
  glm::dmat4 indexToTexture() const;

 private:
  std::shared_ptr<const ScalarGrid> field_;
  gl::Texture texture_;
};

}  // namespace easel
