// Importers and exporters of other programs' transfer-function formats (tf/import/): ParaView
// colour-map JSON and 3D Slicer volume property (.vp) files. Known answers, round trips, and
// malformed files whose errors must name the file, the line and the fault.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "data/error.h"
#include "tf/import/paraview_colormap.h"
#include "tf/import/slicer_volume_property.h"
#include "tf/presets.h"
#include "tf/tf_file.h"
#include "tests/tf/tf_test_util.h"

namespace easel {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

using test::errorOf;

void expectColour(const glm::dvec4& got, const glm::dvec3& want, double tol, const char* where) {
  EXPECT_NEAR(got.r, want.r, tol) << where;
  EXPECT_NEAR(got.g, want.g, tol) << where;
  EXPECT_NEAR(got.b, want.b, tol) << where;
}

const Widget& onlyWidget(const TransferFunction& tf) {
  EXPECT_EQ(tf.widgets().size(), 1u);
  return tf.widgets().front();
}

void expectSamePoints(const TransferFunction& a, const TransferFunction& b) {
  const Widget& wa = onlyWidget(a);
  const Widget& wb = onlyWidget(b);
  EXPECT_EQ(wb.shape, WidgetShape::Points);
  ASSERT_EQ(wa.opacityPoints.size(), wb.opacityPoints.size());
  for (std::size_t i = 0; i < wa.opacityPoints.size(); ++i) {
    EXPECT_NEAR(wa.opacityPoints[i].value, wb.opacityPoints[i].value, 1e-12) << "opacity " << i;
    EXPECT_NEAR(wa.opacityPoints[i].opacity, wb.opacityPoints[i].opacity, 1e-12) << "opacity " << i;
  }
  ASSERT_EQ(wa.colourPoints.size(), wb.colourPoints.size());
  for (std::size_t i = 0; i < wa.colourPoints.size(); ++i) {
    EXPECT_NEAR(wa.colourPoints[i].value, wb.colourPoints[i].value, 1e-12) << "colour " << i;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(wa.colourPoints[i].rgb[c], wb.colourPoints[i].rgb[c], 1e-12) << "colour " << i;
  }
}

// A hand-built single Points function with awkward (non-short) decimals.
TransferFunction pointsFunction() {
  Widget w;
  w.shape = WidgetShape::Points;
  w.opacityPoints = {{-1000.0, 0.0}, {-99.123456789012, 0.0}, {150.5, 0.3333333333333333},
                     {150.5, 0.6},   {1234.987654321, 0.95},  {3071.0, 1.0}};
  w.colourPoints = {{-1000.0, {0.0, 0.0, 0.0}},
                    {0.1, {0.7294117647058823, 0.2549019607843137, 0.3019607843137255}},
                    {1234.987654321, {0.9058823529411765, 0.8156862745098039, 0.5529411764705883}},
                    {3071.0, {1.0, 1.0, 1.0}}};
  return TransferFunction(std::vector<Widget>{w}, CombineRule::MaxOpacity, "awkward points");
}

// A 1D function of ordinary widgets (sampled by the exporters).
TransferFunction widgetFunction() {
  Widget soft;
  soft.shape = WidgetShape::Trapezoid;
  soft.p = {-100.0, 0.0, 60.0, 120.0};
  soft.colour = {0.8, 0.4, 0.3};
  soft.opacity = 0.2;
  Widget bone;
  bone.shape = WidgetShape::Ramp;
  bone.p = {300.0, 900.0, 0.0, 0.0};
  bone.colour = {1.0, 0.95, 0.85};
  bone.opacity = 0.9;
  return TransferFunction(std::vector<Widget>{soft, bone}, CombineRule::MaxOpacity, "widgets");
}

TransferFunction twoDFunction() {
  Widget e;
  e.shape = WidgetShape::Ellipse;
  e.axes = WidgetAxes::ValueGradient;
  e.p = {300.0, 50.0, 100.0, 40.0};
  e.colour = {1.0, 1.0, 1.0};
  return TransferFunction(std::vector<Widget>{e}, CombineRule::MaxOpacity, "boundary");
}

// The lines of a text (without their '\n').
std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// ---------------------------------------------------------------------------------------------
// ParaView: reading

const char* kSimpleMap = R"([
  {
    "Name": "Simple",
    "ColorSpace": "RGB",
    "NanColor": [1, 1, 0],
    "Creator": "a test",
    "RGBPoints": [0, 0, 0, 0,
                  100, 1, 0.5, 0,
                  200, 1, 1, 1],
    "Points": [0, 0, 0.5, 0,
               100, 0.5, 0.5, 0,
               200, 1, 0.5, 0]
  }
]
)";

TEST(ParaViewImport, KnownAnswerAtAndBetweenPoints) {
  const TransferFunction tf = parseParaViewColorMap(kSimpleMap, "simple.json");
  EXPECT_EQ(tf.name(), "Simple");
  EXPECT_FALSE(tf.is2D());
  const Widget& w = onlyWidget(tf);
  EXPECT_EQ(w.shape, WidgetShape::Points);
  EXPECT_EQ(w.opacity, 1.0);
  EXPECT_EQ(w.opacityPoints.size(), 3u);
  EXPECT_EQ(w.colourPoints.size(), 3u);

  const glm::dvec4 at100 = tf.evaluate(100.0);
  expectColour(at100, {1.0, 0.5, 0.0}, 1e-12, "x = 100");
  EXPECT_NEAR(at100.a, 0.5, 1e-12);
  const glm::dvec4 at50 = tf.evaluate(50.0);
  expectColour(at50, {0.5, 0.25, 0.0}, 1e-12, "x = 50");
  EXPECT_NEAR(at50.a, 0.25, 1e-12);
  const glm::dvec4 at150 = tf.evaluate(150.0);
  expectColour(at150, {1.0, 0.75, 0.5}, 1e-12, "x = 150");
  EXPECT_NEAR(at150.a, 0.75, 1e-12);
  // Outside the points the ends hold (VTK's clamping).
  const glm::dvec4 above = tf.evaluate(500.0);
  expectColour(above, {1.0, 1.0, 1.0}, 1e-12, "x = 500");
  EXPECT_NEAR(above.a, 1.0, 1e-12);
  EXPECT_NEAR(tf.evaluate(-50.0).a, 0.0, 1e-12);
}

