#pragma once
// What every raycast dispatch shares: the colour (RGBA32F) and depth (R32F) images it writes,
// kept between frames of one size; the sample counter it adds to; one timed dispatch over 8x8
// work groups; the read-back. Used by the single-volume and the fused raycasters.
#include <cstdint>
#include <string>

#include <glm/vec4.hpp>

#include "data/image.h"
#include "renderer/gl/objects.h"

namespace easel {

struct Camera;

// The camera as the shaders' raycast/camera.glsl reads it (float; built in double first).
struct CameraRays {
  glm::vec4 eye;      // ray origin (perspective) or view-plane centre (orthographic)
  glm::vec4 right;    // scaled by the view-plane width
  glm::vec4 up;       // scaled by the view-plane height
  glm::vec4 forward;
};
CameraRays cameraRays(const Camera& camera, int width, int height);
// Fills the camera members every raycast parameter block has (eye, camRight, camUp, camForward).
template <class Params>
void setCameraRays(Params& p, const Camera& camera, int width, int height) {
  const CameraRays r = cameraRays(camera, width, height);
  p.eye = r.eye;
  p.camRight = r.right;
  p.camUp = r.up;
  p.camForward = r.forward;
}

class FrameOutput {
 public:
  // `what` names the renderer in the GPU allocation registry ("raycast", "fused").
  explicit FrameOutput(std::string what);
  // (Re)allocates the images for this size; binds them to image units 0 and 1 and the counter
  // (reset to 0) to SSBO binding 3.
  void bind(int width, int height);
  // glDispatchCompute + barrier + glFinish; wall-clock ms, because llvmpipe answers
  // GL_TIME_ELAPSED queries on compute dispatches with ~0.
  double dispatch();
  // Fills the bound images with the background and depth +inf: for passes that write only some
  // pixels (the A-buffer resolves each bucket's pixels).
  void clear(const glm::vec4& background);
  Image readBack() const;
  std::uint32_t samples() const;

 private:
  std::string what_;
  gl::Texture colour_, depth_;
  gl::Buffer counter_;
  int width_ = 0, height_ = 0;
};

}  // namespace easel
