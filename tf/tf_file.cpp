// Easel's transfer-function JSON: reading with errors that name the line, writing, loading any
// supported format. The format is described in docs/transfer-functions.md.
#include "tf/tf_file.h"

#include <fstream>

#include "data/json/json_document.h"
#include "data/json/json_file_write.h"
#include "data/json/json_print.h"
#include "tf/import/paraview_colormap.h"
#include "tf/import/slicer_volume_property.h"
#include "tf/presets.h"
#include "tf/spatial_conditions_json.h"

namespace easel {

namespace {
using Json = nlohmann::json;
constexpr double kMaxValue = 1e9;  // physical values beyond this are a mistake
const NumberRange kValues{-kMaxValue, kMaxValue};
const NumberRange kUnit{0.0, 1.0};
const NumberRange kPositive{0.0, kMaxValue, true};

class TfReader {
 public:
  explicit TfReader(const JsonFields& f) : f_(f) {}

  TransferFunction read(const Json& j, const std::string& pointer, const std::string& name,
                        bool requireVersion) const {
    f_.checkKeys(j, pointer,
                 {"format", "version", "name", "combine", "opacity_unit_distance", "widgets",
                  "points", "preset", "description", "spatial_conditions"});
    if (const Json* v = JsonFields::member(j, "version")) {
      const long long ver = f_.integer(*v, f_.at(pointer, "version"), 1, 1 << 20);
      if (ver > kTransferFunctionVersion)
        f_.fail(f_.at(pointer, "version"),
                "transfer-function version " + std::to_string(ver) + " is newer than this Easel (" +
                    std::to_string(kTransferFunctionVersion) + "); update Easel to read it");
    } else if (requireVersion) {
      f_.fail(pointer, "missing 'version' (this Easel writes version " +
                           std::to_string(kTransferFunctionVersion) + ")");
    }
    if (const Json* fmt = JsonFields::member(j, "format")) {
      const std::string s = f_.string(*fmt, f_.at(pointer, "format"));
      if (s != "easel-transfer-function")
        f_.fail(f_.at(pointer, "format"), "expected \"easel-transfer-function\", got \"" + s + "\"");
    }
    std::string tfName = name;
    if (const Json* n = JsonFields::member(j, "name")) tfName = f_.string(*n, f_.at(pointer, "name"));

    const Json* widgets = JsonFields::member(j, "widgets");
    const Json* points = JsonFields::member(j, "points");
    const Json* preset = JsonFields::member(j, "preset");
    const int given = (widgets ? 1 : 0) + (points ? 1 : 0) + (preset ? 1 : 0);
    if (given != 1)
      f_.fail(pointer, given == 0 ? "needs 'widgets', 'points' or 'preset'"
                                  : "give only one of 'widgets', 'points' and 'preset'");
    TransferFunction tf;
    if (preset) {
      const std::string p = f_.at(pointer, "preset");
      const std::string presetName = f_.string(*preset, p);
      if (!isPresetName(presetName))
        f_.fail(p, "unknown preset '" + presetName + "'" + suggestion(presetName, presetNames()) +
                       " (known: " + joinNames(presetNames()) + ")");
      tf = presetTransferFunction(presetName);
      if (JsonFields::member(j, "combine"))
        f_.fail(f_.at(pointer, "combine"), "a preset brings its own combination rule");
    } else {
      CombineRule rule = CombineRule::MaxOpacity;
      if (const Json* c = JsonFields::member(j, "combine")) {
        const std::string p = f_.at(pointer, "combine");
        const std::string s = f_.string(*c, p);
        if (!combineRuleFromName(s, &rule))
          f_.fail(p, "unknown combination '" + s + "'" +
                         suggestion(s, {"max-opacity", "additive"}) +
                         " (known: max-opacity, additive)");
      }
      std::vector<Widget> list;
      if (points) {
        list.push_back(legacyPoints(*points, f_.at(pointer, "points")));
      } else {
        const std::string p = f_.at(pointer, "widgets");
        if (!widgets->is_array() || widgets->empty())
          f_.fail(p, "expected a non-empty array of widgets, got " + describeJson(*widgets));
        for (std::size_t i = 0; i < widgets->size(); ++i)
          list.push_back(widget((*widgets)[i], f_.at(p, i)));
      }
      try {
        tf = TransferFunction(std::move(list), rule, tfName);
      } catch (const JsonError&) {
        throw;
      } catch (const Error& e) {
        f_.fail(pointer, e.what());  // e.g. 2D widgets over two kinds of axes
      }
    }
    tf.setName(tfName.empty() ? tf.name() : tfName);
    if (const Json* u = JsonFields::member(j, "opacity_unit_distance"))
      tf.opacityUnitDistance =
          f_.number(*u, f_.at(pointer, "opacity_unit_distance"), {0.0, 1e4, true});
    if (const Json* c = JsonFields::member(j, "spatial_conditions"))
      tf.conditions =
          readSpatialConditions(*c, f_, f_.at(pointer, "spatial_conditions"), tf.labels());
    return tf;
  }

