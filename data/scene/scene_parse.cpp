// Scene JSON -> Scene, with every semantic error naming the JSON pointer and the line.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>

#include "data/phantom/phantom.h"
#include "data/scene/json_locator.h"
#include "data/scene/scene.h"

namespace easel {

namespace {
namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr std::uintmax_t kMaxSceneBytes = 16u << 20;  // scenes are hand-written; this is a typo
constexpr double kMaxCoordinate = 1e7;                // mm; beyond this a number is a mistake
constexpr double kMaxHU = 1e7;
constexpr int kMaxImageSize = 16384;
constexpr int kMaxPhantomDim = 2048;

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// " (did you mean 'x'?)" for a near miss, else "".
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = 3;  // at most two edits: beyond that a guess misleads
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::string format(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// "string \"abc\"", "number 5", "an array of 9", ... for "expected X, got Y".
std::string describe(const Json& j) {
  switch (j.type()) {
    case Json::value_t::string: {
      std::string s = j.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "string \"" + s + "\"";
    }
    case Json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case Json::value_t::null: return "null";
    case Json::value_t::array: return "an array of " + std::to_string(j.size());
    case Json::value_t::object: return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "number " + j.dump();
    default: return j.type_name();
  }
}

struct Range {
  double lo, hi;
  bool loOpen = false, hiOpen = false;
  bool contains(double v) const {
    return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
  }
  std::string text() const {
    return std::string(loOpen ? "(" : "[") + format(lo) + ", " + format(hi) + (hiOpen ? ")" : "]");
  }
};

class Reader {
 public:
  Reader(const std::string& source, const JsonLocator& locator,
         const std::vector<std::string>& presets)
      : source_(source), locator_(locator), presets_(presets) {
    baseDir_ = fs::path(source).parent_path();
  }

  Scene read(const Json& root);

 private:
  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    throw SceneError(source_, locator_.line(pointer), pointer, what);
  }
  std::string where(const std::string& pointer) const {
    return source_ + ":" + std::to_string(locator_.line(pointer)) + " (" +
           (pointer.empty() ? "/" : pointer) + ")";
  }
  static std::string at(const std::string& pointer, const std::string& key) {
    return JsonLocator::child(pointer, key);
  }

  void expectObject(const Json& j, const std::string& pointer) const {
    if (!j.is_object()) fail(pointer, "expected an object, got " + describe(j));
  }
  // Unknown keys are errors: a typo silently ignored is a setting silently not applied.
  void checkKeys(const Json& j, const std::string& pointer,
                 const std::vector<std::string>& allowed) const {
    expectObject(j, pointer);
    for (const auto& [key, value] : j.items())
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(at(pointer, key), "unknown key '" + key + "'" + suggestion(key, allowed) +
                                   " (valid here: " + join(allowed) + ")");
  }
  static const Json* member(const Json& j, const char* key) {
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  }

  double number(const Json& j, const std::string& pointer, const Range& range) const {
    if (!j.is_number()) fail(pointer, "expected a number, got " + describe(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(pointer, "expected a finite number, got " + j.dump());
    if (!range.contains(v)) fail(pointer, "must be in " + range.text() + ", got " + format(v));
    return v;
  }
  long long integer(const Json& j, const std::string& pointer, long long lo, long long hi) const {
    if (!j.is_number()) fail(pointer, "expected an integer, got " + describe(j));
    const double v = j.get<double>();
    if (!j.is_number_integer() && !(std::isfinite(v) && v == std::floor(v)))
      fail(pointer, "expected an integer, got " + j.dump());
    if (v < double(lo) || v > double(hi))
      fail(pointer,
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + j.dump());
    return j.is_number_integer() ? j.get<long long>() : (long long)v;
  }
  std::uint64_t seed(const Json& j, const std::string& pointer) const {
    if (!j.is_number_unsigned())
      fail(pointer, "expected a non-negative integer (up to 2^64 - 1), got " + describe(j));
    return j.get<std::uint64_t>();
  }
  bool boolean(const Json& j, const std::string& pointer) const {
    if (!j.is_boolean()) fail(pointer, "expected true or false, got " + describe(j));
    return j.get<bool>();
  }
  std::string string(const Json& j, const std::string& pointer) const {
    if (!j.is_string()) fail(pointer, "expected a string, got " + describe(j));
    std::string s = j.get<std::string>();
    if (s.empty()) fail(pointer, "must not be empty");
    return s;
  }
  std::vector<double> numbers(const Json& j, const std::string& pointer, std::size_t n,
                              const Range& range) const {
    if (!j.is_array())
      fail(pointer, "expected an array of " + std::to_string(n) + " numbers, got " + describe(j));
    if (j.size() != n)
      fail(pointer, "expected " + std::to_string(n) + " numbers, got " + std::to_string(j.size()));
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i)
      v.push_back(number(j[i], JsonLocator::child(pointer, i), range));
    return v;
  }
  glm::dvec3 vec3(const Json& j, const std::string& pointer) const {
    const auto v = numbers(j, pointer, 3, {-kMaxCoordinate, kMaxCoordinate});
    return {v[0], v[1], v[2]};
  }
  glm::dvec4 rgba(const Json& j, const std::string& pointer) const {
    const auto v = numbers(j, pointer, 4, {0.0, 1.0});
    return {v[0], v[1], v[2], v[3]};
  }
  std::string path(const Json& j, const std::string& pointer) const {
    const fs::path p = string(j, pointer);
    if (p.is_absolute() || baseDir_.empty()) return p.lexically_normal().string();
    return (baseDir_ / p).lexically_normal().string();
  }

  glm::dmat4 transform(const Json& j, const std::string& pointer) const;
  VolumeEntry volume(const Json& j, const std::string& pointer) const;
  MeshEntry mesh(const Json& j, const std::string& pointer) const;
  TransferFunctionSpec transferFunction(const Json& j, const std::string& pointer,
                                        const std::string& name) const;
  Camera camera(const Json& j, const std::string& pointer) const;
  RenderSettings render(const Json& j, const std::string& pointer) const;
  void checkPreset(const std::string& name, const std::string& pointer, const Scene* scene) const;

  std::string source_;
  const JsonLocator& locator_;
  const std::vector<std::string>& presets_;
  fs::path baseDir_;
};

glm::dmat4 Reader::transform(const Json& j, const std::string& pointer) const {
  const auto v = numbers(j, pointer, 16, {-kMaxCoordinate, kMaxCoordinate});
  glm::dmat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = v[std::size_t(r * 4 + c)];  // file: row-major
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    fail(pointer, "must be affine: the last row must be [0, 0, 0, 1], got [" + format(m[0][3]) +
                      ", " + format(m[1][3]) + ", " + format(m[2][3]) + ", " + format(m[3][3]) +
                      "]");
  const double det = glm::determinant(glm::dmat3(m));
  if (!(std::abs(det) > 1e-12)) fail(pointer, "is singular (determinant " + format(det) + ")");
  return m;
}

VolumeEntry Reader::volume(const Json& j, const std::string& pointer) const {
  checkKeys(j, pointer,
            {"file", "phantom", "series", "transform", "transfer_function", "dims", "spacing",
             "seed", "noise_hu", "contrast", "psf_sigma"});
  VolumeEntry v;
  v.where = where(pointer);
  const Json* file = member(j, "file");
  const Json* phantom = member(j, "phantom");
  if (file && phantom) fail(pointer, "has both 'file' and 'phantom'; give one");
  if (!file && !phantom) fail(pointer, "needs 'file' (a volume or DICOM folder) or 'phantom'");
  if (file) {
    v.file = path(*file, at(pointer, "file"));
    for (const char* key : {"dims", "spacing", "seed", "noise_hu", "contrast", "psf_sigma"})
      if (member(j, key))
        fail(at(pointer, key), std::string("'") + key + "' applies only to phantoms");
  } else {
    v.phantom = string(*phantom, at(pointer, "phantom"));
    const auto names = phantomNames();
    if (std::find(names.begin(), names.end(), v.phantom) == names.end())
      fail(at(pointer, "phantom"), "unknown phantom '" + v.phantom + "'" +
                                       suggestion(v.phantom, names) + " (known: " + join(names) +
                                       ")");
    if (member(j, "series")) fail(at(pointer, "series"), "'series' applies only to DICOM files");
    if (member(j, "contrast") && v.phantom != "torso")
      fail(at(pointer, "contrast"), "'contrast' applies only to the torso phantom");
    if (member(j, "psf_sigma") && v.phantom != "partial-volume")
      fail(at(pointer, "psf_sigma"), "'psf_sigma' applies only to the partial-volume phantom");
    PhantomOptions& o = v.phantomOptions;
    if (const Json* d = member(j, "dims")) {
      const std::string p = at(pointer, "dims");
      if (!d->is_array() || d->size() != 3)
        fail(p, "expected 3 integers, got " +
                    (d->is_array() ? std::to_string(d->size()) : describe(*d)));
      for (std::size_t a = 0; a < 3; ++a)
        o.dims[a] = int(integer((*d)[a], JsonLocator::child(p, a), 1, kMaxPhantomDim));
    }
    if (const Json* s = member(j, "spacing")) {
      const auto sp = numbers(*s, at(pointer, "spacing"), 3, {0.0, 100.0, true});
      o.spacing = {sp[0], sp[1], sp[2]};
    }
    if (const Json* s = member(j, "seed")) o.seed = seed(*s, at(pointer, "seed"));
    if (const Json* n = member(j, "noise_hu"))
      o.noiseHU = number(*n, at(pointer, "noise_hu"), {0.0, 1e4});
    if (const Json* c = member(j, "contrast")) o.contrast = boolean(*c, at(pointer, "contrast"));
    if (const Json* s = member(j, "psf_sigma"))
      o.psfSigma = number(*s, at(pointer, "psf_sigma"), {0.0, 100.0});
  }
  if (const Json* s = member(j, "series")) v.series = string(*s, at(pointer, "series"));
  if (const Json* t = member(j, "transform")) v.transform = transform(*t, at(pointer, "transform"));
  if (const Json* t = member(j, "transfer_function")) {
    v.transferFunction = string(*t, at(pointer, "transfer_function"));
    v.transferFunctionWhere = where(at(pointer, "transfer_function"));
  }
  return v;
}

MeshEntry Reader::mesh(const Json& j, const std::string& pointer) const {
  checkKeys(j, pointer, {"file", "transform", "color"});
  MeshEntry m;
  m.where = where(pointer);
  const Json* file = member(j, "file");
  if (!file) fail(pointer, "needs 'file'");
  m.file = path(*file, at(pointer, "file"));
  if (const Json* t = member(j, "transform")) m.transform = transform(*t, at(pointer, "transform"));
  if (const Json* c = member(j, "color")) m.color = rgba(*c, at(pointer, "color"));
  return m;
}

TransferFunctionSpec Reader::transferFunction(const Json& j, const std::string& pointer,
                                              const std::string& name) const {
  checkKeys(j, pointer, {"preset", "points", "opacity_unit_distance"});
  TransferFunctionSpec tf;
  tf.name = name;
  tf.where = where(pointer);
  const Json* preset = member(j, "preset");
  const Json* points = member(j, "points");
  if (preset && points) fail(pointer, "has both 'preset' and 'points'; give one");
  if (!preset && !points) fail(pointer, "needs 'preset' or 'points'");
  if (preset) {
    tf.preset = string(*preset, at(pointer, "preset"));
    checkPreset(tf.preset, at(pointer, "preset"), nullptr);
  } else {
    const std::string p = at(pointer, "points");
    if (!points->is_array() || points->empty())
      fail(p, "expected a non-empty array of [value, r, g, b, a], got " + describe(*points));
    for (std::size_t i = 0; i < points->size(); ++i) {
      const std::string pi = JsonLocator::child(p, i);
      const Json& e = (*points)[i];
      if (!e.is_array() || e.size() != 5)
        fail(pi, "expected [value, r, g, b, a], got " + describe(e));
      ControlPoint cp{number(e[0], JsonLocator::child(pi, 0), {-kMaxHU, kMaxHU}), {}};
      for (int c = 0; c < 4; ++c)
        cp.rgba[c] =
            number(e[std::size_t(c + 1)], JsonLocator::child(pi, std::size_t(c + 1)), {0.0, 1.0});
      if (!tf.points.empty() && cp.value < tf.points.back().value)
        fail(JsonLocator::child(pi, 0), "control point values must not decrease (" +
                                            format(cp.value) + " after " +
                                            format(tf.points.back().value) + ")");
      tf.points.push_back(cp);
    }
  }
  if (const Json* u = member(j, "opacity_unit_distance"))
    tf.opacityUnitDistance = number(*u, at(pointer, "opacity_unit_distance"), {0.0, 1e4, true});
  return tf;
}

Camera Reader::camera(const Json& j, const std::string& pointer) const {
  checkKeys(j, pointer, {"eye", "target", "up", "fov_y", "orthographic", "ortho_height"});
  Camera c;
  if (const Json* v = member(j, "eye")) c.eye = vec3(*v, at(pointer, "eye"));
  if (const Json* v = member(j, "target")) c.target = vec3(*v, at(pointer, "target"));
  if (const Json* v = member(j, "up")) c.up = vec3(*v, at(pointer, "up"));
  if (const Json* v = member(j, "orthographic"))
    c.orthographic = boolean(*v, at(pointer, "orthographic"));
  if (const Json* v = member(j, "fov_y")) {
    if (c.orthographic) fail(at(pointer, "fov_y"), "'fov_y' applies only to perspective cameras");
    c.fovYDegrees = number(*v, at(pointer, "fov_y"), {0.0, 180.0, true, true});
  }
  if (const Json* v = member(j, "ortho_height")) {
    if (!c.orthographic)
      fail(at(pointer, "ortho_height"),
           "'ortho_height' applies only to orthographic cameras (add \"orthographic\": true)");
    c.orthoHeight = number(*v, at(pointer, "ortho_height"), {0.0, kMaxCoordinate, true});
  }
  const glm::dvec3 view = c.target - c.eye;
  if (!(glm::length(view) > 1e-9))
    fail(member(j, "target") ? at(pointer, "target") : pointer, "target coincides with eye");
  const std::string upPointer = member(j, "up") ? at(pointer, "up") : pointer;
  if (!(glm::length(c.up) > 1e-12)) fail(upPointer, "up must not be the zero vector");
  const double sine = glm::length(glm::cross(glm::normalize(view), glm::normalize(c.up)));
  if (sine < 1e-6)
    fail(upPointer, "up is parallel to the view direction (target - eye = [" + format(view.x) +
                        ", " + format(view.y) + ", " + format(view.z) + "])");
  return c;
}

RenderSettings Reader::render(const Json& j, const std::string& pointer) const {
  checkKeys(j, pointer,
            {"size", "step", "kernel", "shading", "empty_space_skipping", "skip_block",
             "opacity_correction", "background", "early_termination"});
  RenderSettings r;
  if (const Json* s = member(j, "size")) {
    const std::string p = at(pointer, "size");
    if (!s->is_array() || s->size() != 2) fail(p, "expected [width, height], got " + describe(*s));
    r.width = int(integer((*s)[0], JsonLocator::child(p, 0), 1, kMaxImageSize));
    r.height = int(integer((*s)[1], JsonLocator::child(p, 1), 1, kMaxImageSize));
  }
  if (const Json* s = member(j, "step"))
    r.step = number(*s, at(pointer, "step"), {0.0, 64.0, true});
  if (const Json* k = member(j, "kernel")) {
    const std::string p = at(pointer, "kernel");
    const std::string name = string(*k, p);
    const auto kernel = kernelFromName(name);
    const std::vector<std::string> names = {"nearest", "trilinear", "tricubic"};
    if (!kernel)
      fail(p, "unknown kernel '" + name + "'" + suggestion(name, names) +
                  " (known: " + join(names) + ")");
    r.kernel = *kernel;
  }
  if (const Json* s = member(j, "shading")) r.shading = boolean(*s, at(pointer, "shading"));
  if (const Json* s = member(j, "empty_space_skipping"))
    r.emptySpaceSkipping = boolean(*s, at(pointer, "empty_space_skipping"));
  if (const Json* s = member(j, "skip_block"))
    r.skipBlock = int(integer(*s, at(pointer, "skip_block"), 1, 256));
  if (const Json* c = member(j, "opacity_correction")) {
    const std::string p = at(pointer, "opacity_correction");
    const std::string name = string(*c, p);
    const auto mode = opacityCorrectionFromName(name);
    const std::vector<std::string> names = {"table", "per-sample"};
    if (!mode)
      fail(p, "unknown opacity correction '" + name + "'" + suggestion(name, names) +
                  " (known: " + join(names) + ")");
    r.opacityCorrection = *mode;
  }
  if (const Json* s = member(j, "background")) r.background = rgba(*s, at(pointer, "background"));
  if (const Json* s = member(j, "early_termination"))
    r.earlyTermination = number(*s, at(pointer, "early_termination"), {0.0, 1.0, true});
  return r;
}

// With `scene`, a name the scene defines is fine too (volume references).
void Reader::checkPreset(const std::string& name, const std::string& pointer,
                         const Scene* scene) const {
  if (scene && scene->transferFunctions.count(name)) return;
  if (presets_.empty()) return;  // not checkable here: see parseScene's contract
  if (std::find(presets_.begin(), presets_.end(), name) != presets_.end()) return;
  std::vector<std::string> candidates = presets_;
  std::string defined;
  if (scene) {
    for (const auto& [n, tf] : scene->transferFunctions) {
      candidates.push_back(n);
      defined += (defined.empty() ? "" : ", ") + n;
    }
  }
  fail(pointer, "unknown transfer function '" + name + "'" + suggestion(name, candidates) + " (" +
                    (scene ? "scene defines: " + (defined.empty() ? "none" : defined) + "; " : "") +
                    "presets: " + join(presets_) + ")");
}

Scene Reader::read(const Json& root) {
  expectObject(root, "");
  // The version decides what the other keys mean, so it is checked before them.
  const Json* version = member(root, "version");
  if (!version)
    fail("", "missing required key 'version' (this Easel reads version " +
                 std::to_string(Scene::kVersion) + ")");
  if (!version->is_number_integer())
    fail("/version", "expected an integer, got " + describe(*version));
  const long long ver = version->get<long long>();
  if (ver > Scene::kVersion)
    fail("/version", "scene format version " + std::to_string(ver) +
                         " is newer than this Easel reads (" + std::to_string(Scene::kVersion) +
                         "); update Easel");
  if (ver < 1) fail("/version", "scene format versions start at 1, got " + std::to_string(ver));

  checkKeys(root, "",
            {"version", "description", "volumes", "meshes", "transfer_functions", "camera",
             "render", "output"});
  Scene scene;
  scene.version = int(ver);
  scene.path = source_;
  if (const Json* d = member(root, "description")) {
    if (!d->is_string()) fail("/description", "expected a string, got " + describe(*d));
    scene.description = d->get<std::string>();
  }
  if (const Json* tfs = member(root, "transfer_functions")) {
    expectObject(*tfs, "/transfer_functions");
    for (const auto& [name, spec] : tfs->items()) {
      const std::string p = at("/transfer_functions", name);
      if (name.empty()) fail(p, "transfer function names must not be empty");
      scene.transferFunctions[name] = transferFunction(spec, p, name);
    }
  }
  if (const Json* vols = member(root, "volumes")) {
    if (!vols->is_array()) fail("/volumes", "expected an array, got " + describe(*vols));
    for (std::size_t i = 0; i < vols->size(); ++i) {
      const std::string p = JsonLocator::child("/volumes", i);
      scene.volumes.push_back(volume((*vols)[i], p));
      if (!scene.volumes.back().transferFunction.empty())
        checkPreset(scene.volumes.back().transferFunction, at(p, "transfer_function"), &scene);
    }
  }
  if (const Json* meshes = member(root, "meshes")) {
    if (!meshes->is_array()) fail("/meshes", "expected an array, got " + describe(*meshes));
    for (std::size_t i = 0; i < meshes->size(); ++i)
      scene.meshes.push_back(mesh((*meshes)[i], JsonLocator::child("/meshes", i)));
  }
  if (const Json* c = member(root, "camera")) {
    scene.camera = camera(*c, "/camera");
    scene.cameraWhere = where("/camera");
  }
  if (const Json* r = member(root, "render")) {
    scene.render = render(*r, "/render");
    scene.renderWhere = where("/render");
  }
  if (const Json* o = member(root, "output")) scene.output = string(*o, "/output");
  return scene;
}

// nlohmann reports the byte of a syntax error; editors want line:column.
std::pair<int, int> lineColumn(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  int line = 1;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < end; ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return {line, int(end - lineStart + 1)};
}

// Line of the first occurrence of `token` outside strings (for errors nlohmann gives no
// position for, such as a number too large for a double).
int lineOfToken(const std::string& text, const std::string& token) {
  int line = 1;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (text.compare(i, token.size(), token) == 0) {
      return line;
    }
  }
  return 1;
}

// What follows "[json.exception.parse_error.101] parse error at line 3, column 5: ".
std::string syntaxDetail(const std::string& what) {
  const std::size_t column = what.find("column ");
  const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}
}  // namespace

Scene parseScene(const std::string& text, const std::string& sourceName,
                 const std::vector<std::string>& presetNames) {
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    const auto [line, column] = lineColumn(text, e.byte);
    throw SceneError(sourceName, line, "", "invalid JSON: " + syntaxDetail(e.what()), column);
  } catch (const Json::out_of_range& e) {
    // "number overflow parsing '1e400'": find the literal to name a line.
    const std::string what = e.what();
    const std::size_t q = what.find('\'');
    const std::string token =
        q == std::string::npos ? std::string() : what.substr(q + 1, what.rfind('\'') - q - 1);
    throw SceneError(sourceName, token.empty() ? 1 : lineOfToken(text, token), "",
                     "number " + token + " is out of range for a double");
  }
  const JsonLocator locator(text);
  if (locator.tooDeepLine() != 0)
    throw SceneError(sourceName, locator.tooDeepLine(), "",
                     "JSON nests deeper than " + std::to_string(JsonLocator::kMaxDepth) +
                         " levels; no scene needs that");
  if (!locator.duplicateKeys().empty()) {
    const auto& d = locator.duplicateKeys().front();
    throw SceneError(sourceName, d.line, d.pointer,
                     "duplicate key (an earlier value would be silently dropped)");
  }
  return Reader(sourceName, locator, presetNames).read(root);
}

Scene loadScene(const std::filesystem::path& path, const std::vector<std::string>& presetNames) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError(path.string(), "is a directory, not a scene file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(path.string(), "cannot read scene file: " + ec.message());
  if (size > kMaxSceneBytes)
    throw InputError(path.string(), "is " + std::to_string(size) +
                                        " bytes; a scene file is small JSON (limit 16 MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open scene file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "read error");
  return parseScene(text.str(), path.string(), presetNames);
}

}  // namespace easel
