#include "app/viewer/interaction.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace easel {

void ViewerInteraction::press(double x, double y) {
  dragging_ = true;
  lastX_ = x;
  lastY_ = y;
}

void ViewerInteraction::move(double x, double y) {
  if (!dragging_) return;
  // Yaw about the camera's up axis, pitch about its right axis: 0.01 rad per pixel.
  const double yaw = -(x - lastX_) * 0.01, pitch = -(y - lastY_) * 0.01;
  lastX_ = x;
  lastY_ = y;
  if (yaw == 0.0 && pitch == 0.0) return;
  const CameraBasis b = cameraBasis(camera_);
  const glm::dmat4 r =
      glm::rotate(glm::dmat4(1.0), pitch, b.right) * glm::rotate(glm::dmat4(1.0), yaw, b.up);
  camera_.eye = camera_.target + glm::dvec3(r * glm::dvec4(camera_.eye - camera_.target, 0.0));
  camera_.up = glm::dvec3(r * glm::dvec4(b.up, 0.0));
  changed_ = true;
}

void ViewerInteraction::scroll(double dy) {
  camera_.eye = camera_.target + (camera_.eye - camera_.target) * std::pow(0.9, dy);
  camera_.orthoHeight *= std::pow(0.9, dy);
  changed_ = true;
}

void ViewerInteraction::reset() {
  camera_ = home_;
  changed_ = true;
}

void ViewerInteraction::view(StandardView v) {
  const bool ortho = camera_.orthographic;
  camera_ = standardView(bounds_, v, home_.fovYDegrees);
  camera_.orthographic = ortho;
  changed_ = true;
}

bool ViewerInteraction::takeChanged() {
  const bool c = changed_;
  changed_ = false;
  return c;
}

}  // namespace easel