 private:
  // [[value, r, g, b, a], ...]: the scene format's original piecewise-linear function.
  Widget legacyPoints(const Json& points, const std::string& p) const {
    if (!points.is_array() || points.empty())
      f_.fail(p, "expected a non-empty array of [value, r, g, b, a], got " + describeJson(points));
    Widget w;
    w.shape = WidgetShape::Points;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::string pi = f_.at(p, i);
      const Json& e = points[i];
      if (!e.is_array() || e.size() != 5)
        f_.fail(pi, "expected [value, r, g, b, a], got " + describeJson(e));
      const double v = f_.number(e[0], f_.at(pi, 0), kValues);
      glm::dvec4 c;
      for (std::size_t k = 0; k < 4; ++k) c[int(k)] = f_.number(e[k + 1], f_.at(pi, k + 1), kUnit);
      if (!w.opacityPoints.empty() && v < w.opacityPoints.back().value)
        f_.fail(f_.at(pi, 0), "control point values must not decrease (" + formatNumber(v) +
                                  " after " + formatNumber(w.opacityPoints.back().value) + ")");
      w.opacityPoints.push_back({v, c.a});
      w.colourPoints.push_back({v, glm::dvec3(c)});
    }
    return w;
  }

  std::vector<double> pair(const Json& j, const std::string& p, const NumberRange& r) const {
    return f_.numbers(j, p, 2, r);
  }

  const Json& required(const Json& j, const std::string& pointer, const char* key,
                       const std::string& shape) const {
    const Json* m = JsonFields::member(j, key);
    if (!m) f_.fail(pointer, "a " + shape + " widget needs '" + key + "'");
    return *m;
  }

  Widget widget(const Json& j, const std::string& pointer) const {
    f_.expectObject(j, pointer);
    const Json* s = JsonFields::member(j, "shape");
    if (!s) f_.fail(pointer, "missing 'shape' (one of " + joinNames(shapeNames()) + ")");
    Widget w;
    const std::string shape = f_.string(*s, f_.at(pointer, "shape"));
    if (!shapeFromName(shape, &w.shape))
      f_.fail(f_.at(pointer, "shape"), "unknown shape '" + shape + "'" +
                                           suggestion(shape, shapeNames()) +
                                           " (known: " + joinNames(shapeNames()) + ")");
    std::vector<std::string> keys = {"shape", "color", "opacity", "label", "enabled", "z", "role"};
    auto need = [&](const char* key) -> const Json& {
      return required(j, pointer, key, shape);
    };
    auto at = [&](const char* key) { return f_.at(pointer, key); };
    switch (w.shape) {
      case WidgetShape::Trapezoid: {
        keys.push_back("values");
        const auto v = f_.numbers(need("values"), at("values"), 4, kValues);
        w.p = {v[0], v[1], v[2], v[3]};
        break;
      }
      case WidgetShape::Gaussian:
        keys.insert(keys.end(), {"centre", "width"});
        w.p[0] = f_.number(need("centre"), at("centre"), kValues);
        w.p[1] = f_.number(need("width"), at("width"), kPositive);
        break;
      case WidgetShape::Ramp:
      case WidgetShape::Box: {
        keys.push_back("values");
        const auto v = pair(need("values"), at("values"), kValues);
        w.p = {v[0], v[1], 0.0, 0.0};
        break;
      }
      case WidgetShape::Points: {
        keys.insert(keys.end(), {"opacity_points", "color_points"});
        readOpacityPoints(need("opacity_points"), at("opacity_points"), &w);
        if (const Json* c = JsonFields::member(j, "color_points"))
          readColourPoints(*c, at("color_points"), &w);
        break;
      }
      case WidgetShape::Ellipse: {
        keys.insert(keys.end(), {"axes", "centre", "radii"});
        const auto c = pair(need("centre"), at("centre"), kValues);
        const auto r = pair(need("radii"), at("radii"), kPositive);
        w.p = {c[0], c[1], r[0], r[1]};
        break;
      }
      case WidgetShape::Rectangle: {
        keys.insert(keys.end(), {"axes", "x", "y"});
        const auto x = pair(need("x"), at("x"), kValues);
        const auto y = pair(need("y"), at("y"), kValues);
        w.p = {x[0], x[1], y[0], y[1]};
        break;
      }
      case WidgetShape::Triangle: {
        keys.insert(keys.end(), {"axes", "apex", "half_width", "y"});
        w.p[0] = f_.number(need("apex"), at("apex"), kValues);
        w.p[1] = f_.number(need("half_width"), at("half_width"), kPositive);
        const auto y = pair(need("y"), at("y"), {0.0, kMaxValue});
        w.p[2] = y[0];
        w.p[3] = y[1];
        break;
      }
    }
    f_.checkKeys(j, pointer, keys);
    if (w.is2D()) {
      const std::string a = f_.string(need("axes"), at("axes"));
      if (!axesFromName(a, &w.axes) || w.axes == WidgetAxes::Value)
        f_.fail(at("axes"), "a 2D widget's axes are 'value-gradient' or 'two-channels', got '" +
                                a + "'");
    }
    if (const Json* c = JsonFields::member(j, "color")) w.colour = f_.vec3(*c, at("color"), kUnit);
    if (const Json* o = JsonFields::member(j, "opacity")) w.opacity = f_.number(*o, at("opacity"), kUnit);
    if (const Json* l = JsonFields::member(j, "label")) w.label = f_.string(*l, at("label"));
    if (const Json* e = JsonFields::member(j, "enabled")) w.enabled = f_.boolean(*e, at("enabled"));
    if (const Json* z = JsonFields::member(j, "z")) w.z = int(f_.integer(*z, at("z"), -1000000, 1000000));
    if (const Json* r = JsonFields::member(j, "role")) {
      const std::string role = f_.string(*r, at("role"));
      if (role == "visual") w.role = WidgetRole::Visual;
      else if (role == "classifier") w.role = WidgetRole::Classifier;
      else f_.fail(at("role"), "unknown role '" + role + "' (known: visual, classifier)");
      if (w.role == WidgetRole::Classifier && w.label.empty())
        f_.fail(pointer, "a classifier widget needs a 'label' (the material it classifies)");
    }
    try {
      w.validate("widget");
    } catch (const Error& e) {
      f_.fail(pointer, std::string(e.what()).substr(std::string("widget: ").size()));
    }
    return w;
  }

