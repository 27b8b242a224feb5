#pragma once
// The crop box's drag handles in the viewer (docs/clipping.md), apart from drawing and input:
// where the six face handles and twelve edges fall on the screen, which handle the mouse is
// over, and what dragging one does to the box. GL- and ImGui-free, so tests drive exactly what
// the mouse does. Screen coordinates are continuous window pixels with (0, 0) the top-left
// corner and y down: pixel (x, y)'s centre, whose ray data/camera.h casts, is (x + 0.5, y + 0.5).
#include <array>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "data/camera.h"
#include "data/scene/clipping.h"
#include "data/volume.h"

namespace easel {

// Where `world` appears in a width x height window: the inverse of cameraRay. Empty when the
// point is not in front of the camera (behind the eye, or behind the orthographic view plane).
std::optional<glm::dvec2> projectToScreen(const Camera& camera, const glm::dvec3& world,
                                          int width, int height);

// A face of the box: axis 0..2 (x, y, z), its min or max side.
enum class CropFace { MinX, MaxX, MinY, MaxY, MinZ, MaxZ };
inline int cropAxis(CropFace f) { return int(f) / 2; }
inline bool isMaxFace(CropFace f) { return int(f) % 2 == 1; }

struct CropHandle {
  CropFace face;
  glm::dvec3 world;                   // the face's centre
  std::optional<glm::dvec2> screen;   // empty: not in front of the camera
};
// The six face-centre handles, in CropFace order.
std::array<CropHandle, 6> cropHandles(const Camera& camera, int width, int height,
                                      const CropBox& box);

struct ScreenSegment {
  glm::dvec2 a, b;
};
// The box's twelve edges on the screen; an edge with a corner not in front of the camera is
// left out (the viewer's cameras orbit outside the box, where that does not happen).
std::vector<ScreenSegment> cropEdges(const Camera& camera, int width, int height,
                                     const CropBox& box);

// The handle nearest to `mouse` within `tolerancePixels`, if any. Handles that coincide on the
// screen (a face seen edge-on) resolve to the one nearer the camera.
std::optional<CropFace> hitCropHandle(const Camera& camera, int width, int height,
                                      const CropBox& box, const glm::dvec2& mouse,
                                      double tolerancePixels = 8.0);

// Dragging `face` by the mouse's motion (pixels, y down): the face moves along its world axis
// by the motion's component along that axis' screen direction, converted at the handle's own
// scale (pixels per mm of the projected axis), so the handle follows the mouse. The face stays
// within `within` and at least `minSize` mm from the opposite face (min <= max - minSize); an
// axis seen end-on (under 1e-3 pixels per mm) does not move.
CropBox dragCropFace(const Camera& camera, int width, int height, const CropBox& box,
                     CropFace face, const glm::dvec2& motionPixels, const Bounds& within,
                     double minSize = 1.0);

}  // namespace easel
