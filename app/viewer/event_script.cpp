#include "app/viewer/event_script.h"

#include <filesystem>

#include "data/json/json_document.h"
#include "data/json/json_fields.h"
#include "data/standard_views.h"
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
      checkKeys(j, p, {"type", "file"});
      e.type = ScriptEvent::Type::Open;
      e.text = string(required("file"), at(p, "file"));
      const std::filesystem::path f = e.text;
      if (e.text.rfind("phantom:", 0) != 0 && !f.is_absolute() && !dir_.empty())
        e.text = (dir_ / f).lexically_normal().string();
    } else if (type == "tf_add") {
      checkKeys(j, p, {"type", "shape", "value", "opacity"});
      e.type = ScriptEvent::Type::TfAdd;
      e.text = string(required("shape"), at(p, "shape"));
      WidgetShape shape;
      if (!shapeFromName(e.text, &shape) || isShape2D(shape) || shape == WidgetShape::Points)
        fail(at(p, "shape"),
             "unknown shape '" + e.text + "' (known: trapezoid, gaussian, ramp, box)");
      e.value = number(required("value"), at(p, "value"), {-1e7, 1e7});
      e.to.y = 0.5;
      if (const Json* o = member(j, "opacity")) e.to.y = number(*o, at(p, "opacity"), {0.0, 1.0});
    } else if (type == "tf_drag") {
      checkKeys(j, p, {"type", "widget", "by", "handle", "steps"});
      e.type = ScriptEvent::Type::TfDrag;
      e.widget = int(integer(required("widget"), at(p, "widget"), 0, 100000));
      const auto by = numbers(required("by"), at(p, "by"), 2, {-1e7, 1e7});
      e.to = {by[0], by[1]};
      e.steps = 4;
      if (const Json* s = member(j, "steps")) e.steps = int(integer(*s, at(p, "steps"), 1, 1000));
      if (const Json* h = member(j, "handle")) {
        e.handle = string(*h, at(p, "handle"));
        if (e.handle != "body" && e.handle != "left" && e.handle != "right")
          fail(at(p, "handle"), "unknown handle '" + e.handle + "' (known: body, left, right)");
        if (e.handle != "body" && e.to.y != 0.0)
          fail(at(p, "by"), "an edge is dragged in value only: 'by' needs an opacity of 0");
      }
    } else if (type == "tf") {
      checkKeys(j, p, {"type", "command", "file"});
      e.type = ScriptEvent::Type::Tf;
      e.text = string(required("command"), at(p, "command"));
      if (e.text != "undo" && e.text != "redo" && e.text != "save" && e.text != "load")
        fail(at(p, "command"),
             "unknown tf command '" + e.text + "' (known: undo, redo, save, load)");
      const bool needsFile = e.text == "save" || e.text == "load";
      if (needsFile)
        e.file = resolved(string(required("file"), at(p, "file")));
      else if (member(j, "file"))
        fail(at(p, "file"), "'" + e.text + "' takes no 'file'");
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
    } else {
      fail(at(p, "type"), "unknown event type '" + type +
                              "' (known: drag, scroll, key, view, target_ms, idle, wait, "
                              "screenshot, window_screenshot, open, tf_add, tf_drag, tf, "
                              "answer)");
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
