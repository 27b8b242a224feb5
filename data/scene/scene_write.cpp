// Scene -> JSON text, and atomic scene files.
#include <fstream>
#include <sstream>


#include <nlohmann/json.hpp>

#include "data/io/header_text.h"
#include "data/json/json_file_write.h"
#include "data/json/json_print.h"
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

Json vesselShiftJson(const VesselShiftSettings& v, const fs::path& baseDir, bool absolutize) {
  const VesselTuning& t = v.tuning;
  const VesselnessOptions& w = t.weight;
  Json e;
  e["widget"] = v.widget;
  e["strength"] = v.strength;
  e["colour_by_shift"] = v.colourByShift;
  e["colour_range"] = v.colourRange;
  if (!v.field.empty()) e["field"] = relativePath(v.field, baseDir, absolutize);
  e["cache"] = v.cache;
  e["tuning"] = {{"range", Json::array({t.shiftMin, t.shiftMax})},
                 {"step", t.step},
                 {"coarse_step", t.coarseStep},
                 {"max_diameter", t.maxDiameter},
                 {"downsample", t.downsample},
                 {"extend", t.extend},
                 {"smooth", t.smooth},
                 {"weight_quantile", t.weightQuantile},
                 {"vesselness",
                  {{"measure", vesselnessMeasureName(w.measure)},
                   {"polarity", vesselPolarityName(w.polarity)},
                   {"sigma1", w.sigma1},
                   {"scales", w.scales},
                   {"alpha1", w.alpha1},
                   {"alpha2", w.alpha2},
                   {"gamma", w.gamma},
                   {"alpha", w.alpha}}}};
  return e;
}

Json atlasJson(const AtlasRoiSettings& a, const fs::path& baseDir, bool absolutize) {
  Json e;
  e["template"] = relativePath(a.templateFile, baseDir, absolutize);
  Json labels = Json::array();
  for (const AtlasLabelFile& l : a.labels)
    labels.push_back({{"file", relativePath(l.file, baseDir, absolutize)}, {"key", l.key}});
  e["labels"] = labels;
  if (!a.names.empty()) e["names"] = relativePath(a.names, baseDir, absolutize);
  Json regions = Json::array();
  // A label number goes back as a number, as the reader turned it into text.
  for (const std::string& r : a.regions) {
    if (const auto number = io::parseCount(r))
      regions.push_back(*number);
    else
      regions.push_back(r);
  }
  e["regions"] = regions;
  Json reg = {{"method", registrationMethodName(a.method)},
              {"affine", a.affine},
              {"levels", a.levels},
              {"iterations", a.iterations},
              {"cache", a.cache}};
  if (!a.transform.empty()) reg["transform"] = relativePath(a.transform, baseDir, absolutize);
  e["registration"] = reg;
  e["deemphasis"] = {{"margin_mm", a.deEmphasis.margin},
                     {"floor", a.deEmphasis.floor},
                     {"mode", deEmphasisName(a.deEmphasis.mode)}};
  return e;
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
      if (v.phantom == "partial-volume" || v.phantom == "sinus") e["psf_sigma"] = o.psfSigma;
    } else if (!v.channels.empty()) {
      Json channels = Json::array();
      for (const ChannelEntry& c : v.channels) {
        Json ce;
        ce["file"] = relativePath(c.file, baseDir, absolutize);
        if (!c.series.empty()) ce["series"] = c.series;
        if (!c.name.empty()) ce["name"] = c.name;
        channels.push_back(ce);
      }
      e["channels"] = channels;
    } else {
      e["file"] = relativePath(v.file, baseDir, absolutize);
      if (!v.series.empty()) e["series"] = v.series;
      if (v.dualEnergy && v.lowSeries.empty()) e["dual_energy"] = true;
      if (v.dualEnergy && !v.lowSeries.empty())
        e["dual_energy"] = Json{{"low_series", v.lowSeries}, {"high_series", v.highSeries}};
    }
    if (!v.tfChannels.empty()) e["tf_channels"] = v.tfChannels;
    if (!isIdentity(v.transform)) e["transform"] = matrix(v.transform);
    if (!v.transferFunction.empty()) e["transfer_function"] = v.transferFunction;
    if (!v.visible) e["visible"] = false;
    if (v.weight != 1.0) e["weight"] = v.weight;
    if (v.vesselShift.enabled) e["vessel_shift"] = vesselShiftJson(v.vesselShift, baseDir, absolutize);
    if (v.atlas.enabled) e["atlas"] = atlasJson(v.atlas, baseDir, absolutize);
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
      if (!m.visible) e["visible"] = false;
      if (m.tubeRadius != MeshEntry().tubeRadius || m.tubeSides != MeshEntry().tubeSides)
        e["tube"] = {{"radius", m.tubeRadius}, {"sides", m.tubeSides}};
      if (!m.labels.empty()) e["labels"] = m.labels;
      if (m.smoothing > 0) e["smoothing"] = m.smoothing;
      meshes.push_back(e);
    }
    j["meshes"] = meshes;
  }
  if (!s.transferFunctions.empty()) {
    Json tfs = Json::object();
    for (const auto& [name, tf] : s.transferFunctions) {
      Json e = tf.json.empty() ? Json::object() : Json::parse(tf.json);
      if (!tf.file.empty()) e["file"] = relativePath(tf.file, baseDir, absolutize);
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
  if (r.channelLayout != ChannelLayout::Packed) e["channel_layout"] = channelLayoutName(r.channelLayout);
  e["tf_evaluation"] = tfEvaluationName(r.tfEvaluation);
  e["tf_table_size"] = r.tfTableSize;
  e["classification"] = classificationName(r.classification);
  e["preintegration_size"] = r.preIntegrationSize;
  e["reconstruction"] = reconstructionName(r.reconstruction);
  const BoundaryAwareSettings& b = r.boundaryAware;
  e["boundary_aware"] = {{"kernel", wideKernelName(b.wideKernel)},
                         {"sigma", b.sigma},
                         {"footprint", b.footprint},
                         {"solid_support", Json::array({b.solidLow, b.solidHigh})},
                         {"validity", Json::array({b.validityLow, b.validityHigh})}};
  e["background"] = vec(r.background);
  e["early_termination"] = r.earlyTermination;
  if (r.clipping.cropBox)
    e["crop_box"] = {{"min", vec(r.clipping.cropBox->min)}, {"max", vec(r.clipping.cropBox->max)}};
  if (!r.clipping.planes.empty()) {
    Json planes = Json::array();
    for (const ClipPlane& p : r.clipping.planes)
      planes.push_back({{"point", vec(p.point)}, {"normal", vec(p.normal)}});
    e["clip_planes"] = planes;
  }
  j["render"] = e;
  if (!s.output.empty()) j["output"] = s.output;
  return j;
}

std::string text(const Scene& s, const fs::path& baseDir, bool absolutize) {
  return prettyJson(toJson(s, baseDir, absolutize));
}

}  // namespace

std::string sceneToJson(const Scene& scene) {
  return text(scene, fs::path(scene.path).parent_path(), false);
}

std::string sceneToJson(const Scene& scene, const std::filesystem::path& baseDir) {
  return text(scene, baseDir, false);
}

void saveScene(const Scene& scene, const std::filesystem::path& path) {
  replaceJsonFile(path, "scene", [&] { return text(scene, fs::absolute(path).parent_path(), true); });
}

}  // namespace easel
