#pragma once
// The A-buffer build pass: every translucent mesh and every volume's proxy box rasterised once,
// without depth test or culling, into the fragment pool (shaders/abuffer/build.frag.glsl).
#include <cstddef>
#include <glm/mat4x4.hpp>
#include <utility>
#include <vector>

#include "fusion/abuffer/hybrid_job.h"
#include "fusion/abuffer/proxy_boxes.h"
#include "renderer/gl/objects.h"

namespace easel {

class FragmentPool;

class ABufferBuild {
 public:
  // A GL 4.5 context must be current for the lifetime of this object.
  ABufferBuild();
  // Draws the job's meshes and the volumes' proxies (one per volume, empty ones skipped) into
  // `pool` (begun for this frame's size) with the frame parameters on uniform binding 0.
  void draw(const HybridJob& job, const std::vector<ProxyBox>& proxies, FragmentPool& pool);

  // Near and far planes along the view axis that hold the job's meshes and boxes.
  static std::pair<double, double> depthRange(const HybridJob& job);

 private:
  void uploadMeshes(const HybridJob& job);

  gl::Program meshProgram_, proxyProgram_;
  gl::VertexArray meshVao_, proxyVao_;
  gl::Buffer meshVertices_, proxyVertices_;
  gl::Framebuffer framebuffer_;
  std::vector<const Mesh*> uploaded_;
  std::vector<std::size_t> uploadedTriangles_;
  std::vector<std::pair<int, int>> draws_;  // first vertex, vertex count per mesh
  int width_ = 0, height_ = 0;
};

}  // namespace easel
