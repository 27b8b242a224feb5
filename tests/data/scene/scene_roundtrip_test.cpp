// sceneToJson(parseScene(x)) parses to an equal scene, and writing is a fixed point.
#include <cmath>

#include <gtest/gtest.h>

#include "data/scene/scene.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

const std::string kScene = R"({
  "version": 1,
  "description": "round trip: \"quotes\", unicode \u00e9, slash / tilde ~",
  "volumes": [
    {"file": "../data/ct.nii.gz", "transfer_function": "a/b~c",
     "transform": [0.1, 0.2, 0.3, -12.345678901234567, 0, 1, 0, 1e-7, 0, 0, 3.333333333333333, 1e6, 0, 0, 0, 1]},
    {"file": "dicom/dir", "series": "1.2.840.113619.2.55.3"},
    {"phantom": "torso", "dims": [17, 1, 3], "spacing": [0.3, 0.7, 2.5], "seed": 18446744073709551615,
     "noise_hu": 0.1, "contrast": true},
    {"phantom": "vessels", "seed": 0,
     "vessel_shift": {"widget": "contrast", "strength": 0.25, "colour_by_shift": true,
                      "colour_range": 150, "field": "fields/shift.nii.gz", "cache": false,
                      "tuning": {"range": [-100, 300], "step": 5, "coarse_step": 25,
                                 "max_diameter": 14, "downsample": 3, "extend": 2.5,
                                 "smooth": 0, "weight_quantile": 0.95,
                                 "vesselness": {"measure": "sato-gamma", "polarity": "dark",
                                                "sigma1": 0.7, "scales": 4, "alpha1": 0.4,
                                                "alpha2": 1.5, "gamma": 0.5, "alpha": 0.3}}}},
    {"phantom": "partial-volume", "psf_sigma": 0}
  ],
  "meshes": [{"file": "/abs/tube.vtp", "color": [0.1, 0.2, 0.3, 0.4],
              "transform": [1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]},
             {"file": "tracts.trx", "color": [1, 0.5, 0, 0.3], "tube": {"radius": 0.7, "sides": 5}},
             {"file": "masks.nii.gz", "labels": [3, -2, 7], "smoothing": 15}],
  "transfer_functions": {
    "a/b~c": {"points": [[-1000, 0, 0, 0, 0], [0.1, 0.3333333333333333, 0.5, 1, 0.01]],
              "opacity_unit_distance": 0.7},
    "p": {"preset": "ct-lung"}
  },
  "camera": {"eye": [1, 2, 3], "target": [4, 5, 7], "up": [0, 1, 0], "orthographic": true,
             "ortho_height": 123.5},
  "render": {"size": [1, 16384], "step": 64, "kernel": "nearest", "shading": true,
             "empty_space_skipping": false, "skip_block": 1, "background": [1, 1, 1, 0],
             "early_termination": 1, "reconstruction": "boundary-aware",
             "boundary_aware": {"kernel": "tent", "sigma": 0.7, "footprint": 4,
                                "solid_support": [0.5, 0.9],
                                "validity": [0.3, 0.45]}},
  "output": "images/out.png"
})";

TEST(SceneRoundTrip, WriteThenParseGivesTheSameScene) {
  const Scene a = parseScene(kScene, "/work/scenes/rt.json");
  const std::string json = sceneToJson(a);
  const Scene b = parseScene(json, "/work/scenes/rt.json");
  EXPECT_EQ(sceneDifference(a, b), "") << json;
  EXPECT_EQ(sceneToJson(b), json);  // a fixed point
  // Paths go back to being relative to the scene's folder.
  EXPECT_NE(json.find("\"../data/ct.nii.gz\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"/abs/tube.vtp\""), std::string::npos) << json;
  EXPECT_EQ(b.volumes[2].phantomOptions.seed, 18446744073709551615ull);
  EXPECT_EQ(b.volumes[0].transform[3][0], -12.345678901234567);  // doubles survive exactly
  EXPECT_EQ(b.render.reconstruction, Reconstruction::BoundaryAware);
  EXPECT_EQ(b.render.boundaryAware.wideKernel, WideKernel::Tent);
  EXPECT_EQ(b.render.boundaryAware.validityHigh, 0.45);
  const VesselShiftSettings& v = b.volumes[3].vesselShift;
  EXPECT_TRUE(v.enabled);
  EXPECT_EQ(v.widget, "contrast");
  EXPECT_EQ(v.strength, 0.25);
  EXPECT_EQ(v.field, "/work/scenes/fields/shift.nii.gz");
  EXPECT_NE(json.find("\"fields/shift.nii.gz\""), std::string::npos) << json;
  EXPECT_FALSE(v.cache);
  EXPECT_EQ(v.tuning.downsample, 3);
  EXPECT_EQ(v.tuning.smooth, 0.0);
  EXPECT_EQ(v.tuning.weight.measure, VesselnessMeasure::SatoGamma);
  EXPECT_EQ(v.tuning.weight.polarity, VesselPolarity::Dark);
  EXPECT_EQ(v.tuning.weight.scales, 4);
  EXPECT_FALSE(b.volumes[0].vesselShift.enabled);  // no block: none written back
}

