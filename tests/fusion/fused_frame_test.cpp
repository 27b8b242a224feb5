// From scene files to fused jobs: hidden volumes, weights, meshes with transforms, refusals.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "data/error.h"
#include "fusion/render/fused_frame.h"
#include "renderer/frame_setup.h"
#include "tests/support/data_root.h"

namespace easel {
namespace {

namespace fs = std::filesystem;

fs::path writeObjTriangle(const std::string& name) {
  const fs::path p = test::outputDir() / "fused_frame_test" / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "v 0 0 0\nv 10 0 0\nv 0 10 0\nf 1 2 3\n";
  return p;
}

Scene twoPhantoms() {
  Scene s;
  VolumeEntry torso;
  torso.phantom = "torso";
  torso.phantomOptions.dims = {24, 24, 24};
  torso.phantomOptions.spacing = {8.0, 8.0, 8.0};
  VolumeEntry vessels = torso;
  vessels.phantom = "vessels";
  vessels.phantomOptions.spacing = {1.0, 1.0, 1.0};
  vessels.transform[3] = glm::dvec4(5.0, 0.0, 0.0, 1.0);
  vessels.weight = 0.5;
  s.volumes = {torso, vessels};
  s.path = "two.json";
  return s;
}

TEST(FusedFrame, LoadsVisibleVolumesWithTheirTransformsAndWeights) {
  Scene s = twoPhantoms();
  EXPECT_TRUE(needsFusion(s));
  const FusedFrame f = prepareFusedFrame(s);
  ASSERT_EQ(f.job.volumes.size(), 2u);
  EXPECT_EQ(f.job.volumes[1].weight, 0.5);
  VolumeEntry unmoved = s.volumes[1];
  unmoved.transform = glm::dmat4(1.0);
  EXPECT_NEAR(f.volumes[1]->voxelToWorld[3].x - loadSceneVolume(unmoved).voxelToWorld[3].x, 5.0,
              1e-9);
  EXPECT_NE(f.job.volumes[1].name.find("phantom:vessels"), std::string::npos);
  EXPECT_NEAR(f.job.worldStep(), 0.5 * 1.0, 1e-12);  // the finer grid sets the common step
}

TEST(FusedFrame, HiddenVolumesAreNotLoaded) {
  Scene s = twoPhantoms();
  s.volumes[1].visible = false;
  EXPECT_FALSE(needsFusion(s));  // one visible volume: the single-volume renderer
  EXPECT_NO_THROW(prepareFrame(s));
  s.volumes[0].visible = false;
  try {
    prepareFusedFrame(s);
    FAIL() << "no visible volume accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("two.json: every volume of the scene is hidden"),
              std::string::npos) << e.what();
  }
}

TEST(FusedFrame, OpaqueMeshesAreTransformedAndTranslucentOnesRefused) {
  Scene s = twoPhantoms();
  MeshEntry m;
  m.file = writeObjTriangle("tri.obj").string();
  m.transform[3] = glm::dvec4(0.0, 0.0, 7.0, 1.0);
  m.color = {0.2, 0.4, 0.6, 1.0};
  s.meshes.push_back(m);
  const FusedFrame f = prepareFusedFrame(s);
  ASSERT_EQ(f.job.meshes.size(), 1u);
  EXPECT_FLOAT_EQ(f.meshes[0]->positions[1].x, 10.0f);
  EXPECT_FLOAT_EQ(f.meshes[0]->positions[1].z, 7.0f);
  EXPECT_EQ(f.job.meshes[0].colour, glm::dvec3(0.2, 0.4, 0.6));
  s.meshes[0].color.a = 0.5;
  s.meshes[0].where = "scene.json:9 (/meshes/0)";
  try {
    prepareFusedFrame(s);
    FAIL() << "translucent mesh accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scene.json:9 (/meshes/0): the mesh is translucent"),
              std::string::npos) << e.what();
  }
}

TEST(FusedFrame, SingleVolumeRendererPointsToFusion) {
  try {
    prepareFrame(twoPhantoms());
    FAIL() << "two volumes accepted by the single-volume setup";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fused renderer"), std::string::npos) << e.what();
  }
}

TEST(FusedFrame, DefaultCameraFramesEveryVolume) {
  Scene s = twoPhantoms();
  s.volumes[1].transform[3] = glm::dvec4(400.0, 0.0, 0.0, 1.0);
  const FusedFrame f = prepareFusedFrame(s);
  const glm::dvec3 target = f.job.camera.target;
  EXPECT_GT(target.x, 100.0);  // between the two, not on the first
}

}  // namespace
}  // namespace easel