  void readOpacityPoints(const Json& j, const std::string& p, Widget* w) const {
    readPointRows(j, p, 2, "[value, opacity]",
                  [&](const Json& row, const std::string& pi, double v) {
                    w->opacityPoints.push_back({v, f_.number(row[1], f_.at(pi, 1), kUnit)});
                  });
  }

  void readColourPoints(const Json& j, const std::string& p, Widget* w) const {
    readPointRows(j, p, 4, "[value, r, g, b]",
                  [&](const Json& row, const std::string& pi, double v) {
                    glm::dvec3 c;
                    for (std::size_t k = 0; k < 3; ++k)
                      c[int(k)] = f_.number(row[k + 1], f_.at(pi, k + 1), kUnit);
                    w->colourPoints.push_back({v, c});
                  });
  }

  // A non-empty array of rows `shape` (`width` numbers, the value first), values not
  // decreasing; `take(row, pointer, value)` reads the rest of each row.
  template <class Take>
  void readPointRows(const Json& j, const std::string& p, std::size_t width, const char* shape,
                     Take take) const {
    if (!j.is_array() || j.empty())
      f_.fail(p, std::string("expected a non-empty array of ") + shape + ", got " +
                     describeJson(j));
    double previous = 0.0;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string pi = f_.at(p, i);
      if (!j[i].is_array() || j[i].size() != width)
        f_.fail(pi, std::string("expected ") + shape + ", got " + describeJson(j[i]));
      const double v = f_.number(j[i][0], f_.at(pi, 0), kValues);
      if (i > 0 && v < previous)
        f_.fail(f_.at(pi, 0), "values must not decrease (" + formatNumber(v) + " after " +
                                  formatNumber(previous) + ")");
      take(j[i], pi, v);
      previous = v;
    }
  }

  const JsonFields& f_;
};