TEST(ParaViewImport, OneObjectWithoutArrayIsAccepted) {
  const TransferFunction tf = parseParaViewColorMap(
      R"({"Name": "Solo", "RGBPoints": [-1, 0, 0, 1, 1, 1, 0, 0],)"
      R"( "Points": [-1, 0.2, 0.5, 0, 1, 0.2, 0.5, 0]})",
      "solo.json");
  EXPECT_EQ(tf.name(), "Solo");
  expectColour(tf.evaluate(0.0), {0.5, 0.0, 0.5}, 1e-12, "x = 0");
  EXPECT_NEAR(tf.evaluate(0.0).a, 0.2, 1e-12);
}

TEST(ParaViewImport, WithoutPointsTheOpacityIsParaViewsDefaultRamp) {
  const TransferFunction tf = parseParaViewColorMap(
      R"([{"Name": "Colours only", "RGBPoints": [-1000, 0, 0, 0, 0, 1, 0, 0, 1000, 1, 1, 1]}])",
      "colours.json");
  EXPECT_NEAR(tf.evaluate(-1000.0).a, 0.0, 1e-12);
  EXPECT_NEAR(tf.evaluate(-500.0).a, 0.25, 1e-12);
  EXPECT_NEAR(tf.evaluate(0.0).a, 0.5, 1e-12);
  EXPECT_NEAR(tf.evaluate(1000.0).a, 1.0, 1e-12);
  // A single colour point: opacity 1 everywhere.
  const TransferFunction one =
      parseParaViewColorMap(R"([{"RGBPoints": [5, 0.2, 0.4, 0.6]}])", "dir/one-point.json");
  EXPECT_EQ(one.name(), "one-point");  // no Name: the file's stem
  EXPECT_NEAR(one.evaluate(-3.0).a, 1.0, 1e-12);
  expectColour(one.evaluate(99.0), {0.2, 0.4, 0.6}, 1e-12, "x = 99");
}

TEST(ParaViewImport, MidpointKneeAndSharpStepAreExact) {
  // Segment 0..100: sharpness 0, midpoint 0.25 (a knee: half-way value at x = 25).
  // Segment 100..200: sharpness 1, midpoint 0.5 (a step at x = 150).
  const TransferFunction tf = parseParaViewColorMap(
      R"([{"RGBPoints": [0, 1, 1, 1, 200, 1, 1, 1],
           "Points": [0, 0, 0.25, 0, 100, 0.5, 0.5, 1, 200, 1, 0.5, 0]}])",
      "knee.json");
  EXPECT_NEAR(tf.evaluate(25.0).a, 0.25, 1e-12);
  EXPECT_NEAR(tf.evaluate(12.5).a, 0.125, 1e-12);
  EXPECT_NEAR(tf.evaluate(62.5).a, 0.375, 1e-12);
  EXPECT_NEAR(tf.evaluate(149.0).a, 0.5, 1e-12);
  EXPECT_NEAR(tf.evaluate(150.0).a, 1.0, 1e-12);  // VTK: at or above the midpoint, the next value
  EXPECT_NEAR(tf.evaluate(151.0).a, 1.0, 1e-12);
}

TEST(ParaViewImport, SharpnessBetweenFollowsVtkPiecewiseFunction) {
  // vtkPiecewiseFunction's Hermite curve, midpoint 0.5 sharpness 0.5 over 0 -> 0.2 on [0, 1000]
  // (0.2 times the 0 -> 1 curve), and midpoint 0.3 sharpness 0.2 over 0.2 -> 0.8 on
  // [1000, 2000]: reference values computed from VTK's formula.
  const TransferFunction tf = parseParaViewColorMap(
      R"([{"RGBPoints": [0, 1, 1, 1, 2000, 1, 1, 1],
           "Points": [0, 0, 0.5, 0.5, 1000, 0.2, 0.3, 0.2, 2000, 0.8, 0.5, 0]}])",
      "curve.json");
  const struct {
    double x, a;
  } expected[] = {{100, 0.2 * 1.6001535967232006e-05},
                  {250, 0.2 * 0.003997325897216797},
                  {400, 0.2 * 0.0890540039623148},
                  {450, 0.2 * 0.2200094967682501},
                  {500, 0.2 * 0.5},
                  {550, 0.2 * 0.77999050323175},
                  {750, 0.2 * 0.9960026741027832},
                  {900, 0.2 * 0.9999839984640326},
                  {1100, 0.2090108215211096},
                  {1250, 0.3632155058060891},
                  {1450, 0.6658344234612232},
                  {1500, 0.7020355231194081},
                  {1750, 0.7888831268497069},
                  {1900, 0.7992995273012395}};
  for (const auto& e : expected) EXPECT_NEAR(tf.evaluate(e.x).a, e.a, 1e-3) << "x = " << e.x;
  // The nodes themselves are exact.
  EXPECT_EQ(tf.evaluate(1000.0).a, 0.2);
  EXPECT_EQ(tf.evaluate(2000.0).a, 0.8);
}

