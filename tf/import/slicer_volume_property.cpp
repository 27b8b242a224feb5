// 3D Slicer volume property files (.vp): reading into one Points widget, writing back.
//
// The layout, as vtkMRMLVolumePropertyStorageNode writes and reads it (Slicer's
// Modules/Loadable/VolumeRendering/MRML/vtkMRMLVolumePropertyStorageNode.cxx, WriteDataInternal /
// ReadDataInternal, with the number lists of vtkMRMLVolumePropertyNode::DataToString /
// NodesFromString), is nine lines, one field each:
//   1 interpolation type (VTK: 0 nearest, 1 linear)
//   2 shade (0 or 1)
//   3 diffuse      <- note: diffuse before ambient
//   4 ambient
//   5 specular
//   6 specular power
//   7 scalar opacity:   <count> x0 a0 x1 a1 ...        (count = number of values, 2 per point)
//   8 gradient opacity: <count> g0 a0 g1 a1 ...        (likewise, over gradient magnitude)
//   9 colour:           <count> x0 r0 g0 b0 x1 ...     (count = number of values, 4 per point)
// Slicer reads each line with ifstream::getline into a 1024-byte buffer, so a line longer than
// 1023 characters makes it drop the rest of the file; the writer below never writes one.
// Slicer writes numbers with 15 significant digits and nudges repeated x values up by one ulp
// (steps); repeated values are read here as steps directly.
//
// Reading is line-based like Slicer's, but strict where Slicer is silent: every field must be
// there and be numbers, the counts must match the values on their line, values must be finite,
// x must not decrease, opacities and colours must lie in [0, 1]. Errors read
// "CT-Bone.vp:9: ...". Lines after the ninth are ignored, as Slicer ignores them; a blank line
// among the first six keeps a default there as in Slicer (those fields are ignored anyway).
//
// What is kept: the scalar opacity and the colour, as one Points widget (opacity 1, the
// function's name is the file's stem). What is dropped: interpolation, shading and lighting
// (Easel's renderer has its own), and the gradient opacity, a separate factor over gradient
// magnitude that a 1D function cannot hold; Easel's 2D widgets over value and gradient
// magnitude are the equivalent. The opacity unit distance is not in the file: imports get
// Easel's 1 mm (VTK's default too).
#include "tf/import/slicer_volume_property.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <string_view>
#include <system_error>

#include "data/json/json_fields.h"  // formatNumber
#include "tf/import/points_form.h"

namespace easel {

namespace {
constexpr std::size_t kMaxSlicerLine = 1023;  // Slicer's getline buffer is 1024 bytes
constexpr double kMaxCount = double(1 << 24);

// What Easel writes for the fields it does not use: linear interpolation, and shading on with
// the renderer's Blinn-Phong constants (renderer/render_job.h ShadingParams), gradient opacity
// constant 1 (Slicer's presets' "4 0 1 255 1").
constexpr const char* kWrittenHeader = "1\n1\n0.7\n0.3\n0.25\n24\n";
constexpr const char* kWrittenGradientOpacity = "4 0 1 255 1";

struct Line {
  int number = 0;  // 1-based line in the file
  std::vector<std::string_view> tokens;
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::vector<Line> splitLines(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark
  std::vector<Line> lines;
  int number = 1;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    Line l;
    l.number = number++;
    std::size_t i = start;
    while (i < end) {
      while (i < end && isSpace(text[i])) ++i;
      std::size_t j = i;
      while (j < end && !isSpace(text[j])) ++j;
      if (j > i) l.tokens.push_back(text.substr(i, j - i));
      i = j;
    }
    lines.push_back(std::move(l));
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

enum class Parsed { Ok, NotANumber, OutOfRange };

Parsed parseNumber(std::string_view t, double* out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return Parsed::NotANumber;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), *out);
  if (ec == std::errc::result_out_of_range) return Parsed::OutOfRange;
  if (ec != std::errc() || ptr != t.data() + t.size()) return Parsed::NotANumber;
  return Parsed::Ok;
}

std::string quoted(std::string_view t) {
  std::string s(t.substr(0, 40));
  if (t.size() > 40) s += "...";
  return "'" + s + "'";
}

std::string fmt(double v) { return formatNumber(v); }

struct Function {
  const char* what;      // "scalar opacity function"
  std::size_t perPoint;  // 2 or 4
  const char* layout;    // "x, opacity"
};
const Function kScalarOpacity{"scalar opacity function", 2, "x opacity"};
const Function kGradientOpacity{"gradient opacity function", 2, "gradient-magnitude opacity"};
const Function kColour{"colour function", 4, "x r g b"};

class VpReader {
 public:
  VpReader(const std::string& text, const std::string& source)
      : source_(source), lines_(splitLines(text)) {
    for (const Line& l : lines_)
      if (!l.tokens.empty()) lastContentLine_ = l.number;
  }