TEST(SceneRoundTrip, PerspectiveCameraAndDefaults) {
  const Scene a = parseScene(R"({"version": 1, "camera": {"fov_y": 12.5}})", "d.json");
  const Scene b = parseScene(sceneToJson(a), "d.json");
  EXPECT_EQ(sceneDifference(a, b), "");
  EXPECT_EQ(b.camera->fovYDegrees, 12.5);
  EXPECT_FALSE(b.camera->orthographic);
}

TEST(SceneRoundTrip, SceneBuiltInCodeSurvives) {
  Scene s;
  VolumeEntry v;
  v.phantom = "vessels";
  v.phantomOptions.seed = 9;
  v.phantomOptions.dims = {10, 20, 30};
  v.transferFunction = "t";
  v.transform[3] = glm::dvec4(1.5, -2.5, 3.25, 1.0);
  s.volumes.push_back(v);
  v.visible = false;  // fused scenes: a hidden second volume and a weighted third
  s.volumes.push_back(v);
  v.visible = true;
  v.weight = 0.25;
  s.volumes.push_back(v);
  s.transferFunctions["t"] =
      inlineSpec(TransferFunction({{100.0, {1, 0, 0, 0}}, {450.0, {1, 1, 1, 1}}}, "t"));
  s.render.kernel = Kernel::TricubicBSpline;
  const Scene back = parseScene(sceneToJson(s), "code.json");
  EXPECT_EQ(sceneDifference(s, back), "");
  EXPECT_FALSE(back.volumes[1].visible);
  EXPECT_EQ(back.volumes[2].weight, 0.25);
  Scene heavier = back;
  heavier.volumes[2].weight = 0.5;
  EXPECT_EQ(sceneDifference(back, heavier), "volumes[2].weight");
}

TEST(SceneRoundTrip, BaseDirectoryRewritesRelativePaths) {
  const Scene a =
      parseScene(R"({"version": 1, "volumes": [{"file": "data/v.nrrd"}]})", "/a/b/scene.json");
  const std::string moved = sceneToJson(a, "/a/c");
  EXPECT_NE(moved.find("\"../b/data/v.nrrd\""), std::string::npos) << moved;
  EXPECT_EQ(parseScene(moved, "/a/c/scene.json").volumes[0].file, "/a/b/data/v.nrrd");
}

TEST(SceneDifference, NamesTheFirstDifferenceAndIgnoresProvenance) {
  const Scene a = parseScene(kScene, "/x/rt.json");
  Scene b = a;
  b.path = "other.json";
  b.volumes[0].where = "elsewhere";
  EXPECT_EQ(sceneDifference(a, b), "");
  b.volumes[1].series = "9";
  EXPECT_EQ(sceneDifference(a, b), "volumes[1].series");
  b = a;
  b.transferFunctions.at("a/b~c").json = R"({"points": [[0, 1, 1, 1, 0.25]]})";
  EXPECT_EQ(sceneDifference(a, b), "transfer_functions[a/b~c]");
  b = a;
  b.camera->fovYDegrees = 99.0;  // not stored for an orthographic camera
  EXPECT_EQ(sceneDifference(a, b), "");
  b.camera->orthoHeight = 1.0;
  EXPECT_EQ(sceneDifference(a, b), "camera.ortho_height");
  b = a;
  b.render.step = 1.0;
  EXPECT_EQ(sceneDifference(a, b), "render.step");
  b = a;
  b.volumes[2].phantomOptions.noiseHU = 3.0;
  EXPECT_EQ(sceneDifference(a, b), "volumes[2].phantom options");
}

}  // namespace
}  // namespace easel
