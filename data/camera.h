#pragma once
// A pinhole (perspective) or orthographic camera in world coordinates (LPS, mm).
//
// Pixel (x, y) with y = 0 at the top row casts its ray through the pixel centre. The view plane
// spans [-h/2, h/2] vertically where h = 2 tan(fovY/2) at unit distance (perspective) or
// h = orthoHeight (orthographic); width follows the image aspect ratio.
#include <glm/vec3.hpp>

#include "data/volume.h"

namespace easel {

struct Camera {
  glm::dvec3 eye{0.0, -500.0, 0.0};
  glm::dvec3 target{0.0};
  glm::dvec3 up{0.0, 0.0, 1.0};
  bool orthographic = false;
  double fovYDegrees = 30.0;   // perspective
  double orthoHeight = 100.0;  // orthographic, mm

  // A camera looking at `bounds` from direction `viewDir` (world), framing the whole box.
  static Camera framing(const Bounds& bounds, glm::dvec3 viewDir, glm::dvec3 up,
                        double fovYDegrees = 30.0);
};

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 dir;  // unit length
};

// Orthonormal camera frame; throws easel::Error if up is parallel to the view direction.
struct CameraBasis {
  glm::dvec3 right, up, forward;
};
CameraBasis cameraBasis(const Camera& cam);
// Half-extents of the view plane, scaled: the offset of pixel u in [-0.5, 0.5] is
// u * viewPlaneWidth (at unit distance for perspective, in mm for orthographic).
double viewPlaneHeight(const Camera& cam);

// Ray through the centre of pixel (x, y) of a width x height image.
Ray cameraRay(const Camera& cam, int x, int y, int width, int height);

}  // namespace easel
