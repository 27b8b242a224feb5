// Every malformed scene is a SceneError whose message names the file, the line, the JSON
// pointer and what is wrong.
#include <gtest/gtest.h>

#include "data/scene/scene.h"
#include "tf/tf_file.h"
#include "tests/data/scene/scene_test_util.h"

namespace easel {
namespace {

const std::vector<std::string> kPresets = {"ct-bone", "ct-lung", "ramp"};

struct BadScene {
  const char* name;
  std::string text;
  std::string pointer;     // expected JSON pointer ("" for the root / syntax errors)
  std::string lineMarker;  // the error's line is the first line containing this text
  std::string fragment;    // must appear in the message
};

// Test names carry the case; without this gtest would print the struct's bytes.
void PrintTo(const BadScene& c, std::ostream* os) { *os << c.name; }

// Wraps one volume entry (on its own lines) in an otherwise valid scene.
std::string withVolume(const std::string& entry) {
  return "{\n  \"version\": 1,\n  \"volumes\": [\n    " + entry + "\n  ]\n}\n";
}
std::string withSection(const std::string& key, const std::string& body) {
  return "{\n  \"version\": 1,\n  \"" + key + "\": " + body + "\n}\n";
}

std::vector<BadScene> cases() {
  const std::string phantom = "\"phantom\": \"torso\"";
  return {
      // version
      {"MissingVersion", "{\n  \"volumes\": []\n}", "", "{", "missing required key 'version'"},
      {"FutureVersion", "{\n  \"version\": 2\n}", "/version", "\"version\"",
       "newer than this Easel"},
      {"VersionZero", "{\n  \"version\": 0\n}", "/version", "\"version\"", "start at 1"},
      {"VersionString", "{\n  \"version\": \"1\"\n}", "/version", "\"version\"",
       "expected an integer, got string \"1\""},
      {"RootNotObject", "[1, 2]", "", "[", "expected an object, got an array of 2"},
      // keys
      {"UnknownTopLevelKey", "{\n  \"version\": 1,\n  \"volumess\": []\n}", "/volumess", "volumess",
       "unknown key 'volumess' (did you mean 'volumes'?)"},
      {"UnknownVolumeKey", withVolume("{" + phantom + ",\n     \"trasnform\": []}"),
       "/volumes/0/trasnform", "trasnform", "did you mean 'transform'?"},
      {"UnknownKeyListsValidOnes", withSection("render", "{\n    \"colour\": 1\n  }"),
       "/render/colour", "colour", "valid here: size, step, kernel"},
      {"DuplicateKey", "{\n  \"version\": 1,\n  \"output\": \"a.png\",\n  \"output\": \"b.png\"\n}",
       "/output", "b.png", "duplicate key"},
      // transforms
      {"TransformTooShort",
       withVolume("{" + phantom + ",\n     \"transform\": [1,0,0,0, 0,1,0,0, 0]}"),
       "/volumes/0/transform", "transform", "expected 16 numbers, got 9"},
      {"TransformNotArray", withVolume("{" + phantom + ",\n     \"transform\": \"identity\"}"),
       "/volumes/0/transform", "transform", "expected an array of 16 numbers, got string"},
      {"TransformElementNotNumber",
       withVolume("{" + phantom +
                  ",\n     \"transform\": [1,0,0,0, 0,1,0,0, 0,0,1,0,\n"
                  "       0,0,\"x\",1]}"),
       "/volumes/0/transform/14", "\"x\"", "expected a number, got string \"x\""},
      {"TransformProjective",
       withVolume("{" + phantom + ",\n     \"transform\": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0.5,1]}"),
       "/volumes/0/transform", "transform", "must be affine"},
      {"WeightAboveOne", withVolume("{" + phantom + ",\n     \"weight\": 1.5}"),
       "/volumes/0/weight", "weight", "1.5"},
      {"WeightNotNumber", withVolume("{" + phantom + ",\n     \"weight\": \"half\"}"),
       "/volumes/0/weight", "weight", "expected a number"},
      {"VisibleNotBoolean", withVolume("{" + phantom + ",\n     \"visible\": 1}"),
       "/volumes/0/visible", "visible", "expected true or false, got number 1"},
      {"TransformSingular",
       withVolume("{" + phantom + ",\n     \"transform\": [1,0,0,0, 0,0,0,0, 0,0,1,0, 0,0,0,1]}"),
       "/volumes/0/transform", "transform", "singular"},
      {"TransformAbsurd",
       withVolume("{" + phantom +
                  ",\n     \"transform\": [1,0,0,1e30, 0,1,0,0, 0,0,1,0, 0,0,0,1]}"),
       "/volumes/0/transform/3", "transform", "got 1e+30"},
      // volumes
      {"VolumesNotArray", withSection("volumes", "{}"), "/volumes", "\"volumes\"",
       "expected an array, got an object"},
      {"VolumeBothFileAndPhantom", withVolume("{\"file\": \"a.nii\", " + phantom + "}"),
       "/volumes/0", "a.nii", "gives more than one of 'file', 'phantom' and 'channels'"},
      {"VolumeNeither", withVolume("{\"transfer_function\": \"ramp\"}"), "/volumes/0", "ramp",
       "needs 'file'"},
      {"VolumeNotObject", withVolume("\"a.nii\""), "/volumes/0", "a.nii",
       "expected an object, got string"},
      {"EmptyFile", withVolume("{\"file\": \"\"}"), "/volumes/0/file", "\"file\"",
       "must not be empty"},
      {"UnknownPhantom", withVolume("{\"phantom\": \"torsoo\"}"), "/volumes/0/phantom", "torsoo",
       "unknown phantom 'torsoo' (did you mean 'torso'?) "
       "(known: torso, vessels, partial-volume, air-pockets, sinus, dual-energy)"},
      {"PhantomOptionOnFile", withVolume("{\"file\": \"a.nii\",\n     \"dims\": [4, 4, 4]}"),
       "/volumes/0/dims", "dims", "'dims' applies only to phantoms"},
      {"SeriesOnPhantom", withVolume("{" + phantom + ",\n     \"series\": \"1.2\"}"),
       "/volumes/0/series", "series", "applies only to DICOM"},
      {"ContrastOnVessels", withVolume("{\"phantom\": \"vessels\",\n     \"contrast\": true}"),
       "/volumes/0/contrast", "contrast", "only to the torso"},
      {"PsfOnTorso", withVolume("{" + phantom + ",\n     \"psf_sigma\": 1}"),
       "/volumes/0/psf_sigma", "psf_sigma", "only to the partial-volume"},
      {"DimsCount", withVolume("{" + phantom + ",\n     \"dims\": [4, 4]}"), "/volumes/0/dims",
       "dims", "expected 3 integers, got 2"},
      {"DimsFraction", withVolume("{" + phantom + ",\n     \"dims\": [4, 4.5, 4]}"),
       "/volumes/0/dims/1", "dims", "expected an integer, got 4.5"},
      {"DimsZero", withVolume("{" + phantom + ",\n     \"dims\": [0, 4, 4]}"), "/volumes/0/dims/0",
       "dims", "must be in [1, 2048], got 0"},
      {"DimsHuge", withVolume("{" + phantom + ",\n     \"dims\": [4, 4, 100000]}"),
       "/volumes/0/dims/2", "dims", "must be in [1, 2048]"},
      {"SpacingNegative", withVolume("{" + phantom + ",\n     \"spacing\": [1, -1, 1]}"),
       "/volumes/0/spacing/1", "spacing", "must be in (0, 100], got -1"},
      {"SeedNegative", withVolume("{" + phantom + ",\n     \"seed\": -3}"), "/volumes/0/seed",
       "seed", "expected a non-negative integer"},
      {"SeedFloat", withVolume("{" + phantom + ",\n     \"seed\": 1.5}"), "/volumes/0/seed", "seed",
       "expected a non-negative integer"},
      {"NoiseNegative", withVolume("{" + phantom + ",\n     \"noise_hu\": -5}"),
       "/volumes/0/noise_hu", "noise_hu", "must be in [0, 10000]"},
      {"ContrastNotBool", withVolume("{" + phantom + ",\n     \"contrast\": \"yes\"}"),
       "/volumes/0/contrast", "contrast", "expected true or false, got string \"yes\""},
      // transfer-function references and definitions
      {"UnknownTransferFunction",
       "{\n  \"version\": 1,\n  \"transfer_functions\": {\"mine\": {\"preset\": \"ramp\"}},\n"
       "  \"volumes\": [\n    {" +
           phantom + ",\n     \"transfer_function\": \"mien\"}\n  ]\n}",
       "/volumes/0/transfer_function", "mien",
       "unknown transfer function 'mien' (did you mean 'mine'?) (scene defines: mine; presets: "
       "ct-bone, ct-lung, ramp)"},
      {"UnknownPreset",
       withSection("transfer_functions", "{\n    \"a\": {\"preset\": \"ct-boon\"}\n  }"),
       "/transfer_functions/a/preset", "ct-boon", "(did you mean 'ct-bone'?)"},
      {"TfBothPresetAndPoints",
       withSection("transfer_functions",
                   "{\n    \"a\": {\"preset\": \"ramp\", \"points\": [[0, 0, 0, 0, 0]]}\n  }"),
       "/transfer_functions/a", "\"a\"", "give only one of 'widgets', 'points' and 'preset'"},
      {"TfNeither", withSection("transfer_functions", "{\n    \"a\": {}\n  }"),
       "/transfer_functions/a", "\"a\"", "needs 'widgets', 'points' or 'preset'"},
      {"TfEmptyName", withSection("transfer_functions", "{\n    \"\": {\"preset\": \"ramp\"}\n  }"),
       "/transfer_functions/", "\"\"", "must not be empty"},
      {"TfNoPoints", withSection("transfer_functions", "{\n    \"a\": {\"points\": []}\n  }"),
       "/transfer_functions/a/points", "\"a\"", "non-empty array"},
      {"TfPointTooShort",
       withSection(
           "transfer_functions",
           "{\n    \"a\": {\"points\": [\n      [0, 0, 0, 0, 0],\n      [1, 0, 0, 0]]}\n  }"),
       "/transfer_functions/a/points/1", "[1, 0, 0, 0]",
       "expected [value, r, g, b, a], got an array of 4"},
      {"TfColourOutOfRange",
       withSection("transfer_functions",
                   "{\n    \"a\": {\"points\": [\n      [0, 1.5, 0, 0, 0]]}\n  }"),
       "/transfer_functions/a/points/0/1", "1.5", "must be in [0, 1], got 1.5"},
      {"TfPointsDecrease",
       withSection("transfer_functions",
                   "{\n    \"a\": {\"points\": [\n      [500, 0, 0, 0, 0],\n      [300, 0, 0, 0, "
                   "1]]}\n  }"),
       "/transfer_functions/a/points/1/0", "[300", "must not decrease (300 after 500)"},
      {"TfUnitDistanceZero",
       withSection(
           "transfer_functions",
           "{\n    \"a\": {\"preset\": \"ramp\",\n      \"opacity_unit_distance\": 0}\n  }"),
       "/transfer_functions/a/opacity_unit_distance", "opacity_unit", "must be in (0, 10000]"},
      // widgets inline in a scene: the TF layer names the scene's own lines
      {"TfWidgetInverted",
       withSection("transfer_functions",
                   "{\n    \"a\": {\"widgets\": [\n      {\"shape\": \"trapezoid\",\n"
                   "       \"values\": [0, 50, 40, 90]}]}\n  }"),
       "/transfer_functions/a/widgets/0", "{\"shape\"", "control values are inverted (x1 > x2)"},
      {"TfWidgetUnknownShape",
       withSection("transfer_functions",
                   "{\n    \"a\": {\"widgets\": [\n      {\"shape\": \"trapzoid\"}]}\n  }"),
       "/transfer_functions/a/widgets/0/shape", "trapzoid", "(did you mean 'trapezoid'?)"},
      {"TfFileWithOtherKeys",
       withSection("transfer_functions",
                   "{\n    \"a\": {\"file\": \"x.json\", \"preset\": \"ramp\"}\n  }"),
       "/transfer_functions/a", "\"a\"", "names a transfer-function file and nothing else"},
      // render settings of transfer functions
      {"UnknownClassification", withSection("render", "{\n    \"classification\": \"postt\"\n  }"),
       "/render/classification", "postt", "unknown classification 'postt' (did you mean 'post'?)"},
      {"TableSizeTooBig", withSection("render", "{\n    \"tf_table_size\": 100000\n  }"),
       "/render/tf_table_size", "100000", "must be in [2, 65536]"},
      {"UnknownReconstruction",
       withSection("render", "{\n    \"reconstruction\": \"boundary\"\n  }"),
       "/render/reconstruction", "boundary", "unknown reconstruction 'boundary'"},
      {"WideKernelTypo",
       withSection("render", "{\n    \"boundary_aware\": {\"kernel\": \"gauss\"}\n  }"),
       "/render/boundary_aware/kernel", "gauss", "unknown wide kernel 'gauss'"},
      {"WideSigmaTooLarge",
       withSection("render", "{\n    \"boundary_aware\": {\"sigma\": 9}\n  }"),
       "/render/boundary_aware/sigma", "sigma", "must be in (0, 4]"},
      {"ValidityBelowItsFloor",
       withSection("render", "{\n    \"boundary_aware\": {\"validity\": [0.05, 0.6]}\n  }"),
       "/render/boundary_aware/validity/0", "validity", "must be in [0.13, 1]"},
      {"FootprintFive",
       withSection("render", "{\n    \"boundary_aware\": {\"footprint\": 5}\n  }"),
       "/render/boundary_aware/footprint", "footprint", "must be in [3, 4]"},
      {"SolidBandInverted",
       withSection("render", "{\n    \"boundary_aware\": {\"solid_support\": [0.9, 0.5]}\n  }"),
       "/render/boundary_aware", "solid_support", "must be increasing"},
      {"UnknownBoundaryKey",
       withSection("render", "{\n    \"boundary_aware\": {\"sigmaa\": 1}\n  }"),
       "/render/boundary_aware/sigmaa", "sigmaa", "did you mean 'sigma'?"},
      // vessel shifts
      {"VesselShiftWithoutWidget", withVolume("{" + phantom + ",\n     \"vessel_shift\": {}}"),
       "/volumes/0/vessel_shift", "vessel_shift", "needs 'widget'"},
      {"VesselStrengthAboveOne",
       withVolume("{" + phantom +
                  ",\n     \"vessel_shift\": {\"widget\": \"contrast\", \"strength\": 2}}"),
       "/volumes/0/vessel_shift/strength", "strength", "must be in [0, 1], got 2"},
      {"VesselRangeWithoutZero",
       withVolume("{" + phantom +
                  ",\n     \"vessel_shift\": {\"widget\": \"c\", \"tuning\": {\"range\": [10, 300]}}}"),
       "/volumes/0/vessel_shift/tuning", "range", "must be finite, contain 0"},
      {"VesselMeasureTypo",
       withVolume("{" + phantom +
                  ",\n     \"vessel_shift\": {\"widget\": \"c\", \"tuning\": "
                  "{\"vesselness\": {\"measure\": \"sato\"}}}}"),
       "/volumes/0/vessel_shift/tuning/vesselness/measure", "measure",
       "unknown vesselness measure 'sato'"},
      {"VesselTuningTypo",
       withVolume("{" + phantom +
                  ",\n     \"vessel_shift\": {\"widget\": \"c\", \"tuning\": {\"stpe\": 5}}}"),
       "/volumes/0/vessel_shift/tuning/stpe", "stpe", "did you mean 'step'?"},
      {"VesselCoarseStepBelowStep",
       withVolume("{" + phantom +
                  ",\n     \"vessel_shift\": {\"widget\": \"c\", \"tuning\": "
                  "{\"step\": 20, \"coarse_step\": 10}}}"),
       "/volumes/0/vessel_shift/tuning", "coarse_step", "must be 0 or at least the step 20"},
      // camera
      {"UpParallelToView",
       withSection(
           "camera",
           "{\n    \"eye\": [0, 0, -10],\n    \"target\": [0, 0, 0],\n    \"up\": [0, 0, 3]\n  }"),
       "/camera/up", "\"up\"", "up is parallel to the view direction"},
      {"DefaultUpParallelToView", withSection("camera", "{\n    \"eye\": [0, 0, 500]\n  }"),
       "/camera", "\"camera\"", "parallel to the view direction"},
      {"EyeIsTarget",
       withSection("camera", "{\n    \"eye\": [1, 2, 3],\n    \"target\": [1, 2, 3]\n  }"),
       "/camera/target", "\"target\"", "target coincides with eye"},
      {"UpZero", withSection("camera", "{\n    \"up\": [0, 0, 0]\n  }"), "/camera/up", "\"up\"",
       "zero vector"},
      {"FovZero", withSection("camera", "{\n    \"fov_y\": 0\n  }"), "/camera/fov_y", "fov_y",
       "must be in (0, 180)"},
      {"Fov180", withSection("camera", "{\n    \"fov_y\": 180\n  }"), "/camera/fov_y", "fov_y",
       "must be in (0, 180), got 180"},
      {"FovWithOrthographic",
       withSection("camera", "{\n    \"orthographic\": true,\n    \"fov_y\": 30\n  }"),
       "/camera/fov_y", "fov_y", "only to perspective"},
      {"OrthoHeightWithoutOrthographic", withSection("camera", "{\n    \"ortho_height\": 30\n  }"),
       "/camera/ortho_height", "ortho_height", "add \"orthographic\": true"},
      {"EyeTwoNumbers", withSection("camera", "{\n    \"eye\": [0, 1]\n  }"), "/camera/eye", "eye",
       "expected 3 numbers, got 2"},
      {"EyeAbsurd", withSection("camera", "{\n    \"eye\": [0, -1e12, 0]\n  }"), "/camera/eye/1",
       "eye", "must be in [-10000000, 10000000]"},
      // render
      {"SizeZero", withSection("render", "{\n    \"size\": [0, 512]\n  }"), "/render/size/0",
       "size", "must be in [1, 16384], got 0"},
      {"SizeTooLarge", withSection("render", "{\n    \"size\": [512, 16385]\n  }"),
       "/render/size/1", "size", "must be in [1, 16384], got 16385"},
      {"SizeOneNumber", withSection("render", "{\n    \"size\": [512]\n  }"), "/render/size",
       "size", "expected [width, height]"},
      {"StepZero", withSection("render", "{\n    \"step\": 0\n  }"), "/render/step", "step",
       "must be in (0, 64], got 0"},
      {"StepTooLarge", withSection("render", "{\n    \"step\": 65\n  }"), "/render/step", "step",
       "must be in (0, 64], got 65"},
      {"StepString", withSection("render", "{\n    \"step\": \"0.5\"\n  }"), "/render/step", "step",
       "expected a number, got string \"0.5\""},
      {"KernelTypo", withSection("render", "{\n    \"kernel\": \"trilinar\"\n  }"),
       "/render/kernel", "trilinar",
       "unknown kernel 'trilinar' (did you mean 'trilinear'?) (known: nearest, "
       "trilinear, tricubic)"},
      {"KernelNumber", withSection("render", "{\n    \"kernel\": 3\n  }"), "/render/kernel",
       "kernel", "expected a string, got number 3"},
      {"ShadingNotBool", withSection("render", "{\n    \"shading\": 1\n  }"), "/render/shading",
       "shading", "expected true or false, got number 1"},
      {"SkipBlockZero", withSection("render", "{\n    \"skip_block\": 0\n  }"),
       "/render/skip_block", "skip_block", "must be in [1, 256]"},
      {"BackgroundThree", withSection("render", "{\n    \"background\": [0, 0, 0]\n  }"),
       "/render/background", "background", "expected 4 numbers, got 3"},
      {"EarlyTerminationZero", withSection("render", "{\n    \"early_termination\": 0\n  }"),
       "/render/early_termination", "early_termination", "must be in (0, 1]"},
      {"EarlyTerminationAboveOne", withSection("render", "{\n    \"early_termination\": 1.5\n  }"),
       "/render/early_termination", "early_termination", "got 1.5"},
      {"RenderNotObject", withSection("render", "[]"), "/render", "\"render\"",
       "expected an object, got an array of 0"},
      // meshes, output, description
      {"MeshWithoutFile", withSection("meshes", "[\n    {\"color\": [1, 1, 1, 1]}\n  ]"),
       "/meshes/0", "color", "needs 'file'"},
      {"MeshColorThree",
       withSection("meshes", "[\n    {\"file\": \"m.stl\",\n     \"color\": [1, 1, 1]}\n  ]"),
       "/meshes/0/color", "\"color\"", "expected 4 numbers, got 3"},
      {"MeshTubeSidesTwo",
       withSection("meshes", "[\n    {\"file\": \"t.trx\",\n     \"tube\": {\"sides\": 2}}\n  ]"),
       "/meshes/0/tube/sides", "sides", "got 2"},
      {"MeshTubeUnknownKey",
       withSection("meshes", "[\n    {\"file\": \"t.trx\",\n     \"tube\": {\"width\": 2}}\n  ]"),
       "/meshes/0/tube/width", "width", "unknown key 'width'"},
      {"MeshLabelsNotWhole",
       withSection("meshes", "[\n    {\"file\": \"l.nii\",\n     \"labels\": [1.5]}\n  ]"),
       "/meshes/0/labels/0", "labels", "1.5"},
      {"MeshSmoothingWithoutLabels",
       withSection("meshes", "[\n    {\"file\": \"m.stl\",\n     \"smoothing\": 3}\n  ]"),
       "/meshes/0/smoothing", "smoothing", "give 'labels' too"},
      {"OutputEmpty", withSection("output", "\"\""), "/output", "\"output\"", "must not be empty"},
      {"OutputNotString", withSection("output", "42"), "/output", "\"output\"",
       "expected a string, got number 42"},
      {"DescriptionNotString", withSection("description", "null"), "/description", "description",
       "expected a string, got null"},
  };
}

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneErrors, NameFileLinePointerAndProblem) {
  const BadScene& c = GetParam();
  const int line = test::lineOf(c.text, c.lineMarker);
  ASSERT_GT(line, 0) << "marker '" << c.lineMarker << "' not in the text";
  try {
    // Transfer-function documents are read by easel_tf; a scene is only valid once they are.
    checkTransferFunctions(parseScene(c.text, "bad.json", kPresets));
    FAIL() << "no error for:\n" << c.text;
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.line(), line) << m;
    EXPECT_EQ(e.pointer(), c.pointer) << m;
    const std::string prefix =
        "bad.json:" + std::to_string(line) + ": " + (c.pointer.empty() ? "" : c.pointer + ": ");
    EXPECT_EQ(m.rfind(prefix, 0), 0u) << m;
    EXPECT_NE(m.find(c.fragment), std::string::npos) << m;
  }
}

