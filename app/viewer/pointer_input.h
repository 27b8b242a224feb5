#pragma once
// Where the left button's drags go (GL-free, so scripts and tests drive what the mouse does):
// onto a crop-box face handle under the pointer when the handles are shown (the face follows
// the pointer, app/viewer/crop_gizmo.h), else to the camera (app/viewer/interaction.h).
#include <glm/vec2.hpp>
#include <optional>

#include "app/viewer/crop_gizmo.h"
#include "app/viewer/interaction.h"
#include "data/scene/clipping.h"

namespace easel {

class PointerInput {
 public:
  // `clipping` holds the crop box the handles move (kept within `within`, the scene's bounds);
  // `showHandles` says whether they are grabbed. Both outlive this object.
  PointerInput(Clipping* clipping, const bool* showHandles)
      : clipping_(clipping), showHandles_(showHandles) {}

  void setCamera(ViewerInteraction* ui) { ui_ = ui; }
  void setWindow(int width, int height, const Bounds& within);

  void press(double x, double y);
  void move(double x, double y);
  void release();
  // Where face's handle is in the window (empty without a crop box or not in front).
  std::optional<glm::dvec2> handleOnScreen(CropFace face) const;
  // The grabbed face (a CropFace) or -1.
  int grabbed() const { return face_ ? int(*face_) : -1; }
  // Whether a handle drag changed the box since the last call (and clears it).
  bool takeBoxChanged();

 private:
  Clipping* clipping_;
  const bool* showHandles_;
  ViewerInteraction* ui_ = nullptr;
  int width_ = 1, height_ = 1;
  Bounds within_{};
  std::optional<CropFace> face_;
  glm::dvec2 last_{0.0};
  bool changed_ = false;
};

}  // namespace easel
