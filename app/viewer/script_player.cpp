#include "app/viewer/script_player.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include "app/viewer/shown_scene.h"
#include "data/error.h"
#include "data/standard_views.h"

namespace easel {

const ScriptEvent* ScriptPlayer::step(ViewerInteraction& ui, PointerInput& pointer,
                                      ProgressiveQuality& quality, TfEditor* editor) {
  if (done()) return nullptr;
  const ScriptEvent& e = events_[next_];
  switch (e.type) {
    case ScriptEvent::Type::TfDrag: {
      if (!editor) {
        std::fprintf(stderr, "easel: error: %s: tf_drag: %s\n", e.where.c_str(), kNoEditor);
        break;
      }
      try {
        if (dragStep_ == 0) editor->beginDrag();
        ++dragStep_;
        const bool vertical = e.handle == "top" || e.handle == "bottom";
        if (e.point >= 0)
          editor->movePoint(e.widget, e.point, e.to.x / e.steps, e.to.y / e.steps);
        else if (e.handle == "body")
          editor->move(e.widget, e.to.x / e.steps, e.to.y / e.steps);
        else
          editor->resize(e.widget,
                         e.handle == "left"    ? TfHandle::LeftEdge
                         : e.handle == "right" ? TfHandle::RightEdge
                         : e.handle == "top"   ? TfHandle::TopEdge
                                               : TfHandle::BottomEdge,
                         (vertical ? e.to.y : e.to.x) / e.steps);
        if (dragStep_ < e.steps) return nullptr;
      } catch (const Error& err) {
        std::fprintf(stderr, "easel: error: %s: tf_drag: %s\n", e.where.c_str(), err.what());
      }
      editor->endDrag();
      dragStep_ = 0;
      break;
    }
    case ScriptEvent::Type::Drag: {
      if (dragStep_ == 0) pointer.press(e.from.x, e.from.y);
      ++dragStep_;
      const double t = double(dragStep_) / e.steps;
      pointer.move(e.from.x + t * (e.to.x - e.from.x), e.from.y + t * (e.to.y - e.from.y));
      if (dragStep_ < e.steps) return nullptr;
      pointer.release();
      dragStep_ = 0;
      break;
    }
    case ScriptEvent::Type::CropDrag: {  // a drag that starts on the face's handle
      if (dragStep_ == 0) {
        const auto at = pointer.handleOnScreen(CropFace(e.widget));
        if (!at) {
          std::fprintf(stderr, "easel: error: %s: crop_drag: no crop box handle %s in view\n",
                       e.where.c_str(), e.text.c_str());
          break;
        }
        dragFrom_ = *at;
        pointer.press(at->x, at->y);
      }
      ++dragStep_;
      const double t = double(dragStep_) / e.steps;
      pointer.move(dragFrom_.x + t * e.to.x, dragFrom_.y + t * e.to.y);
      if (dragStep_ < e.steps) return nullptr;
      pointer.release();
      dragStep_ = 0;
      break;
    }
    case ScriptEvent::Type::Scroll:
      ui.scroll(e.value);
      break;
    case ScriptEvent::Type::View:
      ui.view(*standardViewFromName(e.text));
      break;
    case ScriptEvent::Type::TargetMs:
      quality.setTargetMs(e.value);
      break;
    case ScriptEvent::Type::Wait:
      std::this_thread::sleep_for(std::chrono::duration<double>(e.value));
      break;
    default:
      ++next_;
      return &e;
  }
  ++next_;
  return nullptr;
}

}  // namespace easel