TEST(ParaViewImport, OffCentreMidpointWithSharpness) {
  // Falling 0.9 -> 0.1 on [0, 1000], midpoint 0.1, sharpness 0.9: steep just below x = 100.
  const TransferFunction tf = parseParaViewColorMap(
      R"([{"RGBPoints": [0, 1, 1, 1, 1000, 1, 1, 1],
           "Points": [0, 0.9, 0.1, 0.9, 1000, 0.1, 0.5, 0]}])",
      "falling.json");
  const struct {
    double x, a;
  } expected[] = {{10, 0.899999999996},      {40, 0.8999957997588448},   {70, 0.8984432778472453},
                  {90, 0.8280318774066315},  {95, 0.721103101839581},    {100, 0.5},
                  {105, 0.4686001535019798}, {120, 0.38473268015779355}, {200, 0.15826999205705317},
                  {500, 0.10011626208142993}};
  for (const auto& e : expected) EXPECT_NEAR(tf.evaluate(e.x).a, e.a, 1e-3) << "x = " << e.x;
}

TEST(ParaViewImport, HsvInterpolatesHueWithAndWithoutWrap) {
  // Red (h 0) to blue (h 2/3): without wrap the middle is green (h 1/3); with wrap the hue goes
  // the short way round through magenta (h 5/6).
  const std::string points = R"("RGBPoints": [0, 1, 0, 0, 1, 0, 0, 1])";
  const TransferFunction plain =
      parseParaViewColorMap("[{\"ColorSpace\": \"HSV\", " + points + "}]", "hsv.json");
  expectColour(plain.evaluate(0.5), {0.0, 1.0, 0.0}, 2e-3, "HSV, no wrap");
  const TransferFunction wrapped = parseParaViewColorMap(
      "[{\"ColorSpace\": \"HSV\", \"HSVWrap\": 1, " + points + "}]", "hsv.json");
  expectColour(wrapped.evaluate(0.5), {1.0, 0.0, 1.0}, 2e-3, "HSV, wrap");
  // The nodes are exact.
  expectColour(plain.evaluate(0.0), {1.0, 0.0, 0.0}, 0.0, "node 0");
  expectColour(plain.evaluate(1.0), {0.0, 0.0, 1.0}, 0.0, "node 1");
}

TEST(ParaViewImport, LabAndDivergingUseVtksColourMaths) {
  // Black to white through Lab: L* = 50 half-way, sRGB grey 0.4663.
  const TransferFunction lab = parseParaViewColorMap(
      R"([{"ColorSpace": "Lab", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1]}])", "lab.json");
  expectColour(lab.evaluate(0.5), glm::dvec3(0.4663), 2e-3, "Lab mid-grey");
  const TransferFunction ciede = parseParaViewColorMap(
      R"([{"ColorSpace": "Lab/CIEDE2000", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1]}])", "c.json");
  expectColour(ciede.evaluate(0.5), glm::dvec3(0.4663), 2e-3, "Lab/CIEDE2000 as Lab");
  // ParaView's "Cool to Warm" ends: Moreland's diverging map puts white of L* = 88 in the
  // middle, which is sRGB 0.865 (the 0.865003 of ParaView's three-point version).
  const TransferFunction warm = parseParaViewColorMap(
      R"([{"ColorSpace": "Diverging",
           "RGBPoints": [0, 0.231373, 0.298039, 0.752941, 1, 0.705882, 0.0156863, 0.14902]}])",
      "cool-to-warm.json");
  expectColour(warm.evaluate(0.5), glm::dvec3(0.865), 3e-3, "diverging middle");
  expectColour(warm.evaluate(0.0), {0.231373, 0.298039, 0.752941}, 0.0, "diverging end");
  // Not RGB-linear: RGB would give (0.468, 0.157, 0.451) at the middle.
  EXPECT_GT(warm.evaluate(0.5).g, 0.8);
}

TEST(ParaViewImport, StepHoldsEachNodesColourOverTheIntervalEndingAtIt) {
  const TransferFunction tf = parseParaViewColorMap(
      R"([{"ColorSpace": "Step", "RGBPoints": [0, 1, 0, 0, 10, 0, 1, 0, 20, 0, 0, 1]}])",
      "step.json");
  expectColour(tf.evaluate(-5.0), {1.0, 0.0, 0.0}, 0.0, "below");
  expectColour(tf.evaluate(5.0), {0.0, 1.0, 0.0}, 0.0, "(0, 10]");
  expectColour(tf.evaluate(10.0), {0.0, 1.0, 0.0}, 0.0, "at 10");
  expectColour(tf.evaluate(10.000001), {0.0, 0.0, 1.0}, 0.0, "just above 10");
  expectColour(tf.evaluate(0.0), {1.0, 0.0, 0.0}, 0.0, "at 0");
  expectColour(tf.evaluate(15.0), {0.0, 0.0, 1.0}, 0.0, "(10, 20]");
  expectColour(tf.evaluate(25.0), {0.0, 0.0, 1.0}, 0.0, "above");
}

TEST(ParaViewImport, LooksLikeTellsColourMapsApartAndNeverThrows) {
  EXPECT_TRUE(looksLikeParaViewColorMap(kSimpleMap));
  EXPECT_TRUE(looksLikeParaViewColorMap(R"({"RGBPoints": [0, 0, 0, 0]})"));
  EXPECT_TRUE(looksLikeParaViewColorMap(R"([{"Name": "labels", "IndexedColors": [1, 0, 0]}])"));
  EXPECT_TRUE(looksLikeParaViewColorMap(R"([{"Name": "no points", "ColorSpace": "RGB"}])"));
  EXPECT_FALSE(looksLikeParaViewColorMap(transferFunctionToJson(pointsFunction())));
  EXPECT_FALSE(looksLikeParaViewColorMap(R"({"version": 1, "preset": "ct-bone"})"));
  EXPECT_FALSE(looksLikeParaViewColorMap(""));
  EXPECT_FALSE(looksLikeParaViewColorMap("[]"));
  EXPECT_FALSE(looksLikeParaViewColorMap("5"));
  EXPECT_FALSE(looksLikeParaViewColorMap("[{\"RGBPoints\": [0, 0, 0, 0]"));  // truncated
  EXPECT_FALSE(looksLikeParaViewColorMap("1\n1\n0.9\n"));
  EXPECT_FALSE(looksLikeParaViewColorMap("[1e999]"));
  EXPECT_FALSE(looksLikeParaViewColorMap(std::string(5000, '[') + std::string(5000, ']')));
  EXPECT_FALSE(looksLikeParaViewColorMap(std::string("\xff\xfe garbage", 10)));
}

