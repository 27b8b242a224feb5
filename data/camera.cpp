#include "data/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "data/error.h"

namespace easel {

CameraBasis cameraBasis(const Camera& cam) {
  const glm::dvec3 f = glm::normalize(cam.target - cam.eye);
  glm::dvec3 r = glm::cross(f, cam.up);
  if (glm::length(r) < 1e-12) throw Error("camera up vector is parallel to the view direction");
  r = glm::normalize(r);
  return {r, glm::cross(r, f), f};
}

double viewPlaneHeight(const Camera& cam) {
  return cam.orthographic ? cam.orthoHeight
                          : 2.0 * std::tan(0.5 * cam.fovYDegrees * M_PI / 180.0);
}

Camera Camera::framing(const Bounds& bounds, glm::dvec3 viewDir, glm::dvec3 up, double fovY) {
  Camera cam;
  const glm::dvec3 c = bounds.centre();
  const double radius = 0.5 * glm::length(bounds.extent());
  const double half = std::max(radius, 1e-6);
  const double dist = half / std::sin(0.5 * fovY * M_PI / 180.0);
  cam.target = c;
  cam.eye = c - glm::normalize(viewDir) * dist;
  cam.up = up;
  cam.fovYDegrees = fovY;
  cam.orthoHeight = 2.0 * half;
  return cam;
}

Ray cameraRay(const Camera& cam, int x, int y, int width, int height) {
  const CameraBasis b = cameraBasis(cam);
  const double aspect = double(width) / double(height);
  const double u = ((x + 0.5) / width - 0.5);       // [-0.5, 0.5], left to right
  const double v = (0.5 - (y + 0.5) / height);      // [-0.5, 0.5], bottom to top
  const double h = viewPlaneHeight(cam);
  if (cam.orthographic)
    return {cam.eye + b.right * (u * h * aspect) + b.up * (v * h), b.forward};
  const glm::dvec3 d = b.forward + b.right * (u * h * aspect) + b.up * (v * h);
  return {cam.eye, glm::normalize(d)};
}

}  // namespace easel