  TransferFunction read() {
    if (lastContentLine_ == 0)
      fail(1,
           "empty file; a transfer-function file is Easel or ParaView JSON, or a 3D Slicer "
           "volume property (.vp) of nine lines of numbers");
    header(0, "interpolation type", 0, 2, true);
    header(1, "shade flag", 0, 1, true);
    header(2, "diffuse coefficient", 0, 1e6, false);
    header(3, "ambient coefficient", 0, 1e6, false);
    header(4, "specular coefficient", 0, 1e6, false);
    header(5, "specular power", 0, 1e6, false);
    const std::vector<double> opacity = function(6, kScalarOpacity, true);
    function(7, kGradientOpacity, false);  // checked, then dropped (see the top of the file)
    const std::vector<double> colour = function(8, kColour, true);

    Widget w;
    w.shape = WidgetShape::Points;
    w.opacity = 1.0;
    for (std::size_t i = 0; i < opacity.size(); i += 2)
      w.opacityPoints.push_back({opacity[i], opacity[i + 1]});
    for (std::size_t i = 0; i < colour.size(); i += 4)
      w.colourPoints.push_back({colour[i], {colour[i + 1], colour[i + 2], colour[i + 3]}});
    std::string name = std::filesystem::path(source_).stem().string();
    if (name.empty()) name = source_;
    try {
      return TransferFunction(std::vector<Widget>{std::move(w)}, CombineRule::MaxOpacity, name);
    } catch (const Error& e) {  // not expected: every value was checked above
      fail(lines_[6].number, e.what());
    }
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw Error(source_ + ":" + std::to_string(line) + ": " + what);
  }

  static const char* fieldName(std::size_t index) {
    static constexpr std::array<const char*, 9> kNames = {
        "interpolation type",      "shade flag",
        "diffuse coefficient",     "ambient coefficient",
        "specular coefficient",    "specular power",
        "scalar opacity function", "gradient opacity function",
        "colour function"};
    return kNames[index];
  }

  // The file's line for field `index`, or an error saying where it ends.
  const Line& lineOf(std::size_t index) const {
    if (index < lines_.size() && lastContentLine_ >= lines_[index].number) return lines_[index];
    fail(lastContentLine_, "the file ends after line " + std::to_string(lastContentLine_) +
                               " (the " + fieldName(std::size_t(lastContentLine_ - 1)) +
                               "); line " + std::to_string(index + 1) + " should hold the " +
                               fieldName(index) +
                               " (a .vp file has nine lines, the colour function last)");
  }

  double number(const Line& l, std::size_t tokenIndex, const std::string& what) const {
    const std::string_view token = l.tokens[tokenIndex];
    double v = 0.0;
    switch (parseNumber(token, &v)) {
      case Parsed::NotANumber:
        if (l.number == 1 && tokenIndex == 0)
          fail(1,
               "not a transfer-function file: neither JSON (Easel, ParaView) nor a 3D Slicer "
               "volume property (.vp), whose first line is the interpolation type; got " +
                   quoted(token));
        fail(l.number, what + ": expected a number, got " + quoted(token));
      case Parsed::OutOfRange:
        fail(l.number, what + ": " + quoted(token) + " is out of range for a double");
      case Parsed::Ok:
        break;
    }
    if (!std::isfinite(v))
      fail(l.number, what + ": expected a finite number, got " + quoted(token));
    return v;
  }