// ---------------------------------------------------------------------------------------------
// ParaView: malformed files

struct BadFile {
  const char* name;
  std::string text;
  std::vector<std::string> fragments;  // all must appear in the message
};
void PrintTo(const BadFile& c, std::ostream* os) { *os << c.name; }

class ParaViewErrors : public ::testing::TestWithParam<BadFile> {};

TEST_P(ParaViewErrors, NameTheFileTheLineAndTheFault) {
  const BadFile& c = GetParam();
  const std::string m = errorOf([&] { parseParaViewColorMap(c.text, "cmap.json"); });
  EXPECT_HAS(m, "cmap.json:");
  for (const std::string& f : c.fragments) EXPECT_HAS(m, f);
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, ParaViewErrors,
    ::testing::Values(
        BadFile{"Empty", "", {"cmap.json:1", "invalid JSON"}},
        BadFile{"NotJson", "[{\"RGBPoints\": [0, 0, 0, 0],}]", {"invalid JSON"}},
        BadFile{"NanToken", "[{\"RGBPoints\": [0, NaN, 0, 0]}]", {"cmap.json:1:", "invalid JSON"}},
        BadFile{"NotAnArray", "5", {"cmap.json:1: ", "expected a ParaView colour map", "number 5"}},
        BadFile{"StringRoot", "\"cool to warm\"", {"expected a ParaView colour map", "string"}},
        BadFile{"EmptyArray", "[]", {"empty array", "no colour maps"}},
        BadFile{"ArrayOfNumbers", "[5, 6]", {"/0: expected a colour-map object", "number 5"}},
        BadFile{"MissingRGBPoints",
                "[\n  {\n    \"Name\": \"x\",\n    \"ColorSpace\": \"RGB\"\n  }\n]",
                {"cmap.json:2: /0: missing \"RGBPoints\""}},
        BadFile{"CategoricalOnly",
                "[\n  {\n    \"Name\": \"labels\",\n    \"IndexedColors\": [1, 0, 0, 0, 1, 0],\n"
                "    \"Annotations\": [\"0\", \"a\", \"1\", \"b\"]\n  }\n]",
                {"cmap.json:2: /0:", "categorical colour maps are not transfer functions"}},
        BadFile{"RGBPointsOfSeven",
                "[\n  {\n    \"RGBPoints\": [0, 0, 0, 0,\n                  1, 1, 1]\n  }\n]",
                {"cmap.json:3: /0/RGBPoints: has 7 numbers, not a multiple of 4"}},
        BadFile{"RGBPointsEmpty", "[{\"RGBPoints\": []}]", {"/0/RGBPoints: is empty"}},
        BadFile{"RGBPointsNotArray",
                "[{\"RGBPoints\": 3}]",
                {"/0/RGBPoints: expected a flat array of numbers", "number 3"}},
        BadFile{"StringInRGBPoints",
                "[\n  {\n    \"Name\": \"bad\",\n    \"RGBPoints\": [\n      0, 0, 0, 0,\n"
                "      10, 1, 1, 1,\n      \"x\", 1, 1, 1\n    ]\n  }\n]",
                {"cmap.json:7: /0/RGBPoints/8: expected a number, got string \"x\""}},
        BadFile{"DecreasingX",
                "[{\"RGBPoints\": [0, 0, 0, 0,\n 10, 1, 1, 1,\n 5, 1, 1, 1]}]",
                {"cmap.json:3: /0/RGBPoints/8:", "x of point 2 is 5", "must not decrease"}},
        BadFile{"ColourAboveOne",
                "[{\"RGBPoints\": [0, 1.5, 0, 0]}]",
                {"/0/RGBPoints/1: must be in [0, 1], got 1.5"}},
        BadFile{"OpacityAboveOne",
                "[{\"RGBPoints\": [0, 0, 0, 0],\n  \"Points\": [0, 0, 0.5, 0,\n 1, 1.5, 0.5, 0]}]",
                {"cmap.json:3: /0/Points/5: must be in [0, 1], got 1.5"}},
        BadFile{"PointsOfSix",
                "[{\"RGBPoints\": [0, 0, 0, 0], \"Points\": [0, 0, 0.5, 0, 1, 1]}]",
                {"/0/Points: has 6 numbers, not a multiple of 4"}},
        BadFile{"SharpnessAboveOne",
                "[{\"RGBPoints\": [0, 0, 0, 0], \"Points\": [0, 0, 0.5, 2, 1, 1, 0.5, 0]}]",
                {"/0/Points/3: must be in [0, 1], got 2"}},
        BadFile{"PointsDecreasing",
                "[{\"RGBPoints\": [0, 0, 0, 0], \"Points\": [5, 0, 0.5, 0, 1, 1, 0.5, 0]}]",
                {"/0/Points/4:", "x of point 1 is 1", "must not decrease"}},
        BadFile{"UnknownColourSpace",
                "[{\"ColorSpace\": \"Lub\", \"RGBPoints\": [0, 0, 0, 0]}]",
                {"/0/ColorSpace: unknown colour space \"Lub\"", "did you mean 'Lab'", "Diverging"}},
        BadFile{"LogScale",
                "[{\"UseLogScale\": 1, \"RGBPoints\": [1, 0, 0, 0, 10, 1, 1, 1]}]",
                {"/0/UseLogScale: logarithmic colour maps are not supported"}},
        BadFile{"NameNotString",
                "[{\"Name\": 5, \"RGBPoints\": [0, 0, 0, 0]}]",
                {"/0/Name: expected a string"}},
        BadFile{"DuplicateKey",
                "[{\"RGBPoints\": [0, 0, 0, 0],\n \"RGBPoints\": [1, 1, 1, 1]}]",
                {"cmap.json:2:", "duplicate key"}},
        BadFile{"HugeNumber", "[{\"RGBPoints\": [1e999, 0, 0, 0]}]", {"out of range"}},
        BadFile{"ValueBeyondLimit",
                "[{\"RGBPoints\": [1e12, 0, 0, 0]}]",
                {"/0/RGBPoints/0: must be in"}}),
    [](const ::testing::TestParamInfo<BadFile>& p) { return std::string(p.param.name); });

