// ParaView colour-map JSON (the preset files of Edit > Colour Map Presets > Export, and
// ParaView's own ColorMaps.json): reading into one Points widget, writing back.
//
// The format, as ParaView's vtkSMTransferFunctionProxy reads it (ApplyPreset / GetStateAsPreset):
// an array of objects (or one object), each with
//   "Name"        string
//   "ColorSpace"  "RGB", "HSV", "Lab", "Diverging", "Lab/CIEDE2000" or "Step"
//   "RGBPoints"   [x, r, g, b, ...]: the colour nodes (always midpoint 0.5, sharpness 0)
//   "Points"      [x, opacity, midpoint, sharpness, ...]: the opacity nodes (vtkPiecewiseFunction),
//                 present when the preset was saved with its opacities
//   "IndexedColors" [r, g, b, ...]: a categorical map (no value axis)
// and keys this importer does not need (NanColor, NanOpacity, Above/BelowRangeColor, Annotations,
// Creator, License, DefaultMap, ...), which are ignored: ParaView writes any property of the
// lookup-table proxy there, so rejecting unknown keys would reject real files.
//
// Decisions (documented because the formats differ in what they can say):
//  - Values are read as they are. ParaView rescales a preset to the data range when it applies
//    it; most of its built-in presets are over [0, 1] or [-1, 1], while a map saved from a
//    session holds data values. Easel has no data range at load time, so it does not rescale.
//  - No "Points" (a plain colour map carries no opacity): the opacity is ParaView's default
//    volume opacity, a linear ramp from 0 at the first RGB point to 1 at the last (a single
//    point, or all points at one value: opacity 1 everywhere).
//  - Opacity midpoint/sharpness are vtkPiecewiseFunction's: the segment from node i to node i+1
//    uses node i's pair. Sharpness < 0.01 is piecewise linear with a knee at the midpoint (one
//    extra point, exact); sharpness > 0.99 is a step at the midpoint (two points at one value,
//    exact); between, VTK's modified Hermite curve is evaluated at 1024 points of the segment
//    (evenly spaced in VTK's midpoint-adjusted parameter), thinned to the points needed to
//    stay within 1/4096 of those samples (measured: within 3e-4 of VTK's curve).
//  - Colour spaces: RGB is exact. Step (each node's colour held over the interval ending at
//    it) is exact, as steps one ulp above the nodes. HSV (with "HSVWrap"), Lab and Diverging
//    are resampled with VTK's own interpolation (vtkColorTransferFunction: sRGB/D65 Lab,
//    Moreland's Msh for Diverging) at 256 points per segment, thinned to within 1/4096 of those
//    samples. Lab/CIEDE2000 (a shortest path under the CIEDE2000 metric) is approximated by
//    straight Lab interpolation, which it closely follows.
//  - A map with "IndexedColors" and no "RGBPoints" is categorical and refused with that reason;
//    one with both (ParaView would use it categorically) is read from its RGBPoints.
//  - "UseLogScale" true is refused: Easel's functions are linear in the value.
//  - A map without "ColorSpace" keeps whatever space the ParaView proxy had; it is read as RGB.
//  - The opacity unit distance is not part of the format: imports get Easel's 1 mm and exports
//    do not carry it.
#include "tf/import/paraview_colormap.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "data/json/json_document.h"
#include "data/json/json_fields.h"
#include "data/json/json_print.h"
#include "tf/import/points_form.h"

