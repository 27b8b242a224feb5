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
//   {"type": "open", "file": "dicom-dir", "series": "1.2.3"}     a DICOM folder at one of its
//                                                                series, as the picker opens it
// The transfer-function editor of single-volume scenes (app/viewer/tf_editor.h for 1D TFs,
// tf_editor_2d.h for 2D ones, whose canvas is x = value or channel a, y = gradient magnitude or
// channel b):
//   {"type": "tf_add", "shape": "gaussian", "value": 300, "opacity": 0.5}   add a widget
//   {"type": "tf_add", "shape": "ellipse", "value": 300, "y": 40, "opacity": 0.5}
//        a 2D widget (ellipse, rectangle, triangle) at canvas (value, y); 1D shapes take no y
//   {"type": "tf_drag", "widget": 0, "by": [dvalue, dopacity], "handle": "body", "steps": 4}
//        drag a widget's body (or its "left" / "right" edge: dopacity must be 0), one undo step;
//        2D: "by" is [dx, dy] on the canvas, "top" / "bottom" edges take [0, dy]
//   {"type": "tf_drag", "widget": 0, "point": 2, "by": [dvalue, dopacity], "steps": 4}
//        drag control point 2 of a points widget (its own opacity, kept in [0, 1]; its value
//        kept between its neighbours'); no "handle"
//   {"type": "tf", "command": "undo" | "redo" | "save" | "load" | "show", "file": "tf.json"}
//        (file for save and load only; show opens the panel's collapsed editor section)
//   {"type": "tf", "command": "add_point", "widget": 0, "value": 100}
//   {"type": "tf", "command": "remove_point", "widget": 0, "point": 2}
//        a points widget's control points (add_point: on its curve as it is there)
//   {"type": "tf", "command": "combine", "rule": "max-opacity" | "additive"}
//   {"type": "tf", "command": "canvas", "axes": "value" | "value-gradient"}
//        the editor's canvas: 1D, or 2D over value x gradient magnitude (the function
//        converted, app/viewer/tf_convert.h; switching back restores the other editor)
//   {"type": "answer", "button": "save" | "discard" | "cancel", "file": "tf.json"}
//        answers the unsaved-changes prompt (file for save only; default: the last TF file).
//        With unsaved TF changes an "open" (or a "q" key) asks first and does not hold the
//        script, which goes on to answer.
// The scene panel (app/viewer/scene_edits.h) of fused and hybrid scenes, object by index:
//   {"type": "volume", "index": 1, "visible": false, "weight": 0.5, "translate": [x, y, z],
//    "rotate": [x, y, z], "edit": true}       (each key but index optional; edit: the editor
//                                              shows this volume's function)
//   {"type": "mesh", "index": 0, "visible": true, "color": [r, g, b, a], "translate": [...],
//    "rotate": [...]}
// The reconstruction and conditions section of single-volume scenes:
//   {"type": "conditions", "rules": ["air near blood > 0.2"], "context_opacity": 0.1,
//    "ramp_width": 0.1, "mode": "opacity"}      (the function's spatial conditions: one
//                                                 undoable edit; keys but rules optional)
//   {"type": "reconstruction", "mode": "boundary-aware" | "standard", "sigma": 1.5}
// Clipping (docs/clipping.md):
//   {"type": "crop_box", "min": [x, y, z], "max": [x, y, z]}   (world mm) or {"type":
//    "crop_box", "off": true}
//   {"type": "clip_plane", "point": [x, y, z], "normal": [x, y, z]}   adds a plane, or
//   {"type": "clip_plane", "clear": true}                           removes them all
//   {"type": "crop_drag", "face": "max_x", "by": [dx, dy], "steps": 4}   a mouse drag from the
//    face's handle (min_x, max_x, min_y, max_y, min_z, max_z) by dx, dy window pixels
// The panel: {"type": "panel", "open": "scene" | "clipping" | "reconstruction" | "tf"} opens a
// collapsed section (for screenshots).
// Coordinates are window pixels, top-left origin.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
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
    Answer,
    Volume,
    Mesh,
    Conditions,
    Reconstruction,
    CropBox,
    ClipPlane,
    CropDrag,
    Panel
  };
  Type type = Type::Idle;
  glm::dvec2 from{0.0}, to{0.0};
  int steps = 8;
  // scroll dy, target ms, wait seconds, tf_add value (opacity in to.y, a 2D widget's y in
  // from.y)
  double value = 0.0;
  std::string text;    // key, view name, screenshot file; tf_add shape, tf command, answer
  std::string file;    // tf save/load, answer save (resolved like screenshot files)
  std::string series;  // open: the DICOM SeriesInstanceUID (empty: the loader's choice)
  int widget = 0;      // tf_drag, tf add_point / remove_point
  int point = -1;      // tf_drag of a control point, tf remove_point; -1: none
  std::string handle = "body";  // tf_drag: body, left, right, top, bottom
  std::string where;            // "events.json:3 (/2)"
  // volume and mesh events: the object and what changes
  int index = 0;
  std::optional<bool> visible;
  std::optional<double> weight;
  std::optional<glm::dvec4> color;
  std::optional<glm::dvec3> translate, rotate;
  bool edit = false;
  // conditions: the rules (as lines) and what else is given; reconstruction: its mode in text;
  // tf combine: the rule in mode (add_point's value is in value)
  std::vector<std::string> rules;
  std::optional<double> contextOpacity, rampWidth, sigma;
  std::optional<std::string> mode;
  // crop_box (min, max; off), clip_plane (point, normal; clear), crop_drag (face in widget,
  // the motion in to, steps)
  glm::dvec3 a{0.0}, b{0.0};
  bool off = false;
};

// JsonError with the file's line for malformed JSON, unknown types or keys, missing or
// out-of-range values; InputError for an unreadable file. Screenshot and open paths resolve
// against the script's folder ("phantom:NAME" is kept as it is).
std::vector<ScriptEvent> loadEventScript(const std::string& path);
std::vector<ScriptEvent> parseEventScript(const std::string& text, const std::string& source);

}  // namespace easel
