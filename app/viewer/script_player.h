#pragma once
// Replays an event script (app/viewer/event_script.h) in the viewer window: one event per frame,
// a drag one step per frame, a widget drag too, so each event is drawn as a user's input would
// be. The events the window loop handles itself are handed back.
#include <glm/vec2.hpp>
#include <vector>

#include "app/viewer/event_script.h"
#include "app/viewer/interaction.h"
#include "app/viewer/pointer_input.h"
#include "app/viewer/progressive_quality.h"
#include "app/viewer/tf_editor.h"

namespace easel {

// Replays a script one event per frame (a drag one step per frame, a widget drag too), so each
// event is drawn as a user's input would be.
class ScriptPlayer {
 public:
  explicit ScriptPlayer(std::vector<ScriptEvent> events) : events_(std::move(events)) {}
  bool done() const { return next_ >= events_.size(); }
  // Applies the next step; returns the events the loop handles itself (idle, screenshot, key,
  // open, the editor's other events, answer), or null. `editor` is null where the scene has
  // none.
  const ScriptEvent* step(ViewerInteraction& ui, PointerInput& pointer, ProgressiveQuality& quality,
                          TfEditor* editor);

 private:
  std::vector<ScriptEvent> events_;
  std::size_t next_ = 0;
  glm::dvec2 dragFrom_{0.0};
  int dragStep_ = 0;
};

}  // namespace easel