INSTANTIATE_TEST_SUITE_P(Scene, SceneErrors, ::testing::ValuesIn(cases()),
                         [](const auto& param) { return std::string(param.param.name); });

TEST(SceneSyntaxErrors, NameLineAndColumn) {
  const std::string text = "{\n  \"version\": 1,\n  \"render\": {\"step\" 0.5}\n}";
  try {
    parseScene(text, "syntax.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 23);  // the end of the number that stands where ':' was expected
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("syntax.json:3:23: invalid JSON: ", 0), 0u) << m;
    EXPECT_NE(m.find("expected ':'"), std::string::npos) << m;
    EXPECT_EQ(m.find("json.exception"), std::string::npos) << m;  // no library jargon
  }
}

TEST(SceneSyntaxErrors, EmptyTextAndTrailingGarbage) {
  for (const char* text : {"", "   \n", "{\"version\": 1}\nx", "{\"version\": 1,}"}) {
    try {
      parseScene(text, "s.json");
      FAIL() << text;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos) << e.what();
    }
  }
}

TEST(SceneSyntaxErrors, NumberTooLargeForADoubleNamesItsLine) {
  const std::string text = "{\n  \"version\": 1,\n  \"render\": {\n    \"step\": 1e400\n  }\n}";
  try {
    parseScene(text, "big.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_NE(std::string(e.what()).find("1e400"), std::string::npos) << e.what();
  }
}

TEST(SceneSyntaxErrors, AbsurdNestingIsRefused) {
  std::string text = "{\"version\": 1,\n \"description\": ";
  for (int i = 0; i < 100; ++i) text += "[";
  for (int i = 0; i < 100; ++i) text += "]";
  text += "}";
  try {
    parseScene(text, "deep.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("nests deeper"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace easel
