// Valid scenes: every field lands where it should; defaults; paths; provenance.
#include <gtest/gtest.h>

#include "data/scene/scene.h"
#include "tf/tf_file.h"
#include "tests/data/scene/scene_test_util.h"

namespace easel {
namespace {

const std::string kFull = R"({
  "version": 1,
  "description": "everything",
  "volumes": [
    {
      "file": "ct/series",
      "series": "1.2.3",
      "transform": [1, 0, 0, 10,  0, 2, 0, 20,  0, 0, 3, 30,  0, 0, 0, 1],
      "transfer_function": "bone"
    },
    {"phantom": "torso", "dims": [32, 24, 16], "spacing": [0.5, 1, 2], "seed": 7,
     "noise_hu": 12.5, "contrast": true, "transfer_function": "ct-lung"},
    {"phantom": "partial-volume", "psf_sigma": 2}
  ],
  "meshes": [
    {"file": "/abs/mesh.stl", "color": [1, 0.5, 0.25, 0.75]}
  ],
  "transfer_functions": {
    "bone": {"preset": "ct-bone"},
    "mine": {"points": [[-100, 0, 0, 0, 0], [0, 0.5, 0.5, 0.5, 0.1], [0, 1, 1, 1, 0.2]],
             "opacity_unit_distance": 2.5}
  },
  "camera": {"eye": [0, -400, 10], "target": [1, 2, 3], "up": [0, 0, 1], "fov_y": 45},
  "render": {"size": [640, 480], "step": 0.25, "kernel": "tricubic", "shading": true,
             "empty_space_skipping": false, "skip_block": 16, "background": [0.1, 0.2, 0.3, 1],
             "early_termination": 0.95},
  "output": "out.png"
})";

TEST(SceneParse, ReadsEveryField) {
  const Scene s = parseScene(kFull, "/scenes/full.json");
  EXPECT_EQ(s.version, 1);
  EXPECT_EQ(s.description, "everything");
  EXPECT_EQ(s.path, "/scenes/full.json");
  ASSERT_EQ(s.volumes.size(), 3u);

  const VolumeEntry& ct = s.volumes[0];
  EXPECT_EQ(ct.file, "/scenes/ct/series");
  EXPECT_TRUE(ct.phantom.empty());
  EXPECT_EQ(ct.series, "1.2.3");
  EXPECT_EQ(ct.transferFunction, "bone");
  // Row-major in the file, column-major in glm: translation is the last column.
  EXPECT_EQ(ct.transform[3], glm::dvec4(10, 20, 30, 1));
  EXPECT_EQ(ct.transform[1], glm::dvec4(0, 2, 0, 0));

  const VolumeEntry& torso = s.volumes[1];
  EXPECT_EQ(torso.phantom, "torso");
  EXPECT_TRUE(torso.file.empty());
  EXPECT_EQ(torso.phantomOptions.dims, (std::array<int, 3>{32, 24, 16}));
  EXPECT_EQ(torso.phantomOptions.spacing, glm::dvec3(0.5, 1, 2));
  EXPECT_EQ(torso.phantomOptions.seed, 7u);
  EXPECT_EQ(torso.phantomOptions.noiseHU, 12.5);
  EXPECT_TRUE(torso.phantomOptions.contrast);
  EXPECT_EQ(torso.transform, glm::dmat4(1.0));
  EXPECT_EQ(s.volumes[2].phantomOptions.psfSigma, 2.0);
  EXPECT_EQ(s.volumes[2].phantomOptions.dims, PhantomOptions{}.dims);  // defaults

  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].file, "/abs/mesh.stl");
  EXPECT_EQ(s.meshes[0].color, glm::dvec4(1, 0.5, 0.25, 0.75));

  ASSERT_EQ(s.transferFunctions.size(), 2u);
  const TransferFunctionSpec& bone = s.transferFunctions.at("bone");
  EXPECT_EQ(bone.name, "bone");
  EXPECT_EQ(bone.preset, "ct-bone");
  const TransferFunctionSpec& mine = s.transferFunctions.at("mine");
  EXPECT_TRUE(mine.preset.empty());
  EXPECT_NE(mine.where.find(":"), std::string::npos);
  const TransferFunction tf = transferFunctionFromSpec(mine);
  ASSERT_EQ(tf.widgets().size(), 1u);
  ASSERT_EQ(tf.widgets()[0].opacityPoints.size(), 3u);
  EXPECT_EQ(tf.evaluate(-50.0), glm::dvec4(0.25, 0.25, 0.25, 0.05));
  EXPECT_EQ(tf.evaluate(0.0), glm::dvec4(1, 1, 1, 0.2));  // a step: the upper side holds at 0
  EXPECT_EQ(tf.opacityUnitDistance, 2.5);

  ASSERT_TRUE(s.camera.has_value());
  EXPECT_EQ(s.camera->eye, glm::dvec3(0, -400, 10));
  EXPECT_EQ(s.camera->target, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.camera->fovYDegrees, 45.0);
  EXPECT_FALSE(s.camera->orthographic);

  EXPECT_EQ(s.render.width, 640);
  EXPECT_EQ(s.render.height, 480);
  EXPECT_EQ(s.render.step, 0.25);
  EXPECT_EQ(s.render.kernel, Kernel::TricubicBSpline);
  EXPECT_TRUE(s.render.shading);
  EXPECT_FALSE(s.render.emptySpaceSkipping);
  EXPECT_EQ(s.render.skipBlock, 16);
  EXPECT_EQ(s.render.background, glm::dvec4(0.1, 0.2, 0.3, 1));
  EXPECT_EQ(s.render.earlyTermination, 0.95);
  EXPECT_EQ(s.output, "out.png");  // as written, not resolved
}

