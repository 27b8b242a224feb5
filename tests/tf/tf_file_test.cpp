// Easel transfer-function files (tf/tf_file.h): a round trip of every widget type with every
// field set, saving and loading through a file (and refusing to overwrite what is not a
// transfer function), and malformed documents whose errors name the file, the line, the JSON
// pointer and the problem.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "data/error.h"
#include "data/json/json_error.h"
#include "tests/data/scene/scene_test_util.h"
#include "tf/tf_file.h"
#include "tests/tf/tf_test_util.h"

namespace easel {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Helpers

using test::errorOf;

// A fresh directory under the system's temporary one, removed with its contents at the end.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("easel_tf_file_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}
std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expectSameWidget(const Widget& a, const Widget& b, const std::string& where) {
  EXPECT_EQ(a.shape, b.shape) << where;
  EXPECT_EQ(a.axes, b.axes) << where;
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(a.p[i], b.p[i]) << where << " p[" << i << "]";
  ASSERT_EQ(a.opacityPoints.size(), b.opacityPoints.size()) << where;
  for (std::size_t i = 0; i < a.opacityPoints.size(); ++i) {
    EXPECT_EQ(a.opacityPoints[i].value, b.opacityPoints[i].value) << where << " point " << i;
    EXPECT_EQ(a.opacityPoints[i].opacity, b.opacityPoints[i].opacity) << where << " point " << i;
  }
  ASSERT_EQ(a.colourPoints.size(), b.colourPoints.size()) << where;
  for (std::size_t i = 0; i < a.colourPoints.size(); ++i) {
    EXPECT_EQ(a.colourPoints[i].value, b.colourPoints[i].value) << where << " colour " << i;
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(a.colourPoints[i].rgb[c], b.colourPoints[i].rgb[c]) << where << " colour " << i;
  }
  for (int c = 0; c < 3; ++c) EXPECT_EQ(a.colour[c], b.colour[c]) << where << " colour";
  EXPECT_EQ(a.opacity, b.opacity) << where;
  EXPECT_EQ(a.label, b.label) << where;
  EXPECT_EQ(a.enabled, b.enabled) << where;
  EXPECT_EQ(a.z, b.z) << where;
  EXPECT_EQ(a.role, b.role) << where;
}

void expectSameFunction(const TransferFunction& a, const TransferFunction& b) {
  EXPECT_EQ(a.name(), b.name());
  EXPECT_EQ(a.combineRule(), b.combineRule());
  EXPECT_EQ(a.opacityUnitDistance, b.opacityUnitDistance);
  EXPECT_EQ(a.axes(), b.axes());
  ASSERT_EQ(a.widgets().size(), b.widgets().size());
  for (std::size_t i = 0; i < a.widgets().size(); ++i)
    expectSameWidget(a.widgets()[i], b.widgets()[i], "widget " + std::to_string(i));
}

Widget widget(WidgetShape shape, std::array<double, 4> p, WidgetAxes axes = WidgetAxes::Value) {
  Widget w;
  w.shape = shape;
  w.p = p;
  w.axes = axes;
  return w;
}

// One of every widget type, every field set somewhere, values that are not short in binary.
TransferFunction everyWidget(WidgetAxes axes2D) {
  Widget trap = widget(WidgetShape::Trapezoid, {-100.1, -50.3, 50.7, 100.9});
  trap.colour = {0.1, 0.2, 0.3};
  trap.opacity = 0.25;
  trap.label = "soft-tissue";
  trap.z = 2;
  Widget gauss = widget(WidgetShape::Gaussian, {300.125, 12.3, 0, 0});
  gauss.label = "contrast";
  gauss.enabled = false;
  gauss.z = -1;
  gauss.opacity = 0.7;
  Widget rampW = widget(WidgetShape::Ramp, {150, 1000, 0, 0});
  rampW.label = "bone";
  rampW.role = WidgetRole::Classifier;
  rampW.colour = {0.98, 0.94, 0.86};
  Widget boxW = widget(WidgetShape::Box, {-1000, -900, 0, 0});
  boxW.opacity = 0.125;
  boxW.colour = {0.5, 0.5, 1};
  boxW.z = 7;
  Widget pts;
  pts.shape = WidgetShape::Points;
  pts.opacityPoints = {{-500, 0.0}, {0, 0.5}, {0, 0.6}, {500.5, 0.25}};
  pts.colourPoints = {{-500, {1, 0, 0}}, {123.456, {0.3, 0.6, 0.9}}, {500, {0, 0, 1}}};
  pts.opacity = 0.75;
  pts.colour = {0.2, 0.4, 0.6};
  pts.label = "skin";
  Widget ell = widget(WidgetShape::Ellipse, {100, 50, 20, 10.5}, axes2D);
  ell.label = "vessel";
  ell.colour = {0.9, 0.1, 0.1};
  Widget rect = widget(WidgetShape::Rectangle, {0, 200, 10, 90}, axes2D);
  rect.label = "blood";
  rect.role = WidgetRole::Classifier;
  rect.z = 3;
  Widget tri = widget(WidgetShape::Triangle, {400, 60.6, 5, 120}, axes2D);
  tri.enabled = false;
  tri.opacity = 0.0;
  tri.label = "Calcium deposits";  // free text survives as written
  TransferFunction tf({trap, gauss, rampW, boxW, pts, ell, rect, tri}, CombineRule::Additive,
                      "every-widget");
  tf.opacityUnitDistance = 0.3;
  return tf;
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(TfFileRoundTrip, EveryWidgetTypeWithEveryFieldSet) {
  for (WidgetAxes axes : {WidgetAxes::ValueGradient, WidgetAxes::TwoChannels}) {
    const TransferFunction tf = everyWidget(axes);
    ASSERT_EQ(tf.widgets().size(), 8u);
    const std::string text = transferFunctionToJson(tf);
    EXPECT_HAS(text, "\"format\": \"easel-transfer-function\"");
    EXPECT_HAS(text, "\"version\": 1");
    EXPECT_HAS(text, axesName(axes));
    const TransferFunction back = parseTransferFunction(text, "round-trip.json");
    expectSameFunction(tf, back);
    // Writing it again gives the same text.
    EXPECT_EQ(transferFunctionToJson(back), text);
    // And it evaluates the same.
    for (double x = -1200; x <= 1200; x += 7.3)
      for (double y : {0.0, 7.0, 50.0, 100.0})
        EXPECT_EQ(back.evaluate(x, y), tf.evaluate(x, y)) << x << ", " << y;
  }
}

TEST(TfFileRoundTrip, DefaultsAreLeftOutAndReadBack) {
  Widget w = widget(WidgetShape::Box, {0, 1, 0, 0});
  const TransferFunction tf({w}, CombineRule::MaxOpacity);
  const std::string text = transferFunctionToJson(tf);
  EXPECT_EQ(text.find("\"enabled\""), std::string::npos) << text;
  EXPECT_EQ(text.find("\"role\""), std::string::npos) << text;
  EXPECT_EQ(text.find("\"z\""), std::string::npos) << text;
  EXPECT_EQ(text.find("\"label\""), std::string::npos) << text;
  EXPECT_EQ(text.find("\"name\""), std::string::npos) << text;
  expectSameFunction(tf, parseTransferFunction(text, "defaults.json"));
}

TEST(TfFileRoundTrip, LegacyControlPoints) {
  const TransferFunction tf(std::vector<ControlPoint>{{-1000, {0, 0, 0, 0}},
                                                      {0.1, {1, 0.5, 0.25, 0.5}},
                                                      {1234.5678, {1, 1, 1, 1}}},
                            "legacy");
  const TransferFunction back = parseTransferFunction(transferFunctionToJson(tf), "legacy.json");
  expectSameFunction(tf, back);
  // The document's legacy "points" form reads to the same widget.
  const TransferFunction fromPoints = parseTransferFunction(
      "{\"version\": 1, \"name\": \"legacy\", \"points\": [[-1000, 0, 0, 0, 0], "
      "[0.1, 1, 0.5, 0.25, 0.5], [1234.5678, 1, 1, 1, 1]]}",
      "points.json");
  expectSameFunction(tf, fromPoints);
}

TEST(TfFileRoundTrip, InlineSceneEntry) {
  const TransferFunction tf = everyWidget(WidgetAxes::ValueGradient);
  const TransferFunctionSpec spec = inlineSpec(tf);
  EXPECT_EQ(spec.name, "every-widget");
  EXPECT_EQ(spec.json.find("\"version\""), std::string::npos);  // the scene's version covers it
  expectSameFunction(tf, transferFunctionFromSpec(spec));
}

TEST(TfFileSave, SaveThenLoadThroughAFile) {
  const TempDir dir;
  const fs::path path = dir / "every.json";
  const TransferFunction tf = everyWidget(WidgetAxes::ValueGradient);
  saveTransferFunction(tf, path);
  ASSERT_TRUE(fs::exists(path));
  expectSameFunction(tf, loadTransferFunction(path));
  EXPECT_EQ(readFile(path), transferFunctionToJson(tf));
  // Replacing an Easel transfer function is allowed.
  const TransferFunction other({widget(WidgetShape::Ramp, {0, 1, 0, 0})}, CombineRule::MaxOpacity,
                               "other");
  saveTransferFunction(other, path);
  expectSameFunction(other, loadTransferFunction(path));
  // Nothing but the file is left in the directory (no temporary files).
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
}

TEST(TfFileSave, RefusesToOverwriteWhatIsNotAnEaselDocumentAndLeavesItUntouched) {
  const TempDir dir;
  const TransferFunction tf = everyWidget(WidgetAxes::ValueGradient);
  const std::vector<std::pair<std::string, std::string>> files = {
      {"notes.txt", "These are my notes, not JSON.\nDo not lose them.\n"},
      {"object.json", "{\"colormap\": \"viridis\"}\n"},
      {"array.json", "[{\"Name\": \"Cool to Warm\", \"RGBPoints\": [0, 0, 0, 1]}]\n"},
      {"broken.json", "{\"version\": 1,\n"}};
  for (const auto& [name, content] : files) {
    const fs::path path = dir / name;
    writeFile(path, content);
    try {
      saveTransferFunction(tf, path);
      ADD_FAILURE() << "overwrote " << name;
    } catch (const InputError& e) {
      EXPECT_EQ(e.path(), path.string());
      EXPECT_HAS(e.what(), "refusing to overwrite");
      EXPECT_HAS(e.what(), "not an Easel transfer function");
    }
    EXPECT_EQ(readFile(path), content) << name;
  }
  // A directory is not replaced either.
  const fs::path sub = dir / "sub";
  fs::create_directories(sub);
  EXPECT_HAS(errorOf([&] { saveTransferFunction(tf, sub); }), "not a regular file");
  EXPECT_TRUE(fs::is_directory(sub));
}

TEST(TfFileLoad, MissingFileAndMalformedFileNameThePath) {
  const TempDir dir;
  const fs::path missing = dir / "missing.json";
  EXPECT_HAS(errorOf([&] { (void)loadTransferFunction(missing); }), missing.string());
  const fs::path bad = dir / "bad.json";
  writeFile(bad, "{\n  \"version\": 1,\n  \"widgets\": []\n}\n");
  try {
    (void)loadTransferFunction(bad);
    ADD_FAILURE() << "no error";
  } catch (const JsonError& e) {
    EXPECT_EQ(e.file(), bad.string());
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.pointer(), "/widgets");
  }
}

// ---------------------------------------------------------------------------------------------
// Malformed documents

struct BadTf {
  const char* name;
  std::string text;
  std::string pointer;     // expected JSON pointer ("" for the root and syntax errors)
  std::string lineMarker;  // the error's line is the first line containing this text
  std::string fragment;    // must appear in the message
};
void PrintTo(const BadTf& c, std::ostream* os) { *os << c.name; }

// A document with these widget entries, one per line, after optional extra top-level lines.
std::string withWidgets(const std::vector<std::string>& entries, const std::string& extra = "") {
  std::string s = "{\n  \"version\": 1,\n" + extra + "  \"widgets\": [\n";
  for (std::size_t i = 0; i < entries.size(); ++i)
    s += "    " + entries[i] + (i + 1 < entries.size() ? ",\n" : "\n");
  return s + "  ]\n}\n";
}
std::string withWidget(const std::string& entry) { return withWidgets({entry}); }
const std::string kBox = "{\"shape\": \"box\", \"values\": [0, 1]}";

std::vector<BadTf> badDocuments() {
  return {
      // version and format
      {"MissingVersion", "{\n  \"widgets\": [\n    " + kBox + "\n  ]\n}\n", "", "{",
       "missing 'version' (this Easel writes version 1)"},
      {"FutureVersion", "{\n  \"version\": 2,\n  \"widgets\": [\n    " + kBox + "\n  ]\n}\n",
       "/version", "\"version\"", "transfer-function version 2 is newer than this Easel (1)"},
      {"VersionZero", "{\n  \"version\": 0,\n  \"widgets\": [\n    " + kBox + "\n  ]\n}\n",
       "/version", "\"version\"", "must be in [1, 1048576], got 0"},
      {"WrongFormat", withWidgets({kBox}, "  \"format\": \"easel-scene\",\n"), "/format",
       "\"format\"", "expected \"easel-transfer-function\", got \"easel-scene\""},
      {"RootNotObject", "[1, 2]\n", "", "[", "expected an object, got an array of 2"},
      // keys
      {"UnknownKeyWithSuggestion", withWidgets({kBox}, "  \"combin\": \"additive\",\n"),
       "/combin", "combin", "unknown key 'combin' (did you mean 'combine'?)"},
      {"UnknownWidgetKeyWithSuggestion",
       withWidget("{\"shape\": \"box\", \"values\": [0, 1],\n     \"colour\": [1, 0, 0]}"),
       "/widgets/0/colour", "colour", "unknown key 'colour' (did you mean 'color'?)"},
      {"AxesOnA1DWidget",
       withWidget("{\"shape\": \"ramp\", \"values\": [0, 1],\n     \"axes\": \"value-gradient\"}"),
       "/widgets/0/axes", "axes", "unknown key 'axes'"},
      {"DuplicateKey", withWidgets({kBox}, "  \"name\": \"a\",\n  \"name\": \"b\",\n"), "/name",
       "\"b\"", "duplicate key"},
      // shapes and their parameters
      {"MissingShape", withWidget("{\"values\": [0, 1]}"), "/widgets/0", "\"values\"",
       "missing 'shape' (one of trapezoid, gaussian, ramp, box, points, ellipse, rectangle, "
       "triangle)"},
      {"UnknownShape", withWidget("{\"shape\": \"gausian\", \"centre\": 0, \"width\": 1}"),
       "/widgets/0/shape", "gausian", "unknown shape 'gausian' (did you mean 'gaussian'?)"},
      {"MissingValues", withWidget("{\"shape\": \"trapezoid\", \"color\": [1, 0, 0]}"),
       "/widgets/0", "trapezoid", "a trapezoid widget needs 'values'"},
      {"ValuesTooFew", withWidget("{\"shape\": \"trapezoid\",\n     \"values\": [0, 1, 2]}"),
       "/widgets/0/values", "\"values\"", "expected 4 numbers, got 3"},
      {"NaNAsAString",
       withWidget("{\"shape\": \"trapezoid\",\n     \"values\": [0, \"nan\", 20, 30]}"),
       "/widgets/0/values/1", "\"nan\"", "expected a number, got string \"nan\""},
      {"ValueAbsurd", withWidget("{\"shape\": \"box\",\n     \"values\": [0, 1e10]}"),
       "/widgets/0/values/1", "1e10", "must be in [-1000000000, 1000000000], got 1e+10"},
      {"InvertedTrapezoid", withWidget("{\"shape\": \"trapezoid\", \"values\": [0, 20, 10, 30]}"),
       "/widgets/0", "trapezoid", "trapezoid: control values are inverted (x1 > x2)"},
      {"InvertedRamp", withWidget("{\"shape\": \"ramp\", \"values\": [10, 0]}"), "/widgets/0",
       "ramp", "ramp: lo > hi (inverted)"},
      {"ZeroWidthBox", withWidget("{\"shape\": \"box\", \"values\": [5, 5]}"), "/widgets/0",
       "box", "box has zero width (lo == hi)"},
      {"ZeroWidthTrapezoid", withWidget("{\"shape\": \"trapezoid\", \"values\": [3, 3, 3, 3]}"),
       "/widgets/0", "trapezoid", "trapezoid has zero width"},
      {"GaussianWidthZero",
       withWidget("{\"shape\": \"gaussian\", \"centre\": 0,\n     \"width\": 0}"),
       "/widgets/0/width", "\"width\"", "must be in (0, 1000000000], got 0"},
      {"GaussianWithoutCentre", withWidget("{\"shape\": \"gaussian\", \"width\": 3}"),
       "/widgets/0", "gaussian", "a gaussian widget needs 'centre'"},
      {"EllipseRadiusZero",
       withWidget("{\"shape\": \"ellipse\", \"axes\": \"value-gradient\", \"centre\": [0, 0],\n"
                  "     \"radii\": [0, 1]}"),
       "/widgets/0/radii/0", "radii", "must be in (0, 1000000000], got 0"},
      {"TriangleNegativeY",
       withWidget("{\"shape\": \"triangle\", \"axes\": \"value-gradient\", \"apex\": 5,\n"
                  "     \"half_width\": 2, \"y\": [-1, 10]}"),
       "/widgets/0/y/0", "\"y\"", "must be in [0, 1000000000], got -1"},
      {"PointsWithoutOpacityPoints", withWidget("{\"shape\": \"points\"}"), "/widgets/0",
       "points", "a points widget needs 'opacity_points'"},
      {"PointsDecreasing",
       withWidget("{\"shape\": \"points\", \"opacity_points\": [[0, 0], [10, 1],\n"
                  "       [5, 0.5]]}"),
       "/widgets/0/opacity_points/2/0", "[5, 0.5]", "values must not decrease (5 after 10)"},
      {"ColourPointTooShort",
       withWidget("{\"shape\": \"points\", \"opacity_points\": [[0, 1]],\n"
                  "     \"color_points\": [[0, 1, 1]]}"),
       "/widgets/0/color_points/0", "color_points", "expected [value, r, g, b], got an array of 3"},
      // opacity and colour
      {"OpacityTwo", withWidget("{\"shape\": \"box\", \"values\": [0, 1],\n     \"opacity\": 2}"),
       "/widgets/0/opacity", "\"opacity\"", "must be in [0, 1], got 2"},
      {"ColourOfTwoNumbers",
       withWidget("{\"shape\": \"box\", \"values\": [0, 1],\n     \"color\": [1, 0]}"),
       "/widgets/0/color", "\"color\"", "expected 3 numbers, got 2"},
      {"ColourComponentAboveOne",
       withWidget("{\"shape\": \"box\", \"values\": [0, 1],\n     \"color\": [1, 1.5, 0]}"),
       "/widgets/0/color/1", "\"color\"", "must be in [0, 1], got 1.5"},
      // axes
      {"TwoDWidgetWithoutAxes",
       withWidget("{\"shape\": \"ellipse\", \"centre\": [0, 0], \"radii\": [1, 1]}"),
       "/widgets/0", "ellipse", "widget needs 'axes'"},  // (reads "a ellipse")
      {"AxesValueOnAnEllipse",
       withWidget("{\"shape\": \"ellipse\", \"centre\": [0, 0], \"radii\": [1, 1],\n"
                  "     \"axes\": \"value\"}"),
       "/widgets/0/axes", "\"axes\"",
       "a 2D widget's axes are 'value-gradient' or 'two-channels', got 'value'"},
      {"UnknownAxes",
       withWidget("{\"shape\": \"rectangle\", \"x\": [0, 1], \"y\": [0, 1],\n"
                  "     \"axes\": \"gradient\"}"),
       "/widgets/0/axes", "\"axes\"", "got 'gradient'"},
      {"MixedAxes",
       withWidgets({"{\"shape\": \"ellipse\", \"axes\": \"value-gradient\", \"centre\": [0, 0], "
                    "\"radii\": [1, 1]}",
                    "{\"shape\": \"rectangle\", \"axes\": \"two-channels\", \"x\": [0, 1], "
                    "\"y\": [0, 1]}"}),
       "", "{", "mixes 2D widgets over value-gradient and over two-channels"},
      // role, label, z, enabled
      {"ClassifierWithoutLabel",
       withWidget("{\"shape\": \"box\", \"values\": [0, 1], \"role\": \"classifier\"}"),
       "/widgets/0", "classifier", "a classifier widget needs a 'label'"},
      {"UnknownRole",
       withWidget("{\"shape\": \"box\", \"values\": [0, 1],\n     \"role\": \"visaul\"}"),
       "/widgets/0/role", "visaul", "unknown role 'visaul' (known: visual, classifier)"},
      {"EmptyLabel", withWidget("{\"shape\": \"box\", \"values\": [0, 1],\n     \"label\": \"\"}"),
       "/widgets/0/label", "\"label\"", "must not be empty"},
      {"ZFraction", withWidget("{\"shape\": \"box\", \"values\": [0, 1],\n     \"z\": 1.5}"),
       "/widgets/0/z", "\"z\"", "expected an integer, got 1.5"},
      {"EnabledNotBool",
       withWidget("{\"shape\": \"box\", \"values\": [0, 1],\n     \"enabled\": \"no\"}"),
       "/widgets/0/enabled", "\"enabled\"", "expected true or false, got string \"no\""},
      // the widget list
      {"EmptyWidgets", "{\n  \"version\": 1,\n  \"widgets\": []\n}\n", "/widgets", "\"widgets\"",
       "expected a non-empty array of widgets, got an array of 0"},
      {"WidgetsNotAnArray", "{\n  \"version\": 1,\n  \"widgets\": {}\n}\n", "/widgets",
       "\"widgets\"", "expected a non-empty array of widgets, got an object"},
      {"WidgetNotAnObject", withWidget("3"), "/widgets/0", "    3",
       "expected an object, got number 3"},
      {"SecondWidgetNamesItsOwnLine",
       withWidgets({kBox, "{\"shape\": \"box\", \"values\": [9, 8]}"}), "/widgets/1", "[9, 8]",
       "box: lo > hi (inverted)"},
      // what the document defines
      {"BothWidgetsAndPreset", withWidgets({kBox}, "  \"preset\": \"ramp\",\n"), "", "{",
       "give only one of 'widgets', 'points' and 'preset'"},
      {"NeitherWidgetsNorPreset", "{\n  \"version\": 1,\n  \"name\": \"empty\"\n}\n", "", "{",
       "needs 'widgets', 'points' or 'preset'"},
      {"UnknownPresetWithSuggestion", "{\n  \"version\": 1,\n  \"preset\": \"ct-boen\"\n}\n",
       "/preset", "ct-boen",
       "unknown preset 'ct-boen' (did you mean 'ct-bone'?) (known: ct-bone, ct-soft-tissue, "
       "ct-lung, ct-vessels, ct-skin, mr-default, ramp)"},
      {"PresetWithCombine",
       "{\n  \"version\": 1,\n  \"preset\": \"ramp\",\n  \"combine\": \"additive\"\n}\n",
       "/combine", "\"combine\"", "a preset brings its own combination rule"},
      {"UnknownCombine", withWidgets({kBox}, "  \"combine\": \"maximum\",\n"), "/combine",
       "maximum", "unknown combination 'maximum'"},
      {"UnitDistanceZero", withWidgets({kBox}, "  \"opacity_unit_distance\": 0,\n"),
       "/opacity_unit_distance", "opacity_unit", "must be in (0, 10000], got 0"},
      {"LegacyPointsDecreasing",
       "{\n  \"version\": 1,\n  \"points\": [\n    [500, 0, 0, 0, 0],\n"
       "    [300, 0, 0, 0, 1]\n  ]\n}\n",
       "/points/1/0", "[300", "control point values must not decrease (300 after 500)"},
  };
}

class TfFileErrors : public ::testing::TestWithParam<BadTf> {};

TEST_P(TfFileErrors, NameSourceLinePointerAndProblem) {
  const BadTf& c = GetParam();
  const int line = test::lineOf(c.text, c.lineMarker);
  ASSERT_GT(line, 0) << "marker '" << c.lineMarker << "' not in the text";
  try {
    (void)parseTransferFunction(c.text, "bad-tf.json");
    FAIL() << "no error for:\n" << c.text;
  } catch (const JsonError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.file(), "bad-tf.json");
    EXPECT_EQ(e.line(), line) << m << "\n" << c.text;
    EXPECT_EQ(e.pointer(), c.pointer) << m;
    const std::string prefix = "bad-tf.json:" + std::to_string(line) + ": " +
                               (c.pointer.empty() ? "" : c.pointer + ": ");
    EXPECT_EQ(m.rfind(prefix, 0), 0u) << m;
    EXPECT_HAS(m, c.fragment);
  }
}