// ---------------------------------------------------------------------------------------------
// ParaView: writing

TEST(ParaViewExport, PointsRoundTripExactly) {
  const TransferFunction tf = pointsFunction();
  const std::string json = paraViewColorMapJson(tf);
  EXPECT_TRUE(looksLikeParaViewColorMap(json));
  const TransferFunction back = parseParaViewColorMap(json, "out.json");
  EXPECT_EQ(back.name(), "awkward points");
  expectSamePoints(tf, back);
  // And an imported map, written and read again.
  const TransferFunction imported = parseParaViewColorMap(kSimpleMap, "simple.json");
  expectSamePoints(imported, parseParaViewColorMap(paraViewColorMapJson(imported), "again.json"));
}

TEST(ParaViewExport, WritesTheFormatParaViewReads) {
  const nlohmann::json j = nlohmann::json::parse(paraViewColorMapJson(pointsFunction()));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["Name"], "awkward points");
  EXPECT_EQ(j[0]["ColorSpace"], "RGB");
  EXPECT_EQ(j[0]["RGBPoints"].size(), 4u * 4u);
  ASSERT_EQ(j[0]["Points"].size(), 6u * 4u);
  for (std::size_t i = 0; i < 6; ++i) {  // midpoint 0.5, sharpness 0: piecewise linear
    EXPECT_EQ(j[0]["Points"][4 * i + 2], 0.5);
    EXPECT_EQ(j[0]["Points"][4 * i + 3], 0.0);
  }
}

TEST(ParaViewExport, WidgetFunctionsAreSampledAtTheTablesEntries) {
  const TransferFunction tf = widgetFunction();
  const TransferFunction back = parseParaViewColorMap(paraViewColorMapJson(tf), "w.json");
  EXPECT_EQ(back.name(), "widgets");
  const TfLut lut = tf.bake(256);
  for (int i = 0; i <= 1000; ++i) {
    const double x = lut.lo + (lut.hi - lut.lo) * i / 1000.0;
    const glm::dvec4 want = lut.sample(x), got = back.evaluate(x);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], 1e-6) << "x = " << x << " c " << c;
  }
  // Collinear samples are dropped: the constant colour runs need few points.
  EXPECT_LT(onlyWidget(back).colourPoints.size(), 256u);
}

TEST(ParaViewExport, PresetsExport) {
  for (const std::string& name : presetNames()) {
    const TransferFunction tf = presetTransferFunction(name);
    if (tf.is2D()) continue;
    const TransferFunction back = parseParaViewColorMap(paraViewColorMapJson(tf), name + ".json");
    const TfLut lut = tf.bake(256);
    for (int i = 0; i <= 200; ++i) {
      const double x = lut.lo + (lut.hi - lut.lo) * i / 200.0;
      EXPECT_NEAR(back.evaluate(x).a, lut.sample(x).a, 1e-6) << name << " x = " << x;
    }
  }
}

TEST(ParaViewExport, TwoDimensionalFunctionsAreRefused) {
  const std::string m = errorOf([] { paraViewColorMapJson(twoDFunction()); });
  EXPECT_HAS(m, "'boundary' is 2D");
  EXPECT_HAS(m, "value-gradient");
  EXPECT_HAS(m, "ParaView colour map");
}

// ---------------------------------------------------------------------------------------------
// Slicer: reading

// Slicer's "CT-Bone" preset (Modules/Loadable/VolumeRendering/Resources/presets.xml) as
// vtkMRMLVolumePropertyStorageNode writes it: interpolation, shade, diffuse, ambient, specular,
// specular power, scalar opacity, gradient opacity, colour.
const char* kCtBone =
    "1\n"
    "1\n"
    "0.9\n"
    "0.1\n"
    "0.2\n"
    "10\n"
    "8 -3024 0 -16.4458 0 641.385 0.715686 3071 0.705882\n"
    "4 0 1 255 1\n"
    "16 -3024 0 0 0 -16.4458 0.729412 0.254902 0.301961 641.385 0.905882 0.815686 0.552941 "
    "3071 1 1 1\n";

