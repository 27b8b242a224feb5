#pragma once
// The first stage of the two-stage depth approach: opaque meshes rasterised at the frame's size
// into the shaded colour and the ray parameter t of the nearest surface per pixel (+inf where
// none). The fused raycaster then stops each ray at that t and composites the colour behind.
#include <cstddef>
#include <vector>

#include <glm/mat4x4.hpp>

#include "fusion/render/fused_job.h"
#include "renderer/gl/objects.h"

namespace easel {

// The projection whose pixel centres cast exactly data/camera.h's rays: NDC x = 2u, y = 2v for
// the view-plane offsets (u, v) of cameraRay(); depth spans [near, far] along the view axis.
glm::dmat4 meshViewProjection(const Camera& camera, int width, int height, double near,
                              double far);

class MeshPass {
 public:
  // A GL 4.5 context must be current for the lifetime of this object.
  MeshPass();
  // Draws job.meshes; throws easel::Error (LimitError for the GPU budget) on failure.
  void render(const FusedJob& job);
  const gl::Texture& colour() const { return colour_; }  // RGBA32F
  const gl::Texture& rayT() const { return rayT_; }       // R32F
  double milliseconds() const { return ms_; }

 private:
  void upload(const FusedJob& job);

  gl::Program program_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  std::vector<const Mesh*> uploaded_;
  std::vector<std::size_t> uploadedTriangles_;
  std::vector<std::pair<int, int>> draws_;  // first vertex, vertex count per mesh
  gl::Framebuffer framebuffer_;
  gl::Texture colour_, rayT_, depth_;
  int width_ = 0, height_ = 0;
  double ms_ = 0.0;
};

}  // namespace easel
