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
#include "data/json/json_document.h"
#include "data/json/json_fields.h"
#include "data/scene/scene.h"

namespace easel {

namespace {
namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr std::uintmax_t kMaxSceneBytes = 16u << 20;  // scenes are hand-written; this is a typo
constexpr double kMaxCoordinate = 1e7;                // mm; beyond this a number is a mistake
constexpr int kMaxImageSize = 16384;
constexpr int kMaxPhantomDim = 2048;

class Reader : private JsonFields {
 public:
  Reader(const std::string& source, std::shared_ptr<const JsonLocator> locator,
         const std::vector<std::string>& presets)
      : JsonFields(source, std::move(locator)), presets_(presets) {
    baseDir_ = fs::path(source).parent_path();
  }

  Scene read(const Json& root);

 private:
  std::uint64_t seed(const Json& j, const std::string& pointer) const {
    if (!j.is_number_unsigned())
      fail(pointer, "expected a non-negative integer (up to 2^64 - 1), got " + describeJson(j));
    return j.get<std::uint64_t>();
  }
  glm::dvec3 vec3(const Json& j, const std::string& pointer) const {
    const auto v = numbers(j, pointer, 3, {-kMaxCoordinate, kMaxCoordinate});
    return {v[0], v[1], v[2]};
  }
  glm::dvec4 rgba(const Json& j, const std::string& pointer) const {
    const auto v = numbers(j, pointer, 4, {0.0, 1.0});
    return {v[0], v[1], v[2], v[3]};
  }
  // One of a fixed set of names, e.g. the kernel; `what` words the error.
  template <class FromName>
  auto named(const Json& j, const std::string& pointer, const std::string& what,
             FromName fromName, const std::vector<std::string>& names) const {
    const std::string name = string(j, pointer);
    const auto v = fromName(name);
    if (!v)
      fail(pointer, "unknown " + what + " '" + name + "'" + suggestion(name, names) +
                        " (known: " + joinNames(names) + ")");
    return *v;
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
  BoundaryAwareSettings boundaryAware(const Json& j, const std::string& pointer) const;
  CropBox cropBox(const Json& j, const std::string& pointer) const;
  std::vector<ClipPlane> clipPlanes(const Json& j, const std::string& pointer) const;
  VesselShiftSettings vesselShift(const Json& j, const std::string& pointer) const;
  AtlasRoiSettings atlas(const Json& j, const std::string& pointer) const;
  VesselTuning vesselTuning(const Json& j, const std::string& pointer) const;
  VesselnessOptions vesselness(const Json& j, const std::string& pointer) const;
  void checkPreset(const std::string& name, const std::string& pointer, const Scene* scene) const;

  const std::vector<std::string>& presets_;
  fs::path baseDir_;
};

glm::dmat4 Reader::transform(const Json& j, const std::string& pointer) const {
  const auto v = numbers(j, pointer, 16, {-kMaxCoordinate, kMaxCoordinate});
  glm::dmat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = v[std::size_t(r * 4 + c)];  // file: row-major
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    fail(pointer, "must be affine: the last row must be [0, 0, 0, 1], got [" + formatNumber(m[0][3]) +
                      ", " + formatNumber(m[1][3]) + ", " + formatNumber(m[2][3]) + ", " + formatNumber(m[3][3]) +
                      "]");
  const double det = glm::determinant(glm::dmat3(m));
  if (!(std::abs(det) > 1e-12)) fail(pointer, "is singular (determinant " + formatNumber(det) + ")");
  return m;
}

VolumeEntry Reader::volume(const Json& j, const std::string& pointer) const {
  checkKeys(j, pointer,
            {"file", "phantom", "series", "transform", "transfer_function", "visible", "weight",
             "dims", "spacing", "seed", "noise_hu", "contrast", "psf_sigma", "vessel_shift",
             "channels", "dual_energy", "tf_channels", "atlas"});
  VolumeEntry v;
  v.where = where(pointer);
  const Json* file = member(j, "file");
  const Json* phantom = member(j, "phantom");
  const Json* channels = member(j, "channels");
  if (int(file != nullptr) + int(phantom != nullptr) + int(channels != nullptr) > 1)
    fail(pointer, "gives more than one of 'file', 'phantom' and 'channels'; give one");
  if (!file && !phantom && !channels)
    fail(pointer, "needs 'file' (a volume or DICOM folder), 'phantom' or 'channels'");
  if (const Json* t = member(j, "tf_channels")) {
    const std::string p = at(pointer, "tf_channels");
    if (!t->is_array() || t->empty() || t->size() > 2)
      fail(p, "expected 1 or 2 channel names or indices, got " + describeJson(*t));
    for (std::size_t i = 0; i < t->size(); ++i) {
      const Json& c = (*t)[i];
      if (c.is_number_unsigned())
        v.tfChannels.push_back(std::to_string(c.get<std::uint64_t>()));
      else
        v.tfChannels.push_back(string(c, JsonLocator::child(p, i)));
    }
    v.tfChannelsWhere = where(p);
  }
  if (const Json* d = member(j, "dual_energy")) {
    const std::string p = at(pointer, "dual_energy");
    if (!file) fail(p, "'dual_energy' needs 'file': the DICOM folder holding the pair");
    if (d->is_boolean()) {
      v.dualEnergy = d->get<bool>();
    } else {
      checkKeys(*d, p, {"low_series", "high_series"});
      const Json* lo = member(*d, "low_series");
      const Json* hi = member(*d, "high_series");
      if (!lo || !hi) fail(p, "needs both 'low_series' and 'high_series' (SeriesInstanceUIDs)");
      v.dualEnergy = true;
      v.lowSeries = string(*lo, at(p, "low_series"));
      v.highSeries = string(*hi, at(p, "high_series"));
    }
    if (v.dualEnergy && member(j, "series"))
      fail(at(pointer, "series"), "a dual-energy pair names its series in 'dual_energy'");
  }
  if (channels) {
    const std::string p = at(pointer, "channels");
    if (!channels->is_array() || channels->empty() || channels->size() > 4)
      fail(p, "expected 1 to 4 channels, got " + describeJson(*channels));
    for (std::size_t i = 0; i < channels->size(); ++i) {
      const Json& c = (*channels)[i];
      const std::string cp = JsonLocator::child(p, i);
      checkKeys(c, cp, {"file", "series", "name"});
      ChannelEntry e;
      e.where = where(cp);
      const Json* f = member(c, "file");
      if (!f) fail(cp, "needs 'file' (a volume or DICOM folder)");
      e.file = path(*f, at(cp, "file"));
      if (const Json* s = member(c, "series")) e.series = string(*s, at(cp, "series"));
      if (const Json* n = member(c, "name")) e.name = string(*n, at(cp, "name"));
      for (const ChannelEntry& other : v.channels)
        if (!e.name.empty() && other.name == e.name)
          fail(at(cp, "name"), "channel name '" + e.name + "' is used twice");
      v.channels.push_back(std::move(e));
    }
    for (const char* key : {"dims", "spacing", "seed", "noise_hu", "contrast", "psf_sigma",
                            "series"})
      if (member(j, key))
        fail(at(pointer, key), std::string("'") + key +
                                   "' does not apply to 'channels' (a channel names its series)");
  } else if (file) {
    v.file = path(*file, at(pointer, "file"));
    for (const char* key : {"dims", "spacing", "seed", "noise_hu", "contrast", "psf_sigma"})
      if (member(j, key))
        fail(at(pointer, key), std::string("'") + key + "' applies only to phantoms");
  } else {
    v.phantom = string(*phantom, at(pointer, "phantom"));
    const auto names = phantomNames();
    if (std::find(names.begin(), names.end(), v.phantom) == names.end())
      fail(at(pointer, "phantom"), "unknown phantom '" + v.phantom + "'" +
                                       suggestion(v.phantom, names) + " (known: " + joinNames(names) +
                                       ")");
    if (member(j, "series")) fail(at(pointer, "series"), "'series' applies only to DICOM files");
    if (member(j, "contrast") && v.phantom != "torso")
      fail(at(pointer, "contrast"), "'contrast' applies only to the torso phantom");
    if (member(j, "psf_sigma") && v.phantom != "partial-volume" && v.phantom != "sinus")
      fail(at(pointer, "psf_sigma"),
           "'psf_sigma' applies only to the partial-volume and sinus phantoms");
    PhantomOptions& o = v.phantomOptions;
    if (const Json* d = member(j, "dims")) {
      const std::string p = at(pointer, "dims");
      if (!d->is_array() || d->size() != 3)
        fail(p, "expected 3 integers, got " +
                    (d->is_array() ? std::to_string(d->size()) : describeJson(*d)));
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
  if (const Json* b = member(j, "visible")) v.visible = boolean(*b, at(pointer, "visible"));
  if (const Json* w = member(j, "weight")) v.weight = number(*w, at(pointer, "weight"), {0.0, 1.0});
  if (const Json* s = member(j, "vessel_shift"))
    v.vesselShift = vesselShift(*s, at(pointer, "vessel_shift"));
  if (const Json* a = member(j, "atlas")) v.atlas = atlas(*a, at(pointer, "atlas"));
  if (const Json* t = member(j, "transfer_function")) {
    v.transferFunction = string(*t, at(pointer, "transfer_function"));
    v.transferFunctionWhere = where(at(pointer, "transfer_function"));
  }
  return v;
}

MeshEntry Reader::mesh(const Json& j, const std::string& pointer) const {
  checkKeys(j, pointer, {"file", "transform", "color", "visible", "tube", "labels", "smoothing"});
  MeshEntry m;
  m.where = where(pointer);
  const Json* file = member(j, "file");
  if (!file) fail(pointer, "needs 'file'");
  m.file = path(*file, at(pointer, "file"));
  if (const Json* t = member(j, "transform")) m.transform = transform(*t, at(pointer, "transform"));
  if (const Json* c = member(j, "color")) m.color = rgba(*c, at(pointer, "color"));
  if (const Json* b = member(j, "visible")) m.visible = boolean(*b, at(pointer, "visible"));
  if (const Json* t = member(j, "tube")) {
    const std::string p = at(pointer, "tube");
    checkKeys(*t, p, {"radius", "sides"});
    if (const Json* r = member(*t, "radius")) m.tubeRadius = number(*r, at(p, "radius"), {1e-3, 100.0});
    if (const Json* n = member(*t, "sides")) m.tubeSides = int(integer(*n, at(p, "sides"), 3, 256));
  }
  if (const Json* l = member(j, "labels")) {
    const std::string p = at(pointer, "labels");
    if (!l->is_array() || l->empty())
      fail(p, "expected a list of label values (whole numbers), got " + describeJson(*l));
    for (std::size_t i = 0; i < l->size(); ++i)
      m.labels.push_back(int(integer((*l)[i], JsonLocator::child(p, i), -2147483647LL, 2147483647LL)));
  }
  if (const Json* n = member(j, "smoothing")) {
    if (m.labels.empty())
      fail(at(pointer, "smoothing"), "smooths label surfaces: give 'labels' too");
    m.smoothing = int(integer(*n, at(pointer, "smoothing"), 0, 1000));
  }
  return m;
}

TransferFunctionSpec Reader::transferFunction(const Json& j, const std::string& pointer,
                                              const std::string& name) const {
  expectObject(j, pointer);
  TransferFunctionSpec tf;
  tf.name = name;
  tf.where = where(pointer);
  tf.source = source();
  tf.pointer = pointer;
  tf.locator = locator();
  tf.json = j.dump();
  // The document itself is checked by easel_tf; what is scene business is checked here: a file
  // reference resolves against the scene's folder, and a preset must exist.
  if (const Json* f = member(j, "file")) {
    if (j.size() != 1) fail(pointer, "a 'file' entry names a transfer-function file and nothing else");
    tf.file = path(*f, at(pointer, "file"));
  }
  if (const Json* preset = member(j, "preset")) {
    tf.preset = string(*preset, at(pointer, "preset"));
    checkPreset(tf.preset, at(pointer, "preset"), nullptr);
  }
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
    fail(upPointer, "up is parallel to the view direction (target - eye = [" + formatNumber(view.x) +
                        ", " + formatNumber(view.y) + ", " + formatNumber(view.z) + "])");
  return c;
}

RenderSettings Reader::render(const Json& j, const std::string& pointer) const {
  checkKeys(j, pointer,
            {"size", "step", "kernel", "shading", "empty_space_skipping", "skip_block",
             "opacity_correction", "tf_evaluation", "tf_table_size", "classification",
             "preintegration_size", "reconstruction", "boundary_aware", "background",
             "early_termination", "channel_layout", "crop_box", "clip_planes"});
  RenderSettings r;
  if (const Json* s = member(j, "size")) {
    const std::string p = at(pointer, "size");
    if (!s->is_array() || s->size() != 2) fail(p, "expected [width, height], got " + describeJson(*s));
    r.width = int(integer((*s)[0], JsonLocator::child(p, 0), 1, kMaxImageSize));
    r.height = int(integer((*s)[1], JsonLocator::child(p, 1), 1, kMaxImageSize));
  }
  if (const Json* s = member(j, "step"))
    r.step = number(*s, at(pointer, "step"), {0.0, 64.0, true});
  if (const Json* k = member(j, "kernel"))
    r.kernel = named(*k, at(pointer, "kernel"), "kernel", kernelFromName,
                     {"nearest", "trilinear", "tricubic"});
  if (const Json* s = member(j, "shading")) r.shading = boolean(*s, at(pointer, "shading"));
  if (const Json* s = member(j, "empty_space_skipping"))
    r.emptySpaceSkipping = boolean(*s, at(pointer, "empty_space_skipping"));
  if (const Json* s = member(j, "skip_block"))
    r.skipBlock = int(integer(*s, at(pointer, "skip_block"), 1, 256));
  if (const Json* c = member(j, "opacity_correction"))
    r.opacityCorrection = named(*c, at(pointer, "opacity_correction"), "opacity correction",
                                opacityCorrectionFromName, {"table", "per-sample"});
  if (const Json* c = member(j, "channel_layout"))
    r.channelLayout = named(*c, at(pointer, "channel_layout"), "channel layout",
                            channelLayoutFromName, {"packed", "separate"});
  if (const Json* c = member(j, "tf_evaluation"))
    r.tfEvaluation = named(*c, at(pointer, "tf_evaluation"), "transfer-function evaluation",
                           tfEvaluationFromName, {"table", "analytic"});
  if (const Json* c = member(j, "tf_table_size"))
    r.tfTableSize = int(integer(*c, at(pointer, "tf_table_size"), 2, 65536));
  if (const Json* c = member(j, "classification"))
    r.classification = named(*c, at(pointer, "classification"), "classification",
                             classificationFromName, {"post", "pre", "pre-integrated"});
  if (const Json* c = member(j, "preintegration_size"))
    r.preIntegrationSize = int(integer(*c, at(pointer, "preintegration_size"), 2, 4096));
  if (const Json* c = member(j, "reconstruction"))
    r.reconstruction = named(*c, at(pointer, "reconstruction"), "reconstruction",
                             reconstructionFromName, {"standard", "boundary-aware"});
  if (const Json* b = member(j, "boundary_aware"))
    r.boundaryAware = boundaryAware(*b, at(pointer, "boundary_aware"));
  if (const Json* s = member(j, "background")) r.background = rgba(*s, at(pointer, "background"));
  if (const Json* s = member(j, "early_termination"))
    r.earlyTermination = number(*s, at(pointer, "early_termination"), {0.0, 1.0, true});
  if (const Json* c = member(j, "crop_box")) r.clipping.cropBox = cropBox(*c, at(pointer, "crop_box"));
  if (const Json* c = member(j, "clip_planes"))
    r.clipping.planes = clipPlanes(*c, at(pointer, "clip_planes"));
  return r;
}

CropBox Reader::cropBox(const Json& j, const std::string& pointer) const {
  expectObject(j, pointer);
  checkKeys(j, pointer, {"min", "max"});
  const Json* lo = member(j, "min");
  const Json* hi = member(j, "max");
  if (!lo || !hi) fail(pointer, "needs 'min' and 'max': opposite corners [x, y, z] in world mm");
  CropBox b{vec3(*lo, at(pointer, "min")), vec3(*hi, at(pointer, "max"))};
  if (const std::string p = cropBoxProblem(b); !p.empty()) fail(pointer, p);
  return b;
}

std::vector<ClipPlane> Reader::clipPlanes(const Json& j, const std::string& pointer) const {
  if (!j.is_array()) fail(pointer, "expected an array of {\"point\", \"normal\"}, got " + describeJson(j));
  if (const std::string p = clipPlaneCountProblem(j.size()); !p.empty()) fail(pointer, p);
  std::vector<ClipPlane> planes;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = JsonLocator::child(pointer, i);
    expectObject(j[i], p);
    checkKeys(j[i], p, {"point", "normal"});
    const Json* point = member(j[i], "point");
    const Json* normal = member(j[i], "normal");
    if (!point || !normal)
      fail(p, "needs 'point' and 'normal' (world mm; the normal points to the part that is kept)");
    ClipPlane c{vec3(*point, at(p, "point")), vec3(*normal, at(p, "normal"))};
    // The numbers are finite (vec3 checked them): what is left to be wrong is the normal.
    if (const std::string why = clipPlaneProblem(c); !why.empty()) fail(at(p, "normal"), why);
    planes.push_back(c);
  }
  return planes;
}

BoundaryAwareSettings Reader::boundaryAware(const Json& j, const std::string& pointer) const {
  expectObject(j, pointer);
  checkKeys(j, pointer, {"kernel", "sigma", "footprint", "solid_support", "validity"});
  BoundaryAwareSettings b;
  if (const Json* k = member(j, "kernel"))
    b.wideKernel = named(*k, at(pointer, "kernel"), "wide kernel", wideKernelFromName,
                         {"gaussian", "tent"});
  if (const Json* s = member(j, "sigma"))
    b.sigma = number(*s, at(pointer, "sigma"), {0.0, 4.0, true});
  if (const Json* s = member(j, "footprint")) {
    b.footprint = int(integer(*s, at(pointer, "footprint"), 3, 4));
  }
  if (const Json* s = member(j, "solid_support")) {
    const auto v = numbers(*s, at(pointer, "solid_support"), 2, {0.0, 1.0});
    b.solidLow = v[0], b.solidHigh = v[1];
  }
  if (const Json* s = member(j, "validity")) {
    const auto v = numbers(*s, at(pointer, "validity"), 2, {kMinValidityLow, 1.0});
    b.validityLow = v[0], b.validityHigh = v[1];
  }
  if (const std::string p = b.problem(); !p.empty()) fail(pointer, p);
  return b;
}

VesselShiftSettings Reader::vesselShift(const Json& j, const std::string& pointer) const {
  expectObject(j, pointer);
  checkKeys(j, pointer,
            {"widget", "strength", "colour_by_shift", "colour_range", "field", "cache", "tuning"});
  VesselShiftSettings v;
  v.enabled = true;
  const Json* w = member(j, "widget");
  if (!w) fail(pointer, "needs 'widget': the label of the vessel widget to shift");
  v.widget = string(*w, at(pointer, "widget"));
  if (const Json* s = member(j, "strength"))
    v.strength = number(*s, at(pointer, "strength"), {0.0, 1.0});
  if (const Json* c = member(j, "colour_by_shift"))
    v.colourByShift = boolean(*c, at(pointer, "colour_by_shift"));
  if (const Json* c = member(j, "colour_range"))
    v.colourRange = number(*c, at(pointer, "colour_range"), {0.0, 1e5, true});
  if (const Json* f = member(j, "field")) v.field = path(*f, at(pointer, "field"));
  if (const Json* c = member(j, "cache")) v.cache = boolean(*c, at(pointer, "cache"));
  if (const Json* t = member(j, "tuning")) v.tuning = vesselTuning(*t, at(pointer, "tuning"));
  if (const std::string p = v.problem(); !p.empty()) fail(pointer, p);
  return v;
}

AtlasRoiSettings Reader::atlas(const Json& j, const std::string& pointer) const {
  expectObject(j, pointer);
  checkKeys(j, pointer, {"template", "labels", "names", "regions", "registration", "deemphasis"});
  AtlasRoiSettings a;
  a.enabled = true;
  const Json* t = member(j, "template");
  if (!t) fail(pointer, "needs 'template': the atlas image registered to the volume");
  a.templateFile = path(*t, at(pointer, "template"));
  const std::string lp = at(pointer, "labels");
  const Json* labels = member(j, "labels");
  if (!labels) fail(pointer, "needs 'labels': the atlas label volume(s) on the template's grid");
  if (labels->is_string()) {
    a.labels.push_back({path(*labels, lp), fs::path(labels->get<std::string>()).stem().stem().string()});
  } else {
    if (!labels->is_array() || labels->empty())
      fail(lp, "expected a file or a list of files / {\"file\", \"key\"}, got " + describeJson(*labels));
    for (std::size_t i = 0; i < labels->size(); ++i) {
      const Json& l = (*labels)[i];
      const std::string ip = JsonLocator::child(lp, i);
      AtlasLabelFile f;
      if (l.is_string()) {
        f.file = path(l, ip);
      } else {
        expectObject(l, ip);
        checkKeys(l, ip, {"file", "key"});
        const Json* file = member(l, "file");
        if (!file) fail(ip, "needs 'file'");
        f.file = path(*file, at(ip, "file"));
        if (const Json* k = member(l, "key")) f.key = string(*k, at(ip, "key"));
      }
      if (f.key.empty()) f.key = fs::path(f.file).stem().stem().string();
      a.labels.push_back(f);
    }
  }
  if (const Json* n = member(j, "names")) a.names = path(*n, at(pointer, "names"));
  const std::string rp = at(pointer, "regions");
  const Json* regions = member(j, "regions");
  if (!regions) fail(pointer, "needs 'regions': the label names or numbers of interest");
  if (!regions->is_array() || regions->empty())
    fail(rp, "expected a list of label names or numbers, got " + describeJson(*regions));
  for (std::size_t i = 0; i < regions->size(); ++i) {
    const Json& r = (*regions)[i];
    if (r.is_number_unsigned())
      a.regions.push_back(std::to_string(r.get<std::uint64_t>()));
    else
      a.regions.push_back(string(r, JsonLocator::child(rp, i)));
  }
  if (const Json* r = member(j, "registration")) {
    const std::string p = at(pointer, "registration");
    expectObject(*r, p);
    checkKeys(*r, p, {"method", "affine", "levels", "iterations", "transform", "cache"});
    if (const Json* m = member(*r, "method"))
      a.method = named(*m, at(p, "method"), "registration method", registrationMethodFromName,
                       {"demons", "morphons"});
    if (const Json* b = member(*r, "affine")) a.affine = boolean(*b, at(p, "affine"));
    if (const Json* l = member(*r, "levels")) a.levels = int(integer(*l, at(p, "levels"), 0, 12));
    if (const Json* n = member(*r, "iterations"))
      a.iterations = int(integer(*n, at(p, "iterations"), 0, 10000));
    if (const Json* f = member(*r, "transform")) a.transform = path(*f, at(p, "transform"));
    if (const Json* c = member(*r, "cache")) a.cache = boolean(*c, at(p, "cache"));
  }
  if (const Json* d = member(j, "deemphasis")) {
    const std::string p = at(pointer, "deemphasis");
    expectObject(*d, p);
    checkKeys(*d, p, {"margin_mm", "floor", "mode"});
    if (const Json* m = member(*d, "margin_mm"))
      a.deEmphasis.margin = number(*m, at(p, "margin_mm"), {0.0, 1000.0});
    if (const Json* f = member(*d, "floor")) a.deEmphasis.floor = number(*f, at(p, "floor"), {0.0, 1.0});
    if (const Json* m = member(*d, "mode")) {
      const std::string mp = at(p, "mode");
      const std::string name = string(*m, mp);
      if (!deEmphasisFromName(name, &a.deEmphasis.mode))
        fail(mp, "unknown de-emphasis mode '" + name + "'" +
                     suggestion(name, {"opacity", "saturation", "both"}) +
                     " (known: opacity, saturation, both)");
    }
  }
  if (const std::string p = a.problem(); !p.empty()) fail(pointer, p);
  return a;
}

VesselTuning Reader::vesselTuning(const Json& j, const std::string& pointer) const {
  expectObject(j, pointer);
  checkKeys(j, pointer, {"range", "step", "coarse_step", "max_diameter", "downsample", "extend",
                         "smooth", "weight_quantile", "vesselness"});
  VesselTuning t;
  if (const Json* r = member(j, "range")) {
    const auto v = numbers(*r, at(pointer, "range"), 2, {-1e5, 1e5});
    t.shiftMin = v[0], t.shiftMax = v[1];
  }
  if (const Json* s = member(j, "step")) t.step = number(*s, at(pointer, "step"), {0.0, 1e5, true});
  if (const Json* s = member(j, "coarse_step"))
    t.coarseStep = number(*s, at(pointer, "coarse_step"), {0.0, 1e5});
  if (const Json* s = member(j, "max_diameter"))
    t.maxDiameter = number(*s, at(pointer, "max_diameter"), {0.0, 200.0, true});
  if (const Json* s = member(j, "downsample"))
    t.downsample = int(integer(*s, at(pointer, "downsample"), 1, 8));
  if (const Json* s = member(j, "extend")) t.extend = number(*s, at(pointer, "extend"), {0.0, 100.0});
  if (const Json* s = member(j, "smooth")) t.smooth = number(*s, at(pointer, "smooth"), {0.0, 100.0});
  if (const Json* s = member(j, "weight_quantile"))
    t.weightQuantile = number(*s, at(pointer, "weight_quantile"), {0.0, 1.0, true});
  if (const Json* s = member(j, "vesselness")) t.weight = vesselness(*s, at(pointer, "vesselness"));
  if (const std::string p = t.problem(); !p.empty()) fail(pointer, p);
  return t;
}

VesselnessOptions Reader::vesselness(const Json& j, const std::string& pointer) const {
  expectObject(j, pointer);
  checkKeys(j, pointer, {"measure", "polarity", "sigma1", "scales", "alpha1", "alpha2", "gamma",
                         "alpha"});
  VesselnessOptions o;
  if (const Json* m = member(j, "measure"))
    o.measure = named(*m, at(pointer, "measure"), "vesselness measure", vesselnessMeasureFromName,
                      {"sato-itk", "sato-gamma"});
  if (const Json* m = member(j, "polarity"))
    o.polarity = named(*m, at(pointer, "polarity"), "vessel polarity", vesselPolarityFromName,
                       {"bright", "dark"});
  if (const Json* s = member(j, "sigma1"))
    o.sigma1 = number(*s, at(pointer, "sigma1"), {0.0, 100.0, true});
  if (const Json* s = member(j, "scales")) o.scales = int(integer(*s, at(pointer, "scales"), 1, 16));
  const NumberRange positive{0.0, 1e6, true};
  if (const Json* s = member(j, "alpha1")) o.alpha1 = number(*s, at(pointer, "alpha1"), positive);
  if (const Json* s = member(j, "alpha2")) o.alpha2 = number(*s, at(pointer, "alpha2"), positive);
  if (const Json* s = member(j, "gamma")) o.gamma = number(*s, at(pointer, "gamma"), positive);
  if (const Json* s = member(j, "alpha")) o.alpha = number(*s, at(pointer, "alpha"), positive);
  if (const std::string p = o.problem(); !p.empty()) fail(pointer, p);
  return o;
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
                    "presets: " + joinNames(presets_) + ")");
}

Scene Reader::read(const Json& root) {
  expectObject(root, "");
  // The version decides what the other keys mean, so it is checked before them.
  const Json* version = member(root, "version");
  if (!version)
    fail("", "missing required key 'version' (this Easel reads version " +
                 std::to_string(Scene::kVersion) + ")");
  if (!version->is_number_integer())
    fail("/version", "expected an integer, got " + describeJson(*version));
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
  scene.path = source();
  if (const Json* d = member(root, "description")) {
    if (!d->is_string()) fail("/description", "expected a string, got " + describeJson(*d));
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
    if (!vols->is_array()) fail("/volumes", "expected an array, got " + describeJson(*vols));
    for (std::size_t i = 0; i < vols->size(); ++i) {
      const std::string p = JsonLocator::child("/volumes", i);
      scene.volumes.push_back(volume((*vols)[i], p));
      if (!scene.volumes.back().transferFunction.empty())
        checkPreset(scene.volumes.back().transferFunction, at(p, "transfer_function"), &scene);
    }
  }
  if (const Json* meshes = member(root, "meshes")) {
    if (!meshes->is_array()) fail("/meshes", "expected an array, got " + describeJson(*meshes));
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

}  // namespace

Scene parseScene(const std::string& text, const std::string& sourceName,
                 const std::vector<std::string>& presetNames) {
  const JsonDocument doc = parseJsonDocument(text, sourceName);
  return Reader(sourceName, doc.locator, presetNames).read(doc.root);
}

Scene loadScene(const std::filesystem::path& path, const std::vector<std::string>& presetNames) {
  return parseScene(readTextFile(path.string(), kMaxSceneBytes, "scene"), path.string(),
                    presetNames);
}

}  // namespace easel