namespace easel {

namespace {
using Json = nlohmann::json;
constexpr double kMaxValue = 1e9;  // as Easel's own format: physical values beyond are a mistake
const NumberRange kValues{-kMaxValue, kMaxValue};
const NumberRange kUnit{0.0, 1.0};
constexpr int kCurveSamples = 1024;  // per opacity segment with 0.01 <= sharpness <= 0.99
constexpr int kColourSamples = 256;  // per colour segment in HSV, Lab or Diverging
constexpr double kThinning = 1.0 / 4096.0;
constexpr double kPi = 3.14159265358979323846;

// ---- VTK's colour maths (vtkMath RGB/XYZ/Lab/HSV, vtkColorTransferFunction interpolation) ----

glm::dvec3 rgbToXyz(const glm::dvec3& c) {
  auto linear = [](double v) {
    return v > 0.04045 ? std::pow((v + 0.055) / 1.055, 2.4) : v / 12.92;
  };
  const double r = linear(c.r), g = linear(c.g), b = linear(c.b);
  return {r * 0.4124 + g * 0.3576 + b * 0.1805, r * 0.2126 + g * 0.7152 + b * 0.0722,
          r * 0.0193 + g * 0.1192 + b * 0.9505};
}

glm::dvec3 xyzToRgb(const glm::dvec3& x) {
  glm::dvec3 c{x.x * 3.2406 + x.y * -1.5372 + x.z * -0.4986,
               x.x * -0.9689 + x.y * 1.8758 + x.z * 0.0415,
               x.x * 0.0557 + x.y * -0.2040 + x.z * 1.0570};
  for (int k = 0; k < 3; ++k)
    c[k] = c[k] > 0.0031308 ? 1.055 * std::pow(c[k], 1.0 / 2.4) - 0.055 : 12.92 * c[k];
  // VTK's gamut clipping: scale down an over-bright colour, then clamp negatives.
  const double top = std::max(c.r, std::max(c.g, c.b));
  if (top > 1.0) c /= top;
  return glm::max(c, glm::dvec3(0.0));
}

// D65 reference white, 2 degree observer.
constexpr double kRefX = 0.9505, kRefY = 1.0, kRefZ = 1.089;

glm::dvec3 rgbToLab(const glm::dvec3& c) {
  const glm::dvec3 x = rgbToXyz(c);
  auto f = [](double v) {
    return v > 0.008856 ? std::pow(v, 1.0 / 3.0) : 7.787 * v + 16.0 / 116.0;
  };
  const double fx = f(x.x / kRefX), fy = f(x.y / kRefY), fz = f(x.z / kRefZ);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

glm::dvec3 labToRgb(const glm::dvec3& lab) {
  const double fy = (lab.x + 16.0) / 116.0;
  const double fx = lab.y / 500.0 + fy;
  const double fz = fy - lab.z / 200.0;
  auto inv = [](double v) {
    const double cube = v * v * v;
    return cube > 0.008856 ? cube : (v - 16.0 / 116.0) / 7.787;
  };
  return xyzToRgb({kRefX * inv(fx), kRefY * inv(fy), kRefZ * inv(fz)});
}

glm::dvec3 rgbToHsv(const glm::dvec3& c) {
  const double hi = std::max(c.r, std::max(c.g, c.b));
  const double lo = std::min(c.r, std::min(c.g, c.b));
  const double v = hi;
  const double s = hi > 0.0 ? (hi - lo) / hi : 0.0;
  double h = 0.0;
  if (s > 0.0) {
    if (c.r == hi)
      h = (c.g - c.b) / (6.0 * (hi - lo));
    else if (c.g == hi)
      h = 1.0 / 3.0 + (c.b - c.r) / (6.0 * (hi - lo));
    else
      h = 2.0 / 3.0 + (c.r - c.g) / (6.0 * (hi - lo));
    if (h < 0.0) h += 1.0;
  }
  return {h, s, v};
}

glm::dvec3 hsvToRgb(const glm::dvec3& hsv) {
  const double h = hsv.x;
  glm::dvec3 c;
  if (h > 1.0 / 6.0 && h <= 1.0 / 3.0)
    c = {(1.0 / 3.0 - h) * 6.0, 1.0, 0.0};
  else if (h > 1.0 / 3.0 && h <= 0.5)
    c = {0.0, 1.0, (h - 1.0 / 3.0) * 6.0};
  else if (h > 0.5 && h <= 2.0 / 3.0)
    c = {0.0, (2.0 / 3.0 - h) * 6.0, 1.0};
  else if (h > 2.0 / 3.0 && h <= 5.0 / 6.0)
    c = {(h - 2.0 / 3.0) * 6.0, 0.0, 1.0};
  else if (h > 5.0 / 6.0 && h <= 1.0)
    c = {1.0, 0.0, (1.0 - h) * 6.0};
  else
    c = {1.0, h * 6.0, 0.0};
  return (hsv.y * c + (1.0 - hsv.y)) * hsv.z;
}

// Moreland's diverging maps: Msh, a polar form of Lab.
glm::dvec3 labToMsh(const glm::dvec3& lab) {
  const double m = glm::length(lab);
  const double s = m > 0.001 ? std::acos(std::clamp(lab.x / m, -1.0, 1.0)) : 0.0;
  const double h = s > 0.001 ? std::atan2(lab.z, lab.y) : 0.0;
  return {m, s, h};
}
glm::dvec3 mshToLab(const glm::dvec3& msh) {
  return {msh.x * std::cos(msh.y), msh.x * std::sin(msh.y) * std::cos(msh.z),
          msh.x * std::sin(msh.y) * std::sin(msh.z)};
}
// The signed smaller angle from a2 to a1, in [-pi, pi].
double angleDiff(double a1, double a2) {
  double d = a1 - a2;
  if (d >= 0.0) {
    while (d >= 2.0 * kPi) d -= 2.0 * kPi;
    if (d > kPi) d = 2.0 * kPi - d;
  } else {
    while (d <= -2.0 * kPi) d += 2.0 * kPi;
    if (d < -kPi) d += 2.0 * kPi;
  }
  return d;
}
// A hue for an unsaturated end, so that interpolation towards a saturated colour looks even.
double adjustHue(const glm::dvec3& msh, double unsatM) {
  if (msh.x >= unsatM - 0.1) return msh.z;
  const double spin =
      msh.y * std::sqrt(unsatM * unsatM - msh.x * msh.x) / (msh.x * std::sin(msh.y));
  return msh.z > -0.3 * kPi ? msh.z + spin : msh.z - spin;
}
glm::dvec3 divergingAt(double s, const glm::dvec3& rgb1, const glm::dvec3& rgb2) {
  glm::dvec3 m1 = labToMsh(rgbToLab(rgb1)), m2 = labToMsh(rgbToLab(rgb2));
  // Two distinct saturated ends get white in the middle.
  if (m1.y > 0.05 && m2.y > 0.05 && std::abs(angleDiff(m1.z, m2.z)) > 0.33 * kPi) {
    const double mid = std::max(88.0, std::max(m1.x, m2.x));
    if (s < 0.5) {
      m2 = {mid, 0.0, 0.0};
      s = 2.0 * s;
    } else {
      m1 = {mid, 0.0, 0.0};
      s = 2.0 * s - 1.0;
    }
  }
  if (m1.y < 0.05 && m2.y > 0.05)
    m1.z = adjustHue(m2, m1.x);
  else if (m2.y < 0.05 && m1.y > 0.05)
    m2.z = adjustHue(m1, m2.x);
  const glm::dvec3 m{(1 - s) * m1.x + s * m2.x, (1 - s) * m1.y + s * m2.y,
                     m1.z + s * angleDiff(m2.z, m1.z)};
  return labToRgb(mshToLab(m));
}

enum class ColourSpace { RGB, HSV, Lab, Diverging, LabCIEDE2000, Step };
const std::vector<std::string> kColourSpaceNames = {"RGB",       "HSV",           "Lab",
                                                    "Diverging", "Lab/CIEDE2000", "Step"};

// The colour at fraction s of a segment, as vtkColorTransferFunction interpolates it (midpoint
// 0.5, sharpness 0, which RGBPoints always have). RGB and Step never get here.
glm::dvec3 colourAt(ColourSpace space, bool hsvWrap, double s, const glm::dvec3& a,
                    const glm::dvec3& b) {
  switch (space) {
    case ColourSpace::HSV: {
      glm::dvec3 h1 = rgbToHsv(a), h2 = rgbToHsv(b);
      if (hsvWrap && std::abs(h1.x - h2.x) > 0.5) (h1.x > h2.x ? h1.x : h2.x) -= 1.0;
      glm::dvec3 h = h1 + (h2 - h1) * s;
      if (h.x < 0.0) h.x += 1.0;
      return hsvToRgb(h);
    }
    case ColourSpace::Lab:
    case ColourSpace::LabCIEDE2000: {
      const glm::dvec3 l1 = rgbToLab(a), l2 = rgbToLab(b);
      return labToRgb(l1 + (l2 - l1) * s);
    }
    case ColourSpace::Diverging:
      return divergingAt(s, a, b);
    case ColourSpace::RGB:
    case ColourSpace::Step:
      break;
  }
  return a + (b - a) * s;
}

// vtkPiecewiseFunction between (0, y1) and (1, y2) at fraction t, for 0.01 <= sharpness <= 0.99.
double piecewiseCurve(double t, double midpoint, double sharpness, double y1, double y2) {
  double s = t < midpoint ? 0.5 * t / midpoint : 0.5 + 0.5 * (t - midpoint) / (1.0 - midpoint);
  const double e = 1.0 + 10.0 * sharpness;
  if (s < 0.5)
    s = 0.5 * std::pow(2.0 * s, e);
  else if (s > 0.5)
    s = 1.0 - 0.5 * std::pow(2.0 * (1.0 - s), e);
  const double ss = s * s, sss = ss * s;
  const double h1 = 2 * sss - 3 * ss + 1, h2 = -2 * sss + 3 * ss, h3 = sss - 2 * ss + s,
               h4 = sss - ss;
  const double slope = (1.0 - sharpness) * (y2 - y1);
  const double v = h1 * y1 + h2 * y2 + h3 * slope + h4 * slope;
  return std::clamp(v, std::min(y1, y2), std::max(y1, y2));
}

// Appends the interior points of segment [a, b] given by `at(k / n)` for 0 < k < n, thinned.
template <class P, class At>
void appendSampled(std::vector<P>* out, const P& a, const P& b, int n, At at) {
  std::vector<P> seg{a};
  for (int k = 1; k < n; ++k) seg.push_back(at(double(k) / n));
  seg.push_back(b);
  seg = tfimport::simplified(seg, kThinning);
  out->insert(out->end(), seg.begin() + 1, seg.end() - 1);
}

struct OpacityNode {
  double x, y, midpoint, sharpness;
};

std::vector<OpacityPoint> opacityPoints(const std::vector<OpacityNode>& nodes) {
  std::vector<OpacityPoint> out;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const OpacityNode& n = nodes[i];
    out.push_back({n.x, n.y});
    if (i + 1 == nodes.size() || !(nodes[i + 1].x > n.x)) continue;
    const OpacityNode& next = nodes[i + 1];
    // VTK keeps the midpoint off the ends to avoid dividing by zero.
    const double m = std::clamp(n.midpoint, 0.00001, 0.99999);
    const double xm = n.x + m * (next.x - n.x);
    if (n.sharpness < 0.01) {
      if (n.midpoint != 0.5) out.push_back({xm, 0.5 * (n.y + next.y)});
    } else if (n.sharpness > 0.99) {
      out.push_back({xm, n.y});
      out.push_back({xm, next.y});
    } else {
      // Evenly spaced in VTK's midpoint-adjusted parameter (0.5 at the midpoint), so both
      // halves get as many samples however far off-centre the midpoint is.
      appendSampled(&out, OpacityPoint{n.x, n.y}, OpacityPoint{next.x, next.y}, kCurveSamples,
                    [&](double s) {
                      const double t = s < 0.5 ? 2.0 * s * m : m + (2.0 * s - 1.0) * (1.0 - m);
                      return OpacityPoint{n.x + (next.x - n.x) * t,
                                          piecewiseCurve(t, m, n.sharpness, n.y, next.y)};
                    });
    }
  }
  return out;
}

std::vector<ColourPoint> colourPoints(const std::vector<ColourPoint>& nodes, ColourSpace space,
                                      bool hsvWrap) {
  if (space == ColourSpace::RGB || nodes.size() < 2) return nodes;
  std::vector<ColourPoint> out;
  if (space == ColourSpace::Step) {
    // VTK holds node i's colour over (x[i-1], x[i]]; below the first and above the last the
    // end colours hold. Easel's step at a repeated value takes the later point's colour, so
    // colour i starts one ulp above x[i-1] (as Slicer separates repeated values) and x[i-1]
    // itself keeps colour i-1, as in VTK.
    out.push_back(nodes[0]);
    for (std::size_t i = 1; i < nodes.size(); ++i) {
      const double above = std::nextafter(nodes[i - 1].value, HUGE_VAL);
      out.push_back({std::min(above, nodes[i].value), nodes[i].rgb});
      out.push_back(nodes[i]);
    }
    return out;
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    out.push_back(nodes[i]);
    if (i + 1 == nodes.size() || !(nodes[i + 1].value > nodes[i].value)) continue;
    const glm::dvec3 a = nodes[i].rgb, b = nodes[i + 1].rgb;
    if (a == b) continue;  // every space interpolates a colour to itself as itself
    const double x0 = nodes[i].value, x1 = nodes[i + 1].value;
    appendSampled(&out, nodes[i], nodes[i + 1], kColourSamples, [&](double t) {
      return ColourPoint{x0 + (x1 - x0) * t, glm::clamp(colourAt(space, hsvWrap, t, a, b),
                                                        glm::dvec3(0.0), glm::dvec3(1.0))};
    });
  }
  return out;
}

// ParaView writes 0/1 for its boolean properties; JSON true/false are accepted too.
bool flag(const JsonFields& f, const Json& j, const std::string& pointer) {
  if (j.is_boolean()) return j.get<bool>();
  return f.integer(j, pointer, 0, 1) != 0;
}

// An array of numbers whose length is a multiple of `per`, as ParaView's flat tuple lists are.
const Json& tupleArray(const JsonFields& f, const Json& j, const std::string& pointer,
                       std::size_t per, const char* tuple) {
  if (!j.is_array())
    f.fail(pointer,
           std::string("expected a flat array of numbers ") + tuple + ", got " + describeJson(j));
  if (j.empty()) f.fail(pointer, std::string("is empty; it needs at least one ") + tuple);
  if (j.size() % per != 0)
    f.fail(pointer, "has " + std::to_string(j.size()) + " numbers, not a multiple of " +
                        std::to_string(per) + " (one " + tuple + " per point)");
  return j;
}

double nonDecreasing(const JsonFields& f, const std::string& pointer, double x, double previous,
                     std::size_t point) {
  if (point > 0 && x < previous)
    f.fail(pointer, "x of point " + std::to_string(point) + " is " + formatNumber(x) +
                        ", below the previous point's " + formatNumber(previous) +
                        "; values must not decrease");
  return x;
}

std::string fileStem(const std::string& sourceName) {
  const std::string stem = std::filesystem::path(sourceName).stem().string();
  return stem.empty() ? sourceName : stem;
}

bool hasParaViewKey(const Json& j) {
  if (!j.is_object()) return false;
  // Easel's own documents use lower-case keys and say what they are.
  if (j.contains("format") || j.contains("widgets") || j.contains("version")) return false;
  for (const char* key : {"RGBPoints", "IndexedColors", "ColorSpace", "Points", "NanColor"})
    if (j.contains(key)) return true;
  return false;
}
}  // namespace

bool looksLikeParaViewColorMap(const std::string& text) {
  try {
    const Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) return false;
    if (j.is_array()) return !j.empty() && hasParaViewKey(j[0]);
    return hasParaViewKey(j);
  } catch (...) {  // e.g. out of memory: then it is not a colour map we can read either
    return false;
  }
}