INSTANTIATE_TEST_SUITE_P(TfFile, TfFileErrors, ::testing::ValuesIn(badDocuments()),
                         [](const auto& param) { return std::string(param.param.name); });

// Syntax errors carry a column too: "<source>:<line>:<column>: invalid JSON: ...".
void expectSyntaxError(const std::string& text, int line, int firstColumn, int lastColumn,
                       const std::string& fragment) {
  try {
    (void)parseTransferFunction(text, "syntax.json");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const JsonError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.file(), "syntax.json");
    EXPECT_EQ(e.line(), line) << m;
    EXPECT_GE(e.column(), firstColumn) << m;
    EXPECT_LE(e.column(), lastColumn) << m;
    EXPECT_EQ(e.pointer(), "");
    const std::string prefix = "syntax.json:" + std::to_string(line) + ":" +
                               std::to_string(e.column()) + ": invalid JSON: ";
    EXPECT_EQ(m.rfind(prefix, 0), 0u) << m;
    EXPECT_HAS(m, fragment);
    EXPECT_EQ(m.find("json.exception"), std::string::npos) << m;  // no library jargon
  }
}

TEST(TfFileSyntaxErrors, NaNLiteralIsInvalidJsonOnItsLine) {
  const std::string text =
      withWidget("{\"shape\": \"trapezoid\",\n     \"values\": [0, NaN, 20, 30]}");
  const int line = test::lineOf(text, "NaN");
  const std::string lineText = text.substr(text.find("     \"values\""));
  const int column = int(lineText.find("NaN")) + 1;
  expectSyntaxError(text, line, column, column + 2, "invalid literal");
  // Infinity likewise.
  const std::string inf = withWidget("{\"shape\": \"box\",\n     \"values\": [0, Infinity]}");
  const int infColumn = int(inf.substr(inf.find("     \"values\"")).find("Infinity")) + 1;
  expectSyntaxError(inf, test::lineOf(inf, "Infinity"), infColumn, infColumn + 7,
                    "invalid literal");
}

TEST(TfFileSyntaxErrors, MissingColonNamesLineAndColumn) {
  // `  "widgets" [`: the '[' at column 13 stands where ':' was expected.
  expectSyntaxError("{\n  \"version\": 1,\n  \"widgets\" [\n  ]\n}\n", 3, 13, 13, "expected ':'");
}

TEST(TfFileSyntaxErrors, EmptyTextAndTrailingCommas) {
  for (const char* text : {"", "  \n", "{\"version\": 1,}", "{\"version\": 1}\nx"}) {
    try {
      (void)parseTransferFunction(text, "s.json");
      ADD_FAILURE() << text;
    } catch (const JsonError& e) {
      EXPECT_HAS(e.what(), "invalid JSON");
      EXPECT_EQ(e.file(), "s.json");
    }
  }
}

}  // namespace
}  // namespace easel