Json widgetJson(const Widget& w) {
  Json j;
  j["shape"] = shapeName(w.shape);
  switch (w.shape) {
    case WidgetShape::Trapezoid: j["values"] = {w.p[0], w.p[1], w.p[2], w.p[3]}; break;
    case WidgetShape::Gaussian:
      j["centre"] = w.p[0];
      j["width"] = w.p[1];
      break;
    case WidgetShape::Ramp:
    case WidgetShape::Box: j["values"] = {w.p[0], w.p[1]}; break;
    case WidgetShape::Points: {
      Json o = Json::array(), c = Json::array();
      for (const auto& q : w.opacityPoints) o.push_back({q.value, q.opacity});
      for (const auto& q : w.colourPoints) c.push_back({q.value, q.rgb.r, q.rgb.g, q.rgb.b});
      j["opacity_points"] = o;
      if (!c.empty()) j["color_points"] = c;
      break;
    }
    case WidgetShape::Ellipse:
      j["centre"] = {w.p[0], w.p[1]};
      j["radii"] = {w.p[2], w.p[3]};
      break;
    case WidgetShape::Rectangle:
      j["x"] = {w.p[0], w.p[1]};
      j["y"] = {w.p[2], w.p[3]};
      break;
    case WidgetShape::Triangle:
      j["apex"] = w.p[0];
      j["half_width"] = w.p[1];
      j["y"] = {w.p[2], w.p[3]};
      break;
  }
  if (w.is2D()) j["axes"] = axesName(w.axes);
  j["color"] = {w.colour.r, w.colour.g, w.colour.b};
  j["opacity"] = w.opacity;
  if (!w.label.empty()) j["label"] = w.label;
  if (!w.enabled) j["enabled"] = false;
  if (w.z != 0) j["z"] = w.z;
  if (w.role == WidgetRole::Classifier) j["role"] = "classifier";
  return j;
}

Json documentJson(const TransferFunction& tf) {
  Json j;
  j["format"] = "easel-transfer-function";
  j["version"] = kTransferFunctionVersion;
  if (!tf.name().empty()) j["name"] = tf.name();
  j["combine"] = combineRuleName(tf.combineRule());
  j["opacity_unit_distance"] = tf.opacityUnitDistance;
  Json ws = Json::array();
  for (const Widget& w : tf.widgets()) ws.push_back(widgetJson(w));
  j["widgets"] = ws;
  if (!tf.conditions.empty()) j["spatial_conditions"] = spatialConditionsJson(tf.conditions);
  return j;
}

bool startsLikeJson(const std::string& text) {
  const auto i = text.find_first_not_of(" \t\r\n");
  return i != std::string::npos && (text[i] == '{' || text[i] == '[');
}
}  // namespace

TransferFunction readTransferFunction(const nlohmann::json& j, const JsonFields& fields,
                                      const std::string& pointer, const std::string& name,
                                      bool requireVersion) {
  return TfReader(fields).read(j, pointer, name, requireVersion);
}

TransferFunction parseTransferFunction(const std::string& text, const std::string& sourceName) {
  const JsonDocument doc = parseJsonDocument(text, sourceName);
  const JsonFields fields(sourceName, doc.locator);
  return readTransferFunction(doc.root, fields, "", "", true);
}

TransferFunction loadTransferFunction(const std::filesystem::path& path) {
  const std::string text =
      readTextFile(path.string(), kMaxTransferFunctionBytes, "transfer-function");
  if (startsLikeJson(text)) {
    if (looksLikeParaViewColorMap(text)) return parseParaViewColorMap(text, path.string());
    return parseTransferFunction(text, path.string());
  }
  return parseSlicerVolumeProperty(text, path.string());
}

TransferFunction transferFunctionFromSpec(const TransferFunctionSpec& spec) {
  if (!spec.file.empty()) {
    try {
      return loadTransferFunction(spec.file);
    } catch (const Error& e) {
      throw Error(spec.where + ": transfer function '" + spec.name + "': " + e.what());
    }
  }
  const Json j = Json::parse(spec.json);
  const JsonFields fields(spec.source, spec.locator, spec.pointer);
  return readTransferFunction(j, fields, "", spec.name, false);
}

void checkTransferFunctions(const Scene& scene) {
  for (const auto& [name, spec] : scene.transferFunctions) (void)transferFunctionFromSpec(spec);
}

std::string transferFunctionToJson(const TransferFunction& tf) {
  return prettyJson(documentJson(tf));
}

TransferFunctionSpec inlineSpec(const TransferFunction& tf) {
  TransferFunctionSpec s;
  s.name = tf.name();
  Json j = documentJson(tf);
  j.erase("format");  // the scene's own version covers inline entries
  j.erase("version");
  s.json = j.dump();
  s.where = "transfer function '" + tf.name() + "' (built in code)";
  s.source = s.where;
  return s;
}

void saveTransferFunction(const TransferFunction& tf, const std::filesystem::path& path) {
  replaceJsonFile(path, "transfer function", [&] { return transferFunctionToJson(tf); });
}

}  // namespace easel