TransferFunction parseParaViewColorMap(const std::string& text, const std::string& sourceName) {
  const JsonDocument doc = parseJsonDocument(text, sourceName);
  const JsonFields f(sourceName, doc.locator);
  const Json* map = &doc.root;
  std::string p;
  if (doc.root.is_array()) {
    if (doc.root.empty()) f.fail("", "an empty array: the file holds no colour maps");
    map = &doc.root[0];
    p = "/0";
  } else if (!doc.root.is_object()) {
    f.fail("",
           "expected a ParaView colour map (an array of colour-map objects, or one object), "
           "got " +
               describeJson(doc.root));
  }
  if (!map->is_object())
    f.fail(p, "expected a colour-map object with \"RGBPoints\", got " + describeJson(*map));
  const Json& m = *map;
  auto at = [&](const char* key) { return JsonFields::at(p, key); };

  const Json* rgbPoints = JsonFields::member(m, "RGBPoints");
  if (!rgbPoints) {
    if (JsonFields::member(m, "IndexedColors"))
      f.fail(p,
             "\"IndexedColors\" without \"RGBPoints\" is a categorical colour map (one colour "
             "per label, no value axis); categorical colour maps are not transfer functions");
    f.fail(p, "missing \"RGBPoints\" [x, r, g, b, ...], the colour map's control points");
  }

  std::string name = fileStem(sourceName);
  if (const Json* n = JsonFields::member(m, "Name")) {
    if (!n->is_string()) f.fail(at("Name"), "expected a string, got " + describeJson(*n));
    if (!n->get<std::string>().empty()) name = n->get<std::string>();
  }
  if (const Json* l = JsonFields::member(m, "UseLogScale"); l && flag(f, *l, at("UseLogScale")))
    f.fail(at("UseLogScale"),
           "logarithmic colour maps are not supported: Easel's transfer "
           "functions are linear in the value");
  ColourSpace space = ColourSpace::RGB;
  if (const Json* cs = JsonFields::member(m, "ColorSpace")) {
    const std::string s = f.string(*cs, at("ColorSpace"));
    const auto it = std::find(kColourSpaceNames.begin(), kColourSpaceNames.end(), s);
    if (it == kColourSpaceNames.end())
      f.fail(at("ColorSpace"), "unknown colour space \"" + s + "\"" +
                                   suggestion(s, kColourSpaceNames) +
                                   " (known: " + joinNames(kColourSpaceNames) + ")");
    space = ColourSpace(it - kColourSpaceNames.begin());
  }
  // ParaView's ApplyPreset sets HSVWrap to 0 when a preset does not say.
  bool hsvWrap = false;
  if (const Json* w = JsonFields::member(m, "HSVWrap")) hsvWrap = flag(f, *w, at("HSVWrap"));

  const std::string pc = at("RGBPoints");
  const Json& rgb = tupleArray(f, *rgbPoints, pc, 4, "[x, r, g, b]");
  std::vector<ColourPoint> colourNodes;
  for (std::size_t i = 0; i < rgb.size() / 4; ++i) {
    const double x =
        nonDecreasing(f, f.at(pc, 4 * i), f.number(rgb[4 * i], f.at(pc, 4 * i), kValues),
                      colourNodes.empty() ? 0.0 : colourNodes.back().value, i);
    glm::dvec3 c;
    for (std::size_t k = 0; k < 3; ++k)
      c[int(k)] = f.number(rgb[4 * i + 1 + k], f.at(pc, 4 * i + 1 + k), kUnit);
    colourNodes.push_back({x, c});
  }

  std::vector<OpacityNode> opacityNodes;
  if (const Json* pts = JsonFields::member(m, "Points")) {
    const std::string po = at("Points");
    const Json& o = tupleArray(f, *pts, po, 4, "[x, opacity, midpoint, sharpness]");
    for (std::size_t i = 0; i < o.size() / 4; ++i) {
      OpacityNode n;
      n.x = nonDecreasing(f, f.at(po, 4 * i), f.number(o[4 * i], f.at(po, 4 * i), kValues),
                          opacityNodes.empty() ? 0.0 : opacityNodes.back().x, i);
      n.y = f.number(o[4 * i + 1], f.at(po, 4 * i + 1), kUnit);
      n.midpoint = f.number(o[4 * i + 2], f.at(po, 4 * i + 2), kUnit);
      n.sharpness = f.number(o[4 * i + 3], f.at(po, 4 * i + 3), kUnit);
      opacityNodes.push_back(n);
    }
  } else {
    // ParaView's default volume opacity: a ramp from 0 to 1 over the colour map's range.
    const double lo = colourNodes.front().value, hi = colourNodes.back().value;
    if (hi > lo)
      opacityNodes = {{lo, 0.0, 0.5, 0.0}, {hi, 1.0, 0.5, 0.0}};
    else
      opacityNodes = {{lo, 1.0, 0.5, 0.0}};
  }

  Widget w;
  w.shape = WidgetShape::Points;
  w.opacity = 1.0;
  w.opacityPoints = opacityPoints(opacityNodes);
  w.colourPoints = colourPoints(colourNodes, space, hsvWrap);
  try {
    return TransferFunction(std::vector<Widget>{std::move(w)}, CombineRule::MaxOpacity, name);
  } catch (const Error& e) {
    f.fail(p, e.what());  // not expected: every value was checked above
  }
}

std::string paraViewColorMapJson(const TransferFunction& tf) {
  tfimport::PointsForm form = tfimport::pointsForm(tf, "a ParaView colour map");
  if (!form.exact) {  // samples: drop those on the line through their neighbours
    form.opacity = tfimport::simplified(form.opacity, 1e-9);
    form.colour = tfimport::simplified(form.colour, 1e-9);
  }
  Json rgb = Json::array(), points = Json::array();
  for (const ColourPoint& c : form.colour)
    for (double v : {c.value, c.rgb.r, c.rgb.g, c.rgb.b}) rgb.push_back(v);
  for (const OpacityPoint& o : form.opacity)
    for (double v : {o.value, o.opacity, 0.5, 0.0}) points.push_back(v);  // midpoint, sharpness
  Json m = Json::object();
  m["Name"] = tf.name().empty() ? std::string("Easel transfer function") : tf.name();
  m["ColorSpace"] = "RGB";
  m["RGBPoints"] = std::move(rgb);
  m["Points"] = std::move(points);
  Json file = Json::array();
  file.push_back(std::move(m));
  return prettyJson(file);
}

}  // namespace easel
