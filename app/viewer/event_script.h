#pragma once
// Scripted input for the viewer (`easel view --script events.json`, issue 9 part 8), so tests
// and demos drive the real window: a JSON array of events, replayed in order, one per frame.
//   {"type": "drag", "from": [x, y], "to": [x, y], "steps": 8}   left-button drag (orbit)
//   {"type": "scroll", "dy": 1}                                  zoom (positive: closer)
//   {"type": "key", "key": "r"}                                  a key (r: reset view)
//   {"type": "view", "name": "posterior"}                        a standard view
//   {"type": "target_ms", "value": 50}                           the interactive frame time
//   {"type": "idle"}                                             refine to full quality
//   {"type": "wait", "seconds": 0.2}
//   {"type": "screenshot", "file": "shot.png"}                   the rendered image (no panel)
//   {"type": "window_screenshot", "file": "w.png"}               the window as shown, panel too
//   {"type": "open", "file": "study.nii.gz"}                     File > Open; the script waits
//                                                                until it has loaded or failed
// The transfer-function editor (app/viewer/tf_editor.h) of single-volume scenes with 1D TFs:
//   {"type": "tf_add", "shape": "gaussian", "value": 300, "opacity": 0.5}   add a widget
//   {"type": "tf_drag", "widget": 0, "by": [dvalue, dopacity], "handle": "body", "steps": 4}
//        drag a widget's body (or its "left" / "right" edge: dopacity must be 0), one undo step
//   {"type": "tf", "command": "undo" | "redo" | "save" | "load", "file": "tf.json"}
//        (file for save and load only)
//   {"type": "answer", "button": "save" | "discard" | "cancel", "file": "tf.json"}
//        answers the unsaved-changes prompt (file for save only; default: the last TF file).
//        With unsaved TF changes an "open" (or a "q" key) asks first and does not hold the
//        script, which goes on to answer.
// Coordinates are window pixels, top-left origin.
#include <glm/vec2.hpp>
#include <string>
#include <vector>

namespace easel {

struct ScriptEvent {
  enum class Type {
    Drag,
    Scroll,
    Key,
    View,
    TargetMs,
    Idle,
    Wait,
    Screenshot,
    WindowScreenshot,
    Open,
    TfAdd,
    TfDrag,
    Tf,
    Answer
  };
  Type type = Type::Idle;
  glm::dvec2 from{0.0}, to{0.0};
  int steps = 8;
  double value = 0.0;  // scroll dy, target ms, wait seconds, tf_add value (opacity in to.y)
  std::string text;    // key, view name, screenshot file; tf_add shape, tf command, answer
  std::string file;    // tf save/load, answer save (resolved like screenshot files)
  int widget = 0;      // tf_drag
  std::string handle = "body";  // tf_drag: body, left, right
  std::string where;            // "events.json:3 (/2)"
};

// JsonError with the file's line for malformed JSON, unknown types or keys, missing or
// out-of-range values; InputError for an unreadable file. Screenshot and open paths resolve
// against the script's folder ("phantom:NAME" is kept as it is).
std::vector<ScriptEvent> loadEventScript(const std::string& path);
std::vector<ScriptEvent> parseEventScript(const std::string& text, const std::string& source);

}  // namespace easel