TEST(SlicerImport, CtBonePresetKnownAnswer) {
  const TransferFunction tf = parseSlicerVolumeProperty(kCtBone, "/presets/CT-Bone.vp");
  EXPECT_EQ(tf.name(), "CT-Bone");
  const Widget& w = onlyWidget(tf);
  EXPECT_EQ(w.shape, WidgetShape::Points);
  ASSERT_EQ(w.opacityPoints.size(), 4u);
  ASSERT_EQ(w.colourPoints.size(), 4u);
  EXPECT_EQ(w.opacityPoints[2].value, 641.385);
  EXPECT_EQ(w.opacityPoints[2].opacity, 0.715686);

  EXPECT_EQ(tf.evaluate(-3024.0).a, 0.0);
  EXPECT_EQ(tf.evaluate(-500.0).a, 0.0);
  const glm::dvec4 node = tf.evaluate(641.385);
  expectColour(node, {0.905882, 0.815686, 0.552941}, 1e-12, "node");
  EXPECT_NEAR(node.a, 0.715686, 1e-12);
  // Half-way between -16.4458 and 641.385.
  const double mid = 0.5 * (-16.4458 + 641.385);
  const glm::dvec4 m = tf.evaluate(mid);
  EXPECT_NEAR(m.a, 0.5 * 0.715686, 1e-12);
  expectColour(
      m, {0.5 * (0.729412 + 0.905882), 0.5 * (0.254902 + 0.815686), 0.5 * (0.301961 + 0.552941)},
      1e-12, "mid");
  EXPECT_NEAR(tf.evaluate(5000.0).a, 0.705882, 1e-12);  // clamped above the last point
}

TEST(SlicerImport, RepeatedValuesAreStepsAndLayoutIsForgiving) {
  // Slicer's "DTI-FA-Brain" repeats values (0 0 0 0; 0.995 three times), written with CRLF line
  // ends, tabs and trailing blanks, a byte-order mark, and extra blank lines at the end.
  const std::string text =
      "\xEF\xBB\xBF"
      "1\r\n1\r\n0.9\r\n0.3\r\n0.5\r\n40\r\n"
      "16\t0 0 0 0 0.3501 0.0158 0.49379 0.7619 0.6419 1 0.9920 1 0.9950 0 0.9950 0  \r\n"
      "4 0 1 0.9950 1\r\n"
      "28 0 1 0 0 0 1 0 0 0.24974 0.4941 1 0 0.49949 0 0.9882 1 0.7492 0.51764 0 1 0.9950 1 0 "
      "0 0.9950 1 0 0\r\n\r\n\r\n";
  const TransferFunction tf = parseSlicerVolumeProperty(text, "DTI-FA-Brain.vp");
  EXPECT_EQ(tf.name(), "DTI-FA-Brain");
  EXPECT_NEAR(tf.evaluate(0.992).a, 1.0, 1e-12);
  EXPECT_NEAR(tf.evaluate(0.995).a, 0.0, 1e-12);  // the step down at 0.995
  EXPECT_NEAR(tf.evaluate(0.9949).a, 1.0 - (0.9949 - 0.992) / (0.995 - 0.992), 1e-9);
}

class SlicerErrors : public ::testing::TestWithParam<BadFile> {};

TEST_P(SlicerErrors, NameTheFileTheLineAndTheFault) {
  const BadFile& c = GetParam();
  const std::string m = errorOf([&] { parseSlicerVolumeProperty(c.text, "ct.vp"); });
  EXPECT_HAS(m, "ct.vp:");
  for (const std::string& f : c.fragments) EXPECT_HAS(m, f);
}

// kCtBone with line `n` (1-based) replaced.
std::string ctBoneWith(int n, const std::string& line) {
  std::vector<std::string> lines = linesOf(kCtBone);
  lines[std::size_t(n - 1)] = line;
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}
// kCtBone cut after `chars` characters.
std::string ctBoneCut(std::size_t chars) { return std::string(kCtBone).substr(0, chars); }

const std::string kColourLine =
    "16 -3024 0 0 0 -16.4458 0.729412 0.254902 0.301961 641.385 0.905882 0.815686 0.552941 "
    "3071 1 1 1";