  void header(std::size_t index, const char* what, double lo, double hi, bool integer) const {
    const Line& l = lineOf(index);
    if (l.tokens.empty()) return;  // Slicer keeps its default for a blank line
    const std::string w = std::string("line ") + std::to_string(index + 1) + " (" + what + ")";
    const double v = number(l, 0, w);
    if (l.tokens.size() > 1)
      fail(l.number, w + ": expected one number, got " + std::to_string(l.tokens.size()) +
                         " values (a .vp file holds one field per line)");
    if (integer && v != std::floor(v))
      fail(l.number, w + ": expected a whole number, got " + quoted(l.tokens.front()));
    if (v < lo || v > hi)
      fail(l.number, w + ": must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
  }

  std::vector<double> function(std::size_t index, const Function& fn, bool required) const {
    const Line& l = lineOf(index);
    const std::string what = fn.what;
    if (l.tokens.empty()) {
      if (required)
        fail(l.number, "line " + std::to_string(index + 1) + " (the " + what + ") is blank");
      return {};
    }
    const double c = number(l, 0, what + " count");
    if (c < 0 || c > kMaxCount || c != std::floor(c))
      fail(l.number, what + ": the count " + quoted(l.tokens.front()) +
                         " is not a whole number in [0, " + fmt(kMaxCount) +
                         "] (it counts the values after it)");
    const std::size_t count = std::size_t(c);
    if (count % fn.perPoint != 0)
      fail(l.number, what + ": the count " + std::to_string(count) + " is not a multiple of " +
                         std::to_string(fn.perPoint) + " (it counts values, " +
                         std::to_string(fn.perPoint) + " per point: " + fn.layout + ")");
    if (count == 0 && required) fail(l.number, what + " is empty (count 0)");
    const std::size_t held = l.tokens.size() - 1;
    if (held < count && l.number == lastContentLine_)
      fail(l.number, "the file ends after " + std::to_string(held) + " values of the " + what +
                         " (expected " + std::to_string(count) + ")");
    if (held != count)
      fail(l.number, what + ": the line holds " + std::to_string(held) +
                         " values but its count says " + std::to_string(count));

    std::vector<double> v(count);
    for (std::size_t i = 0; i < count; ++i)
      v[i] = number(l, i + 1,
                    what + ", value " + std::to_string(i + 1) + " of " + std::to_string(count));
    static constexpr std::array<const char*, 4> kChannel = {"x", "red", "green", "blue"};
    const std::size_t points = count / fn.perPoint;
    for (std::size_t p = 0; p < points; ++p) {
      const double x = v[p * fn.perPoint];
      const std::string where = what + ", point " + std::to_string(p + 1) + " of " +
                                std::to_string(points) + " (x = " + fmt(x) + ")";
      if (p > 0 && x < v[(p - 1) * fn.perPoint])
        fail(l.number, where + ": x is below the previous point's " +
                           fmt(v[(p - 1) * fn.perPoint]) + "; values must not decrease");
      for (std::size_t k = 1; k < fn.perPoint; ++k) {
        const double y = v[p * fn.perPoint + k];
        if (!(y >= 0.0 && y <= 1.0))
          fail(l.number, where + ": " + (fn.perPoint == 2 ? "opacity" : kChannel[k]) + " " +
                             fmt(y) + " is outside [0, 1]");
      }
    }
    return v;
  }

  std::string source_;
  std::vector<Line> lines_;
  int lastContentLine_ = 0;
};

// "<count> v0 v1 ...": shortest round-trip digits (digits == 0), else `digits` significant.
void appendNumber(std::string* out, double v, int digits) {
  char buf[64];
  const auto r = digits == 0
                     ? std::to_chars(buf, buf + sizeof buf, v)
                     : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  out->append(buf, r.ptr);
}

template <class P, class Values>
std::string encode(const std::vector<P>& pts, std::size_t perPoint, int digits, Values values) {
  std::string s = std::to_string(pts.size() * perPoint);
  for (const P& q : pts)
    for (double v : values(q)) {
      s += ' ';
      appendNumber(&s, v, digits);
    }
  return s;
}

struct Encoded {
  std::string opacity, colour;
  bool fits() const { return opacity.size() <= kMaxSlicerLine && colour.size() <= kMaxSlicerLine; }
};

Encoded encodeForm(const std::vector<OpacityPoint>& o, const std::vector<ColourPoint>& c,
                   int digits) {
  return {encode(o, 2, digits,
                 [](const OpacityPoint& q) {
                   return std::array<double, 2>{q.value, q.opacity};
                 }),
          encode(c, 4, digits, [](const ColourPoint& q) {
            return std::array<double, 4>{q.value, q.rgb.r, q.rgb.g, q.rgb.b};
          })};
}
}  // namespace

TransferFunction parseSlicerVolumeProperty(const std::string& text, const std::string& sourceName) {
  return VpReader(text, sourceName).read();
}

// One Points widget is written exactly (shortest round-trip digits) when its lines fit Slicer's
// 1023 characters; anything else, and any function whose lines would not fit, is written as
// samples (tfimport::pointsForm) thinned with the smallest tolerance that fits, starting with
// 1e-9 (only points on the line through their neighbours) and doubling from 1/4096, at 7
// significant digits (a float's precision, as the renderer's table has).
std::string slicerVolumePropertyText(const TransferFunction& tf) {
  const tfimport::PointsForm form = tfimport::pointsForm(tf, "a Slicer volume property");
  Encoded e;
  bool done = false;
  if (form.exact) {
    e = encodeForm(form.opacity, form.colour, 0);
    done = e.fits();
  }
  for (double tolerance = 1e-9; !done;
       tolerance = tolerance < 1.0 / 4096 ? 1.0 / 4096 : 2 * tolerance) {
    e = encodeForm(tfimport::simplified(form.opacity, tolerance),
                   tfimport::simplified(form.colour, tolerance), 7);
    // At tolerance 1 only the two ends remain, which always fit.
    done = e.fits() || tolerance >= 1.0;
  }
  return std::string(kWrittenHeader) + e.opacity + "\n" + kWrittenGradientOpacity + "\n" +
         e.colour + "\n";
}

}  // namespace easel
