#pragma once
// What the viewer's input does to the camera, apart from where the input comes from (GLFW
// callbacks or a script): left drag orbits about the target, scroll zooms, R resets, the
// standard views jump. GL-free, so scripts and tests drive exactly what the mouse does.
#include "data/camera.h"
#include "data/standard_views.h"

namespace easel {

class ViewerInteraction {
 public:
  ViewerInteraction(const Camera& home, const Bounds& bounds)
      : camera_(home), home_(home), bounds_(bounds) {}

  void press(double x, double y);
  void move(double x, double y);  // orbits while pressed
  void release() { dragging_ = false; }
  void scroll(double dy);  // positive: closer
  void reset();
  void view(StandardView v);

  const Camera& camera() const { return camera_; }
  bool dragging() const { return dragging_; }
  // Whether the camera changed since the last call (and clears it).
  bool takeChanged();

 private:
  Camera camera_, home_;
  Bounds bounds_;
  bool dragging_ = false, changed_ = true;
  double lastX_ = 0.0, lastY_ = 0.0;
};

}  // namespace easel
