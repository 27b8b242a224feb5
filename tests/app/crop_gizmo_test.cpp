// The crop box gizmo's model: projection (the inverse of cameraRay), handles, edges, hit tests
// and drags with their clamps.
#include <gtest/gtest.h>

#include <cmath>

#include "app/viewer/crop_gizmo.h"

namespace easel {
namespace {

// Looking along +y at the origin, z up: +x is to the right on screen, +z up.
Camera frontCamera(bool orthographic) {
  Camera c;
  c.eye = {0.0, -500.0, 0.0};
  c.target = {0.0, 0.0, 0.0};
  c.up = {0.0, 0.0, 1.0};
  c.orthographic = orthographic;
  c.orthoHeight = 100.0;  // 200-pixel-high window: 2 pixels per mm
  c.fovYDegrees = 30.0;
  return c;
}

const CropBox kBox{{-10.0, -10.0, -10.0}, {10.0, 10.0, 10.0}};
const Bounds kWithin{{-40.0, -40.0, -40.0}, {40.0, 40.0, 40.0}};

TEST(CropGizmo, ProjectionInvertsCameraRays) {
  for (bool ortho : {false, true}) {
    Camera cam = frontCamera(ortho);
    cam.eye = {130.0, -420.0, 75.0};  // oblique
    for (int y : {0, 17, 99})
      for (int x : {0, 40, 299}) {
        const Ray r = cameraRay(cam, x, y, 300, 100);
        const auto p = projectToScreen(cam, r.origin + r.dir * 321.0, 300, 100);
        ASSERT_TRUE(p.has_value());
        EXPECT_NEAR(p->x, x + 0.5, 1e-9) << ortho;
        EXPECT_NEAR(p->y, y + 0.5, 1e-9) << ortho;
      }
    EXPECT_FALSE(projectToScreen(cam, cam.eye - (cam.target - cam.eye), 300, 100).has_value());
  }
}

TEST(CropGizmo, HandlesSitOnTheFaceCentres) {
  const auto h = cropHandles(frontCamera(true), 200, 200, kBox);
  ASSERT_TRUE(h[int(CropFace::MaxX)].screen && h[int(CropFace::MinX)].screen);
  EXPECT_EQ(h[int(CropFace::MaxX)].world, glm::dvec3(10.0, 0.0, 0.0));
  EXPECT_NEAR(h[int(CropFace::MaxX)].screen->x, 120.0, 1e-9);  // 2 pixels per mm, right
  EXPECT_NEAR(h[int(CropFace::MinX)].screen->x, 80.0, 1e-9);
  EXPECT_NEAR(h[int(CropFace::MaxZ)].screen->y, 80.0, 1e-9);   // up is smaller y
  EXPECT_NEAR(h[int(CropFace::MinZ)].screen->y, 120.0, 1e-9);
  EXPECT_NEAR(h[int(CropFace::MinY)].screen->x, 100.0, 1e-9);  // seen end-on: the centre
  EXPECT_EQ(cropEdges(frontCamera(false), 200, 200, kBox).size(), 12u);
}

TEST(CropGizmo, EdgesBehindTheCameraAreLeftOut) {
  Camera cam = frontCamera(false);
  cam.eye = {0.0, 0.0, 0.0};  // inside the box: the corners at y = -10 are behind
  cam.target = {0.0, 1.0, 0.0};
  EXPECT_EQ(cropEdges(cam, 200, 200, kBox).size(), 4u);  // the far face's edges
}

TEST(CropGizmo, HitTestPicksTheNearestHandleWithinTolerance) {
  const Camera cam = frontCamera(true);
  EXPECT_EQ(hitCropHandle(cam, 200, 200, kBox, {123.0, 101.0}), CropFace::MaxX);
  EXPECT_EQ(hitCropHandle(cam, 200, 200, kBox, {100.0, 84.0}), CropFace::MaxZ);
  EXPECT_FALSE(hitCropHandle(cam, 200, 200, kBox, {130.0, 100.0}).has_value());
  EXPECT_EQ(hitCropHandle(cam, 200, 200, kBox, {130.0, 100.0}, 12.0), CropFace::MaxX);
  // The two y faces coincide at the centre: the near one (min y, facing the eye) is hit.
  EXPECT_EQ(hitCropHandle(cam, 200, 200, kBox, {100.0, 100.0}), CropFace::MinY);
}

TEST(CropGizmo, DragMovesTheFaceByTheProjectedMotion) {
  const Camera cam = frontCamera(true);
  // 20 pixels right at 2 pixels per mm: 10 mm; vertical motion does not move an x face.
  CropBox b = dragCropFace(cam, 200, 200, kBox, CropFace::MaxX, {20.0, 7.0}, kWithin);
  EXPECT_NEAR(b.max.x, 20.0, 1e-6);
  EXPECT_EQ(b.min, kBox.min);
  EXPECT_EQ(b.max.y, kBox.max.y);
  b = dragCropFace(cam, 200, 200, kBox, CropFace::MinZ, {3.0, 10.0}, kWithin);  // down
  EXPECT_NEAR(b.min.z, -15.0, 1e-6);
  // The axis seen end-on does not move.
  EXPECT_EQ(dragCropFace(cam, 200, 200, kBox, CropFace::MaxY, {30.0, 30.0}, kWithin), kBox);
}

TEST(CropGizmo, DragUnderPerspectiveKeepsTheHandleUnderTheMouse) {
  const Camera cam = frontCamera(false);
  const glm::dvec2 before = *cropHandles(cam, 400, 300, kBox)[int(CropFace::MaxZ)].screen;
  const CropBox b = dragCropFace(cam, 400, 300, kBox, CropFace::MaxZ, {0.0, -25.0}, kWithin);
  const glm::dvec2 after = *cropHandles(cam, 400, 300, b)[int(CropFace::MaxZ)].screen;
  EXPECT_GT(b.max.z, kBox.max.z);
  EXPECT_NEAR(after.y - before.y, -25.0, 0.05);
  EXPECT_NEAR(after.x, before.x, 1e-9);
}

TEST(CropGizmo, DragIsClampedToTheMinimumSizeAndTheBounds) {
  const Camera cam = frontCamera(true);
  CropBox b = dragCropFace(cam, 200, 200, kBox, CropFace::MinX, {500.0, 0.0}, kWithin, 2.0);
  EXPECT_DOUBLE_EQ(b.min.x, kBox.max.x - 2.0);
  b = dragCropFace(cam, 200, 200, kBox, CropFace::MaxX, {-500.0, 0.0}, kWithin, 2.0);
  EXPECT_DOUBLE_EQ(b.max.x, kBox.min.x + 2.0);
  b = dragCropFace(cam, 200, 200, kBox, CropFace::MaxX, {500.0, 0.0}, kWithin, 2.0);
  EXPECT_DOUBLE_EQ(b.max.x, kWithin.max.x);
  b = dragCropFace(cam, 200, 200, kBox, CropFace::MinZ, {0.0, 500.0}, kWithin, 2.0);
  EXPECT_DOUBLE_EQ(b.min.z, kWithin.min.z);
}

}  // namespace
}  // namespace easel