TEST(SceneParse, RecordsWhereEachEntityCameFrom) {
  const Scene s = parseScene(kFull, "full.json");
  EXPECT_EQ(
      s.volumes[0].where,
      "full.json:" + std::to_string(test::lineOf(kFull, "\"file\": \"ct") - 1) + " (/volumes/0)");
  EXPECT_EQ(s.volumes[1].where,
            "full.json:" + std::to_string(test::lineOf(kFull, "\"torso\"")) + " (/volumes/1)");
  EXPECT_EQ(s.volumes[1].transferFunctionWhere,
            "full.json:" + std::to_string(test::lineOf(kFull, "ct-lung")) +
                " (/volumes/1/transfer_function)");
  EXPECT_EQ(s.meshes[0].where,
            "full.json:" + std::to_string(test::lineOf(kFull, "mesh.stl")) + " (/meshes/0)");
  EXPECT_EQ(s.transferFunctions.at("mine").where,
            "full.json:" + std::to_string(test::lineOf(kFull, "\"mine\"")) +
                " (/transfer_functions/mine)");
  EXPECT_EQ(s.cameraWhere,
            "full.json:" + std::to_string(test::lineOf(kFull, "\"camera\"")) + " (/camera)");
  EXPECT_EQ(s.renderWhere,
            "full.json:" + std::to_string(test::lineOf(kFull, "\"render\"")) + " (/render)");
}

TEST(SceneParse, MinimalSceneHasDefaults) {
  const Scene s = parseScene(R"({"version": 1})", "min.json");
  EXPECT_TRUE(s.volumes.empty());
  EXPECT_TRUE(s.meshes.empty());
  EXPECT_FALSE(s.camera.has_value());
  const RenderSettings d;
  EXPECT_EQ(s.render.width, d.width);
  EXPECT_EQ(s.render.kernel, d.kernel);
  EXPECT_EQ(s.render.step, d.step);
  EXPECT_TRUE(s.output.empty());
}

TEST(SceneParse, RelativePathsResolveAgainstTheSceneDirectory) {
  const std::string text = R"({"version": 1, "volumes": [{"file": "../data/a.nii.gz"},
    {"file": "/abs/b.nrrd"}, {"file": "./c.mha"}], "meshes": [{"file": "m/x.obj"}]})";
  const Scene s = parseScene(text, "/work/scenes/s.json");
  EXPECT_EQ(s.volumes[0].file, "/work/data/a.nii.gz");
  EXPECT_EQ(s.volumes[1].file, "/abs/b.nrrd");
  EXPECT_EQ(s.volumes[2].file, "/work/scenes/c.mha");
  EXPECT_EQ(s.meshes[0].file, "/work/scenes/m/x.obj");
  // A name without a directory leaves paths relative (to the working directory).
  EXPECT_EQ(parseScene(text, "s.json").volumes[0].file, "../data/a.nii.gz");
}

TEST(SceneParse, KernelsAndOrthographicCamera) {
  for (const auto& [name, kernel] :
       {std::pair{"nearest", Kernel::Nearest}, std::pair{"trilinear", Kernel::Trilinear},
        std::pair{"tricubic", Kernel::TricubicBSpline}}) {
    const Scene s =
        parseScene(std::string(R"({"version":1,"render":{"kernel":")") + name + "\"}}", "k.json");
    EXPECT_EQ(s.render.kernel, kernel);
    EXPECT_STREQ(kernelName(kernel), name);
    EXPECT_EQ(kernelFromName(name), kernel);
  }
  EXPECT_FALSE(kernelFromName("cubic").has_value());
  const Scene s = parseScene(
      R"({"version":1,"camera":{"eye":[0,0,-5],"up":[0,1,0],"orthographic":true,"ortho_height":80}})",
      "o.json");
  EXPECT_TRUE(s.camera->orthographic);
  EXPECT_EQ(s.camera->orthoHeight, 80.0);
  EXPECT_EQ(s.camera->target, glm::dvec3(0.0));  // default
}

TEST(SceneParse, PresetReferencesAreCheckedOnlyAgainstAGivenList) {
  const std::string text =
      R"({"version":1,"volumes":[{"phantom":"torso","transfer_function":"my-own-preset"}]})";
  // Unchecked without a list: the resolver reports it, using transferFunctionWhere.
  EXPECT_EQ(parseScene(text, "t.json").volumes[0].transferFunction, "my-own-preset");
  EXPECT_NO_THROW(parseScene(text, "t.json", {"ramp", "my-own-preset"}));
  EXPECT_THROW(parseScene(text, "t.json", {"ramp"}), SceneError);
}

TEST(SceneParse, LargestSeedSurvives) {
  const Scene s = parseScene(
      R"({"version":1,"volumes":[{"phantom":"vessels","seed":18446744073709551615}]})", "s.json");
  EXPECT_EQ(s.volumes[0].phantomOptions.seed, 18446744073709551615ull);
}

TEST(SceneParse, IntegralFloatsCountAsIntegers) {
  const Scene s = parseScene(R"({"version":1,"render":{"size":[256.0, 128]}})", "s.json");
  EXPECT_EQ(s.render.width, 256);
}

}  // namespace
}  // namespace easel
