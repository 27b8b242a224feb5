#include "app/viewer/event_script.h"

#include <filesystem>

#include "data/json/json_document.h"
#include "data/json/json_fields.h"
#include "data/deemphasis.h"
#include "data/scene/reconstruction.h"
#include "data/standard_views.h"
#include "tf/transfer_function.h"
#include "tf/widget.h"

namespace easel {

namespace {

class ScriptReader : private JsonFields {
 public:
  ScriptReader(const std::string& source, std::shared_ptr<const JsonLocator> locator)
      : JsonFields(source, std::move(locator)), dir_(std::filesystem::path(source).parent_path()) {}

  std::vector<ScriptEvent> read(const Json& root) const {
    if (!root.is_array())
      fail("", "an event script is a JSON array of events, got " + describeJson(root));
    std::vector<ScriptEvent> events;
    for (std::size_t i = 0; i < root.size(); ++i) events.push_back(event(root[i], at("", i)));
    return events;
  }

 private:
  glm::dvec2 point(const Json& j, const std::string& p) const {
    const auto v = numbers(j, p, 2, {-1e5, 1e5});
    return {v[0], v[1]};
  }

  ScriptEvent event(const Json& j, const std::string& p) const {
    expectObject(j, p);
    const Json* t = member(j, "type");
    if (!t) fail(p, "an event needs 'type'");
    const std::string type = string(*t, at(p, "type"));
    ScriptEvent e;
    e.where = where(p);
    auto required = [&](const char* key) -> const Json& {
      const Json* v = member(j, key);
      if (!v) fail(p, "a '" + type + "' event needs '" + key + "'");
      return *v;
    };
    if (type == "drag") {
      checkKeys(j, p, {"type", "from", "to", "steps"});
      e.type = ScriptEvent::Type::Drag;
      e.from = point(required("from"), at(p, "from"));
      e.to = point(required("to"), at(p, "to"));
      if (const Json* s = member(j, "steps")) e.steps = int(integer(*s, at(p, "steps"), 1, 1000));
    } else if (type == "scroll") {
      checkKeys(j, p, {"type", "dy"});
      e.type = ScriptEvent::Type::Scroll;
      e.value = number(required("dy"), at(p, "dy"), {-100.0, 100.0});
    } else if (type == "key") {
      checkKeys(j, p, {"type", "key"});
      e.type = ScriptEvent::Type::Key;
      e.text = string(required("key"), at(p, "key"));
      if (e.text != "r" && e.text != "q" && e.text != "escape")
        fail(at(p, "key"), "unknown key '" + e.text + "' (known: r, q, escape)");
    } else if (type == "view") {
      checkKeys(j, p, {"type", "name"});
      e.type = ScriptEvent::Type::View;
      e.text = string(required("name"), at(p, "name"));
      if (!standardViewFromName(e.text))
        fail(at(p, "name"), "unknown view '" + e.text +
                                "' (known: anterior, posterior, left, right, superior, inferior)");
    } else if (type == "target_ms") {
      checkKeys(j, p, {"type", "value"});
      e.type = ScriptEvent::Type::TargetMs;
      e.value = number(required("value"), at(p, "value"), {5.0, 2000.0});
    } else if (type == "idle") {
      checkKeys(j, p, {"type"});
      e.type = ScriptEvent::Type::Idle;
    } else if (type == "wait") {
      checkKeys(j, p, {"type", "seconds"});
      e.type = ScriptEvent::Type::Wait;
      e.value = number(required("seconds"), at(p, "seconds"), {0.0, 60.0});
    } else if (type == "screenshot" || type == "window_screenshot") {
      checkKeys(j, p, {"type", "file"});
      e.type = type == "screenshot" ? ScriptEvent::Type::Screenshot
                                    : ScriptEvent::Type::WindowScreenshot;
      e.text = resolved(string(required("file"), at(p, "file")));
    } else if (type == "open") {
      checkKeys(j, p, {"type", "file", "series"});
      e.type = ScriptEvent::Type::Open;
      e.text = string(required("file"), at(p, "file"));
      if (const Json* s = member(j, "series")) e.series = string(*s, at(p, "series"));
      const std::filesystem::path f = e.text;
      if (e.text.rfind("phantom:", 0) != 0 && !f.is_absolute() && !dir_.empty())
        e.text = (dir_ / f).lexically_normal().string();
    } else if (type == "tf_add") {
      checkKeys(j, p, {"type", "shape", "value", "y", "opacity"});
      e.type = ScriptEvent::Type::TfAdd;
      e.text = string(required("shape"), at(p, "shape"));
      WidgetShape shape;
      if (!shapeFromName(e.text, &shape) || shape == WidgetShape::Points)
        fail(at(p, "shape"), "unknown shape '" + e.text +
                                 "' (known: trapezoid, gaussian, ramp, box; 2D: ellipse, "
                                 "rectangle, triangle)");
      e.value = number(required("value"), at(p, "value"), {-1e7, 1e7});
      if (isShape2D(shape))
        e.from.y = number(required("y"), at(p, "y"), {-1e7, 1e7});
      else if (member(j, "y"))
        fail(at(p, "y"), "a 1D shape ('" + e.text + "') takes no 'y' (its height is 'opacity')");
      e.to.y = 0.5;
      if (const Json* o = member(j, "opacity")) e.to.y = number(*o, at(p, "opacity"), {0.0, 1.0});
    } else if (type == "tf_drag") {
      checkKeys(j, p, {"type", "widget", "point", "by", "handle", "steps"});
      e.type = ScriptEvent::Type::TfDrag;
      e.widget = int(integer(required("widget"), at(p, "widget"), 0, 100000));
      if (const Json* k = member(j, "point")) {
        e.point = int(integer(*k, at(p, "point"), 0, 100000));
        if (member(j, "handle"))
          fail(at(p, "handle"), "a control point ('point') is dragged as it is: no 'handle'");
      }
      const auto by = numbers(required("by"), at(p, "by"), 2, {-1e7, 1e7});
      e.to = {by[0], by[1]};
      e.steps = 4;
      if (const Json* s = member(j, "steps")) e.steps = int(integer(*s, at(p, "steps"), 1, 1000));
      if (const Json* h = member(j, "handle")) {
        e.handle = string(*h, at(p, "handle"));
        if (e.handle != "body" && e.handle != "left" && e.handle != "right" &&
            e.handle != "top" && e.handle != "bottom")
          fail(at(p, "handle"), "unknown handle '" + e.handle +
                                    "' (known: body, left, right; 2D also top, bottom)");
        const bool side = e.handle == "left" || e.handle == "right";
        if (side && e.to.y != 0.0)
          fail(at(p, "by"),
               "an edge is dragged in value only: 'by' needs an opacity of 0 (2D: a y of 0)");
        if (!side && e.handle != "body" && e.to.x != 0.0)
          fail(at(p, "by"), "a top or bottom edge is dragged in y only: 'by' needs an x of 0");
      }
    } else if (type == "tf") {
      checkKeys(j, p, {"type", "command", "file", "widget", "value", "point", "rule", "axes"});
      e.type = ScriptEvent::Type::Tf;
      e.text = string(required("command"), at(p, "command"));
      if (e.text != "undo" && e.text != "redo" && e.text != "save" && e.text != "load" &&
          e.text != "show" && e.text != "add_point" && e.text != "remove_point" &&
          e.text != "combine" && e.text != "canvas")
        fail(at(p, "command"), "unknown tf command '" + e.text +
                                   "' (known: undo, redo, save, load, show, add_point, "
                                   "remove_point, combine, canvas)");
      const bool needsFile = e.text == "save" || e.text == "load";
      if (needsFile)
        e.file = resolved(string(required("file"), at(p, "file")));
      else if (member(j, "file"))
        fail(at(p, "file"), "'" + e.text + "' takes no 'file'");
      // Each command's own keys, required; the others refused like 'file' above.
      const bool addPoint = e.text == "add_point", removePoint = e.text == "remove_point";
      const std::pair<const char*, bool> own[] = {{"widget", addPoint || removePoint},
                                                  {"value", addPoint},
                                                  {"point", removePoint},
                                                  {"rule", e.text == "combine"},
                                                  {"axes", e.text == "canvas"}};
      for (const auto& [key, needed] : own)
        if (!needed && member(j, key)) fail(at(p, key), "'" + e.text + "' takes no '" + key + "'");
      if (addPoint || removePoint)
        e.widget = int(integer(required("widget"), at(p, "widget"), 0, 100000));
      if (addPoint) e.value = number(required("value"), at(p, "value"), {-1e7, 1e7});
      if (removePoint) e.point = int(integer(required("point"), at(p, "point"), 0, 100000));
      if (e.text == "combine") {
        e.mode = string(required("rule"), at(p, "rule"));
        CombineRule rule;
        if (!combineRuleFromName(*e.mode, &rule))
          fail(at(p, "rule"),
               "unknown combine rule '" + *e.mode + "' (known: max-opacity, additive)");
      }
      if (e.text == "canvas") {
        e.mode = string(required("axes"), at(p, "axes"));
        if (*e.mode != "value" && *e.mode != "value-gradient")
          fail(at(p, "axes"), "unknown canvas '" + *e.mode + "' (known: value, value-gradient)");
      }
    } else if (type == "answer") {
      checkKeys(j, p, {"type", "button", "file"});
      e.type = ScriptEvent::Type::Answer;
      e.text = string(required("button"), at(p, "button"));
      if (e.text != "save" && e.text != "discard" && e.text != "cancel")
        fail(at(p, "button"), "unknown button '" + e.text + "' (known: save, discard, cancel)");
      if (const Json* f = member(j, "file")) {
        if (e.text != "save") fail(at(p, "file"), "only 'save' takes a 'file'");
        e.file = resolved(string(*f, at(p, "file")));
      }
    } else if (type == "volume" || type == "mesh") {
      const bool volume = type == "volume";
      if (volume)
        checkKeys(j, p, {"type", "index", "visible", "weight", "translate", "rotate", "edit"});
      else
        checkKeys(j, p, {"type", "index", "visible", "color", "translate", "rotate"});
      e.type = volume ? ScriptEvent::Type::Volume : ScriptEvent::Type::Mesh;
      e.index = int(integer(required("index"), at(p, "index"), 0, 100000));
      if (const Json* v = member(j, "visible")) e.visible = boolean(*v, at(p, "visible"));
      if (const Json* w = member(j, "weight")) e.weight = number(*w, at(p, "weight"), {0.0, 1.0});
      if (const Json* c = member(j, "color")) {
        const auto v = numbers(*c, at(p, "color"), 4, {0.0, 1.0});
        e.color = glm::dvec4(v[0], v[1], v[2], v[3]);
      }
      auto vec3 = [&](const char* key) -> std::optional<glm::dvec3> {
        const Json* m = member(j, key);
        if (!m) return std::nullopt;
        const auto v = numbers(*m, at(p, key), 3, {-1e4, 1e4});
        return glm::dvec3(v[0], v[1], v[2]);
      };
      e.translate = vec3("translate");
      e.rotate = vec3("rotate");
      if (const Json* d = member(j, "edit")) e.edit = boolean(*d, at(p, "edit"));
    } else if (type == "conditions") {
      checkKeys(j, p, {"type", "rules", "context_opacity", "ramp_width", "mode"});
      e.type = ScriptEvent::Type::Conditions;
      const Json& rules = required("rules");
      if (!rules.is_array()) fail(at(p, "rules"), "expected an array of rule strings");
      for (std::size_t i = 0; i < rules.size(); ++i)
        e.rules.push_back(string(rules[i], at(at(p, "rules"), i)));
      if (const Json* o = member(j, "context_opacity"))
        e.contextOpacity = number(*o, at(p, "context_opacity"), {0.0, 1.0});
      if (const Json* w = member(j, "ramp_width"))
        e.rampWidth = number(*w, at(p, "ramp_width"), {0.0, 1.0});
      if (const Json* m = member(j, "mode")) {
        e.mode = string(*m, at(p, "mode"));
        DeEmphasis d;
        if (!deEmphasisFromName(*e.mode, &d))
          fail(at(p, "mode"), "unknown mode '" + *e.mode + "' (known: opacity, saturation, both)");
      }
    } else if (type == "crop_box" || type == "clip_plane") {
      const bool box = type == "crop_box";
      const char* offKey = box ? "off" : "clear";
      const char* first = box ? "min" : "point";
      const char* second = box ? "max" : "normal";
      checkKeys(j, p, {"type", first, second, offKey});
      e.type = box ? ScriptEvent::Type::CropBox : ScriptEvent::Type::ClipPlane;
      if (const Json* o = member(j, offKey)) e.off = boolean(*o, at(p, offKey));
      if (!e.off) {
        const auto u = numbers(required(first), at(p, first), 3, {-1e5, 1e5});
        const auto v = numbers(required(second), at(p, second), 3, {-1e5, 1e5});
        e.a = {u[0], u[1], u[2]};
        e.b = {v[0], v[1], v[2]};
      }
    } else if (type == "panel") {
      checkKeys(j, p, {"type", "open"});
      e.type = ScriptEvent::Type::Panel;
      e.text = string(required("open"), at(p, "open"));
      if (e.text != "scene" && e.text != "clipping" && e.text != "reconstruction" &&
          e.text != "tf")
        fail(at(p, "open"), "unknown section '" + e.text +
                                "' (known: scene, clipping, reconstruction, tf)");
    } else if (type == "crop_drag") {
      checkKeys(j, p, {"type", "face", "by", "steps"});
      e.type = ScriptEvent::Type::CropDrag;
      e.text = string(required("face"), at(p, "face"));
      const char* faces[] = {"min_x", "max_x", "min_y", "max_y", "min_z", "max_z"};
      e.widget = -1;
      for (int f = 0; f < 6; ++f)
        if (e.text == faces[f]) e.widget = f;
      if (e.widget < 0)
        fail(at(p, "face"), "unknown face '" + e.text +
                                "' (known: min_x, max_x, min_y, max_y, min_z, max_z)");
      const auto by = numbers(required("by"), at(p, "by"), 2, {-1e4, 1e4});
      e.to = {by[0], by[1]};
      e.steps = 4;
      if (const Json* s = member(j, "steps")) e.steps = int(integer(*s, at(p, "steps"), 1, 1000));
    } else if (type == "reconstruction") {
      checkKeys(j, p, {"type", "mode", "sigma"});
      e.type = ScriptEvent::Type::Reconstruction;
      e.mode = string(required("mode"), at(p, "mode"));
      if (!reconstructionFromName(*e.mode))
        fail(at(p, "mode"),
             "unknown reconstruction '" + *e.mode + "' (known: standard, boundary-aware)");
      if (const Json* s = member(j, "sigma")) e.sigma = number(*s, at(p, "sigma"), {0.01, 4.0});
    } else {
      fail(at(p, "type"), "unknown event type '" + type +
                              "' (known: drag, scroll, key, view, target_ms, idle, wait, "
                              "screenshot, window_screenshot, open, tf_add, tf_drag, tf, "
                              "answer, volume, mesh, conditions, reconstruction, crop_box, clip_plane, "
                              "crop_drag, panel)");
    }
    return e;
  }

  std::string resolved(const std::filesystem::path& f) const {
    return (f.is_absolute() || dir_.empty() ? f : dir_ / f).lexically_normal().string();
  }

  std::filesystem::path dir_;
};

}  // namespace

std::vector<ScriptEvent> parseEventScript(const std::string& text, const std::string& source) {
  const JsonDocument doc = parseJsonDocument(text, source);
  return ScriptReader(source, doc.locator).read(doc.root);
}

std::vector<ScriptEvent> loadEventScript(const std::string& path) {
  return parseEventScript(readTextFile(path, 1u << 20, "event script"), path);
}

}  // namespace easel
