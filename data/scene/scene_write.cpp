// Scene -> JSON text, and atomic scene files.
#include <atomic>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "data/scene/scene.h"

namespace easel {

namespace {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // keys in the order a reader expects them

Json array(std::initializer_list<double> v) { return Json(std::vector<double>(v)); }
Json vec(const glm::dvec3& v) { return array({v.x, v.y, v.z}); }
Json vec(const glm::dvec4& v) { return array({v.x, v.y, v.z, v.w}); }

Json matrix(const glm::dmat4& m) {
  Json a = Json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.push_back(m[c][r]);  // file: row-major
  return a;
}

bool isIdentity(const glm::dmat4& m) { return m == glm::dmat4(1.0); }

// Paths relative to the scene's folder keep a scene movable together with its data; a path
// that shares nothing with that folder but the file-system root (/usr/share/..., /mnt/...) is
// kept absolute, since climbing to the root would only break when the scene moves.
std::string relativePath(const std::string& file, const fs::path& baseDir, bool absolutize) {
  if (baseDir.empty()) return file;
  fs::path p = fs::path(file);
  fs::path base = baseDir;
  if (absolutize) {
    p = fs::absolute(p);
    base = fs::absolute(base);
  }
  p = p.lexically_normal();
  base = base.lexically_normal();
  if (p.is_absolute() != base.is_absolute()) return file;
  if (p.is_absolute()) {
    const fs::path pr = p.relative_path(), br = base.relative_path();
    if (pr.empty() || br.empty() || *pr.begin() != *br.begin()) return p.string();
  }
  const fs::path rel = p.lexically_relative(base);
  return rel.empty() ? file : rel.string();
}

Json toJson(const Scene& s, const fs::path& baseDir, bool absolutize) {
  Json j;
  j["version"] = s.version;
  if (!s.description.empty()) j["description"] = s.description;
  Json volumes = Json::array();
  for (const VolumeEntry& v : s.volumes) {
    Json e;
    if (!v.phantom.empty()) {
      e["phantom"] = v.phantom;
      const PhantomOptions& o = v.phantomOptions;
      e["dims"] = Json::array({o.dims[0], o.dims[1], o.dims[2]});
      e["spacing"] = vec(o.spacing);
      e["seed"] = o.seed;
      e["noise_hu"] = o.noiseHU;
      if (v.phantom == "torso") e["contrast"] = o.contrast;
      if (v.phantom == "partial-volume") e["psf_sigma"] = o.psfSigma;
    } else {
      e["file"] = relativePath(v.file, baseDir, absolutize);
      if (!v.series.empty()) e["series"] = v.series;
    }
    if (!isIdentity(v.transform)) e["transform"] = matrix(v.transform);
    if (!v.transferFunction.empty()) e["transfer_function"] = v.transferFunction;
    volumes.push_back(e);
  }
  j["volumes"] = volumes;
  if (!s.meshes.empty()) {
    Json meshes = Json::array();
    for (const MeshEntry& m : s.meshes) {
      Json e;
      e["file"] = relativePath(m.file, baseDir, absolutize);
      if (!isIdentity(m.transform)) e["transform"] = matrix(m.transform);
      e["color"] = vec(m.color);
      meshes.push_back(e);
    }
    j["meshes"] = meshes;
  }
  if (!s.transferFunctions.empty()) {
    Json tfs = Json::object();
    for (const auto& [name, tf] : s.transferFunctions) {
      Json e;
      if (!tf.preset.empty()) {
        e["preset"] = tf.preset;
      } else {
        Json points = Json::array();
        for (const ControlPoint& p : tf.points)
          points.push_back(array({p.value, p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a}));
        e["points"] = points;
      }
      e["opacity_unit_distance"] = tf.opacityUnitDistance;
      tfs[name] = e;
    }
    j["transfer_functions"] = tfs;
  }
  if (s.camera) {
    const Camera& c = *s.camera;
    Json e;
    e["eye"] = vec(c.eye);
    e["target"] = vec(c.target);
    e["up"] = vec(c.up);
    if (c.orthographic) {
      e["orthographic"] = true;
      e["ortho_height"] = c.orthoHeight;
    } else {
      e["fov_y"] = c.fovYDegrees;
    }
    j["camera"] = e;
  }
  const RenderSettings& r = s.render;
  Json e;
  e["size"] = Json::array({r.width, r.height});
  e["step"] = r.step;
  e["kernel"] = kernelName(r.kernel);
  e["shading"] = r.shading;
  e["empty_space_skipping"] = r.emptySpaceSkipping;
  e["skip_block"] = r.skipBlock;
  e["opacity_correction"] = opacityCorrectionName(r.opacityCorrection);
  e["background"] = vec(r.background);
  e["early_termination"] = r.earlyTermination;
  j["render"] = e;
  if (!s.output.empty()) j["output"] = s.output;
  return j;
}

bool isScalarArray(const Json& j) {
  for (const auto& e : j)
    if (e.is_structured()) return false;
  return true;
}

// Like dump(2), but an array of scalars stays on one line: a transform reads as 16 numbers,
// not 16 lines. Scalars use nlohmann's dump, whose doubles round-trip exactly.
void print(std::ostringstream& out, const Json& j, int indent) {
  const std::string pad(std::size_t(indent), ' ');
  if (j.is_object() && !j.empty()) {
    out << "{\n";
    bool first = true;
    for (const auto& [key, value] : j.items()) {
      out << (first ? "" : ",\n") << pad << "  " << Json(key).dump() << ": ";
      print(out, value, indent + 2);
      first = false;
    }
    out << "\n" << pad << "}";
  } else if (j.is_array() && !j.empty() && !isScalarArray(j)) {
    out << "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out << (i ? ",\n" : "") << pad << "  ";
      print(out, j[i], indent + 2);
    }
    out << "\n" << pad << "]";
  } else if (j.is_array()) {
    out << "[";
    for (std::size_t i = 0; i < j.size(); ++i) out << (i ? ", " : "") << j[i].dump();
    out << "]";
  } else {
    out << j.dump();
  }
}

std::string text(const Scene& s, const fs::path& baseDir, bool absolutize) {
  std::ostringstream out;
  print(out, toJson(s, baseDir, absolutize), 0);
  out << "\n";
  return out.str();
}

// An existing target may only be replaced if it already is a scene.
void checkReplaceable(const fs::path& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_regular_file(status))
    throw InputError(path.string(), "refusing to overwrite: not a regular file");
  const char* notScene =
      "refusing to overwrite: the file is not an Easel scene (no JSON object with a "
      "\"version\" key)";
  if (fs::file_size(path, ec) > (16u << 20)) throw InputError(path.string(), notScene);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  const nlohmann::json old = nlohmann::json::parse(content.str(), nullptr, false);
  if (old.is_discarded() || !old.is_object() || !old.contains("version"))
    throw InputError(path.string(), notScene);
}
}  // namespace

std::string sceneToJson(const Scene& scene) {
  return text(scene, fs::path(scene.path).parent_path(), false);
}

std::string sceneToJson(const Scene& scene, const std::filesystem::path& baseDir) {
  return text(scene, baseDir, false);
}

void saveScene(const Scene& scene, const std::filesystem::path& path) {
  checkReplaceable(path);
  const std::string content = text(scene, fs::absolute(path).parent_path(), true);
  // Beside the target, so that the rename stays within one file system and is atomic.
  static std::atomic<unsigned> counter{0};
  fs::path temp = path;
  temp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(path.string(), "cannot write scene (temporary file " + temp.string() +
                                          " cannot be created)");
    out << content;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      fs::remove(temp, ignored);
      throw InputError(path.string(), "cannot write scene (write failed; disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw InputError(path.string(), "cannot replace scene file: " + ec.message());
  }
}

}  // namespace easel