INSTANTIATE_TEST_SUITE_P(
    Malformed, SlicerErrors,
    ::testing::Values(
        BadFile{"Empty", "", {"ct.vp:1: empty file"}},
        BadFile{"OnlyBlanks", " \n\t\n  \n", {"ct.vp:1: empty file"}},
        BadFile{
            "NotAVpFile", "hello world\n", {"ct.vp:1: not a transfer-function file", "'hello'"}},
        BadFile{"TruncatedInTheColourFunction",
                ctBoneCut(std::string(kCtBone).find(" 0.815686")),
                {"ct.vp:9: the file ends after 10 values of the colour function (expected 16)"}},
        BadFile{"TruncatedAfterScalarOpacity",
                ctBoneCut(std::string(kCtBone).find("4 0 1 255")),
                {"ct.vp:7: the file ends after line 7 (the scalar opacity function)",
                 "line 8 should hold the gradient opacity function"}},
        BadFile{"TruncatedInTheHeader",
                "1\n1\n0.9\n",
                {"ct.vp:3: the file ends after line 3 (the diffuse coefficient)",
                 "line 4 should hold the ambient coefficient"}},
        BadFile{"CountBelowValues",
                ctBoneWith(7, "6 -3024 0 -16.4458 0 641.385 0.715686 3071 0.705882"),
                {"ct.vp:7: scalar opacity function: the line holds 8 values but its count says 6"}},
        BadFile{
            "CountAboveValues",
            ctBoneWith(7, "10 -3024 0 -16.4458 0 641.385 0.715686 3071 0.705882"),
            {"ct.vp:7: scalar opacity function: the line holds 8 values but its count says 10"}},
        BadFile{"CountNotMultiple",
                ctBoneWith(9, "15" + kColourLine.substr(2)),
                {"ct.vp:9: colour function: the count 15 is not a multiple of 4"}},
        BadFile{"CountNotANumber",
                ctBoneWith(8, "four 0 1 255 1"),
                {"ct.vp:8: gradient opacity function count: expected a number, got 'four'"}},
        BadFile{"CountNegative",
                ctBoneWith(8, "-4 0 1 255 1"),
                {"ct.vp:8: gradient opacity function: the count '-4' is not a whole number"}},
        BadFile{"NanToken",
                ctBoneWith(7, "8 -3024 0 -16.4458 nan 641.385 0.715686 3071 0.705882"),
                {"ct.vp:7: scalar opacity function, value 4 of 8: expected a finite number, got "
                 "'nan'"}},
        BadFile{"InfToken",
                ctBoneWith(9, "16 -inf" + kColourLine.substr(8)),
                {"ct.vp:9: colour function, value 1 of 16: expected a finite number, got '-inf'"}},
        BadFile{"HugeNumber",
                ctBoneWith(7, "8 -3024 0 -16.4458 0 1e999 0.715686 3071 0.705882"),
                {"ct.vp:7: scalar opacity function, value 5 of 8: '1e999' is out of range"}},
        BadFile{
            "GarbageToken",
            ctBoneWith(7, "8 -3024 0 -16.4458 0 641.385x 0.715686 3071 0.705882"),
            {"ct.vp:7: scalar opacity function, value 5 of 8: expected a number, got '641.385x'"}},
        BadFile{"OpacityAboveOne",
                ctBoneWith(7, "8 -3024 0 -16.4458 0 641.385 1.5 3071 0.705882"),
                {"ct.vp:7: scalar opacity function, point 3 of 4 (x = 641.385): opacity 1.5 is "
                 "outside [0, 1]"}},
        BadFile{
            "ColourAboveOne",
            ctBoneWith(9, "8 -3024 0 0 0 3071 1 1.25 1"),
            {"ct.vp:9: colour function, point 2 of 2 (x = 3071): green 1.25 is outside [0, 1]"}},
        BadFile{"DecreasingX",
                ctBoneWith(7, "8 -3024 0 641.385 0 -16.4458 0.715686 3071 0.705882"),
                {"ct.vp:7: scalar opacity function, point 3 of 4 (x = -16.4458): x is below the "
                 "previous point's 641.385; values must not decrease"}},
        BadFile{
            "GradientOpacityBad",
            ctBoneWith(8, "4 0 1 255 2"),
            {"ct.vp:8: gradient opacity function, point 2 of 2 (x = 255): opacity 2 is outside"}},
        BadFile{"EmptyScalarOpacity",
                ctBoneWith(7, "0"),
                {"ct.vp:7: scalar opacity function is empty (count 0)"}},
        BadFile{"BlankScalarOpacityLine",
                ctBoneWith(7, "  "),
                {"ct.vp:7: line 7 (the scalar opacity function) is blank"}},
        BadFile{"BlankColourLine",
                ctBoneWith(9, "   ") + "\n\n",
                {"ct.vp:8: the file ends after line 8 (the gradient opacity function)",
                 "line 9 should hold the colour function"}},
        BadFile{"TwoNumbersInTheHeader",
                ctBoneWith(3, "0.9 0.1"),
                {"ct.vp:3: line 3 (diffuse coefficient): expected one number, got 2 values"}},
        BadFile{"ShadeTwo",
                ctBoneWith(2, "2"),
                {"ct.vp:2: line 2 (shade flag): must be in [0, 1], got 2"}},
        BadFile{"InterpolationFraction",
                ctBoneWith(1, "1.5"),
                {"ct.vp:1: line 1 (interpolation type): expected a whole number, got '1.5'"}},
        BadFile{"AllOnOneLine",
                "1 1 0.9 0.1 0.2 10 8 -3024 0 -16 0 641 0.7 3071 0.7",
                {"ct.vp:1: line 1 (interpolation type): expected one number"}}),
    [](const ::testing::TestParamInfo<BadFile>& p) { return std::string(p.param.name); });

// ---------------------------------------------------------------------------------------------
// Slicer: writing

TEST(SlicerExport, PointsRoundTripExactly) {
  const TransferFunction tf = pointsFunction();
  const std::string text = slicerVolumePropertyText(tf);
  expectSamePoints(tf, parseSlicerVolumeProperty(text, "out.vp"));
  const TransferFunction bone = parseSlicerVolumeProperty(kCtBone, "CT-Bone.vp");
  expectSamePoints(bone, parseSlicerVolumeProperty(slicerVolumePropertyText(bone), "again.vp"));
}

TEST(SlicerExport, WritesSlicersNineLines) {
  const std::vector<std::string> lines =
      linesOf(slicerVolumePropertyText(parseSlicerVolumeProperty(kCtBone, "CT-Bone.vp")));
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[0], "1");     // linear interpolation
  EXPECT_EQ(lines[1], "1");     // shade
  EXPECT_EQ(lines[2], "0.7");   // diffuse (before ambient, as Slicer orders them)
  EXPECT_EQ(lines[3], "0.3");   // ambient
  EXPECT_EQ(lines[4], "0.25");  // specular
  EXPECT_EQ(lines[5], "24");    // specular power
  EXPECT_EQ(lines[6], "8 -3024 0 -16.4458 0 641.385 0.715686 3071 0.705882");
  EXPECT_EQ(lines[7], "4 0 1 255 1");
  EXPECT_EQ(lines[8], kColourLine);
}

TEST(SlicerExport, WidgetFunctionsAreSampledAndFitSlicersLines) {
  const TransferFunction tf = widgetFunction();
  const std::string text = slicerVolumePropertyText(tf);
  for (const std::string& l : linesOf(text)) EXPECT_LE(l.size(), 1023u);
  const TransferFunction back = parseSlicerVolumeProperty(text, "widgets.vp");
  const TfLut lut = tf.bake(256);
  for (int i = 0; i <= 1000; ++i) {
    const double x = lut.lo + (lut.hi - lut.lo) * i / 1000.0;
    const glm::dvec4 want = lut.sample(x), got = back.evaluate(x);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], 1e-5) << "x = " << x << " c " << c;
  }
}

