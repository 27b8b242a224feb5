#include "app/viewer/pointer_input.h"

namespace easel {

void PointerInput::setWindow(int width, int height, const Bounds& within) {
  width_ = std::max(width, 1);
  height_ = std::max(height, 1);
  within_ = within;
}

void PointerInput::press(double x, double y) {
  if (*showHandles_ && clipping_->cropBox && ui_) {
    face_ = hitCropHandle(ui_->camera(), width_, height_, *clipping_->cropBox, {x, y});
    if (face_) {
      last_ = {x, y};
      return;
    }
  }
  if (ui_) ui_->press(x, y);
}

void PointerInput::move(double x, double y) {
  if (face_ && clipping_->cropBox && ui_) {
    const CropBox moved = dragCropFace(ui_->camera(), width_, height_, *clipping_->cropBox, *face_,
                                       glm::dvec2(x, y) - last_, within_);
    last_ = {x, y};
    if (!(moved == *clipping_->cropBox)) {
      *clipping_->cropBox = moved;
      changed_ = true;
    }
    return;
  }
  if (ui_) ui_->move(x, y);
}

void PointerInput::release() {
  face_.reset();
  if (ui_) ui_->release();
}

std::optional<glm::dvec2> PointerInput::handleOnScreen(CropFace face) const {
  if (!clipping_->cropBox || !ui_) return std::nullopt;
  return cropHandles(ui_->camera(), width_, height_, *clipping_->cropBox)[std::size_t(face)].screen;
}

bool PointerInput::takeBoxChanged() {
  const bool c = changed_;
  changed_ = false;
  return c;
}

}  // namespace easel