TEST(SlicerExport, LongFunctionsAreThinnedToFitSlicersLines) {
  // 2000 points of a smooth curve: far beyond 1023 characters when written exactly.
  Widget w;
  w.shape = WidgetShape::Points;
  for (int i = 0; i < 2000; ++i) {
    const double x = -1000.0 + i * 1.2345678901;
    const double t = i / 1999.0;
    w.opacityPoints.push_back({x, 0.5 - 0.5 * std::cos(3.0 * t)});
    w.colourPoints.push_back({x, {t, t * t, 1.0 - t}});
  }
  const TransferFunction tf(std::vector<Widget>{w}, CombineRule::MaxOpacity, "long");
  const std::string text = slicerVolumePropertyText(tf);
  for (const std::string& l : linesOf(text)) EXPECT_LE(l.size(), 1023u);
  const TransferFunction back = parseSlicerVolumeProperty(text, "long.vp");
  for (int i = 0; i <= 500; ++i) {
    const double x = -1000.0 + 1999 * 1.2345678901 * i / 500.0;
    const glm::dvec4 want = tf.evaluate(x), got = back.evaluate(x);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], 0.01) << "x = " << x << " c " << c;
  }
}

TEST(SlicerExport, PresetsExportWithinSlicersLines) {
  for (const std::string& name : presetNames()) {
    const TransferFunction tf = presetTransferFunction(name);
    if (tf.is2D()) continue;
    const std::string text = slicerVolumePropertyText(tf);
    for (const std::string& l : linesOf(text)) EXPECT_LE(l.size(), 1023u) << name;
    const TransferFunction back = parseSlicerVolumeProperty(text, name + ".vp");
    const TfLut lut = tf.bake(256);
    for (int i = 0; i <= 200; ++i) {
      const double x = lut.lo + (lut.hi - lut.lo) * i / 200.0;
      EXPECT_NEAR(back.evaluate(x).a, lut.sample(x).a, 0.02) << name << " x = " << x;
    }
  }
}

TEST(SlicerExport, TwoDimensionalFunctionsAreRefused) {
  const std::string m = errorOf([] { slicerVolumePropertyText(twoDFunction()); });
  EXPECT_HAS(m, "'boundary' is 2D");
  EXPECT_HAS(m, "Slicer volume property");
}

// ---------------------------------------------------------------------------------------------
// Through loadTransferFunction, which tells the formats apart by content

class ImportFiles : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    static std::atomic<int> counter{0};
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() /
        ("easel_import_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(dir);
    dirs_.push_back(dir);
    const std::filesystem::path p = dir / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  void TearDown() override {
    std::error_code ec;
    for (const auto& d : dirs_) std::filesystem::remove_all(d, ec);
  }

 private:
  std::vector<std::filesystem::path> dirs_;
};

TEST_F(ImportFiles, LoadsSlicerVolumeProperties) {
  const auto p = write("CT-Bone.vp", kCtBone);
  const TransferFunction tf = loadTransferFunction(p);
  EXPECT_EQ(tf.name(), "CT-Bone");
  expectSamePoints(parseSlicerVolumeProperty(kCtBone, "x.vp"), tf);
}

TEST_F(ImportFiles, LoadsParaViewColourMaps) {
  const auto p = write("simple.json", kSimpleMap);
  const TransferFunction tf = loadTransferFunction(p);
  EXPECT_EQ(tf.name(), "Simple");
  EXPECT_NEAR(tf.evaluate(150.0).a, 0.75, 1e-12);
}

TEST_F(ImportFiles, ExportedFilesLoadBack) {
  const TransferFunction tf = pointsFunction();
  expectSamePoints(tf, loadTransferFunction(write("a.json", paraViewColorMapJson(tf))));
  expectSamePoints(tf, loadTransferFunction(write("a.vp", slicerVolumePropertyText(tf))));
  // Easel's own format still goes to Easel's reader.
  expectSamePoints(tf, loadTransferFunction(write("a.tf.json", transferFunctionToJson(tf))));
}

TEST_F(ImportFiles, ErrorsNameThePath) {
  const auto vp = write("cut.vp", ctBoneCut(std::string(kCtBone).find(" 0.815686")));
  std::string m = errorOf([&] { loadTransferFunction(vp); });
  EXPECT_HAS(m, vp.string() + ":9: the file ends after 10 values of the colour function");

  const auto labels = write("labels.json", R"([{"Name": "labels", "IndexedColors": [1, 0, 0]}])");
  m = errorOf([&] { loadTransferFunction(labels); });
  EXPECT_HAS(m, labels.string() + ":1: /0:");
  EXPECT_HAS(m, "categorical colour maps are not transfer functions");

  const auto noPoints =
      write("nopoints.json", "[\n  {\"Name\": \"x\", \"ColorSpace\": \"Lab\"}\n]\n");
  m = errorOf([&] { loadTransferFunction(noPoints); });
  EXPECT_HAS(m, noPoints.string() + ":2: /0: missing \"RGBPoints\"");

  const auto empty = write("empty.vp", "");
  m = errorOf([&] { loadTransferFunction(empty); });
  EXPECT_HAS(m, empty.string() + ":1: empty file");

  const auto text = write("notes.txt", "Transfer function for the bone study\n");
  m = errorOf([&] { loadTransferFunction(text); });
  EXPECT_HAS(m, text.string() + ":1: not a transfer-function file");
}

}  // namespace
}  // namespace easel
