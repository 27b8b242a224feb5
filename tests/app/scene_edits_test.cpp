// The scene panel's model (app/viewer/scene_edits.h): placements turn about the object's centre
// and compose after the scene's transform, hidden objects leave the job, and the edits written
// into the scene are what the job draws.
#include "app/viewer/scene_edits.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "data/error.h"

namespace easel {
namespace {

glm::dvec3 apply(const glm::dmat4& m, const glm::dvec3& p) { return glm::dvec3(m * glm::dvec4(p, 1)); }

TEST(ObjectPlacement, TurnsAboutTheCentreAndThenMoves) {
  ObjectPlacement p;
  const glm::dvec3 c(10, 20, 30);
  EXPECT_EQ(p.matrix(c), glm::dmat4(1.0));
  p.rotate = {0, 0, 90};
  EXPECT_NEAR(glm::distance(apply(p.matrix(c), c), c), 0.0, 1e-12);
  // +x from the centre turns to +y about z.
  EXPECT_NEAR(glm::distance(apply(p.matrix(c), c + glm::dvec3(1, 0, 0)), c + glm::dvec3(0, 1, 0)),
              0.0, 1e-12);
  p.translate = {5, 0, 0};
  EXPECT_NEAR(glm::distance(apply(p.matrix(c), c), c + glm::dvec3(5, 0, 0)), 0.0, 1e-12);
  // x first, then y: (0, 1, 0) turns to (0, 0, 1) about x, then to (1, 0, 0) about y.
  ObjectPlacement xy;
  xy.rotate = {90, 90, 0};
  EXPECT_NEAR(glm::distance(apply(xy.matrix(glm::dvec3(0)), {0, 1, 0}), glm::dvec3(1, 0, 0)), 0.0,
              1e-12);
}

struct Fixture {
  Scene scene;
  std::vector<std::unique_ptr<Volume>> volumes;
  Mesh mesh;
  FusedJob job;
  std::vector<Volume*> pointers;

  Fixture() {
    scene.volumes.resize(3);
    scene.volumes[1].visible = false;  // not loaded: not in the job
    scene.volumes[2].transform = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 7));
    scene.meshes.resize(1);
    for (int i = 0; i < 2; ++i) {
      volumes.push_back(std::make_unique<Volume>(std::array<int, 3>{4, 4, 4}, VoxelType::F32));
      pointers.push_back(volumes.back().get());
      FusedVolume fv;
      fv.volume = volumes.back().get();
      fv.name = "v" + std::to_string(i);
      job.volumes.push_back(fv);
    }
    volumes[1]->voxelToWorld = scene.volumes[2].transform;
    mesh.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
    mesh.triangles = {{0, 1, 2}};
    job.meshes.push_back({&mesh, glm::dvec3(1, 0, 0), "m"});
  }
};

TEST(SceneEdits, MapsTheLoadedObjectsToTheirSceneEntries) {
  Fixture f;
  SceneEdits edits(f.scene, f.job, f.pointers, {0.5});
  ASSERT_EQ(edits.volumes().size(), 2u);
  EXPECT_EQ(edits.volumes()[0].entry, 0);
  EXPECT_EQ(edits.volumes()[1].entry, 2);  // entry 1 is hidden in the scene
  ASSERT_EQ(edits.meshes().size(), 1u);
  EXPECT_DOUBLE_EQ(edits.meshes()[0].opacity, 0.5);
  EXPECT_TRUE(edits.translucent());
}

TEST(SceneEdits, HiddenObjectsLeaveTheJobAndEveryVolumeHiddenIsRefused) {
  Fixture f;
  SceneEdits edits(f.scene, f.job, f.pointers, {});
  edits.volumes()[0].visible = false;
  FusedJob job;
  edits.apply(job);
  ASSERT_EQ(job.volumes.size(), 1u);
  EXPECT_EQ(job.volumes[0].name, "v1");
  EXPECT_EQ(job.meshes.size(), 1u);
  edits.volumes()[1].visible = false;
  EXPECT_THROW(edits.apply(job), Error);
  HybridJob hybrid;  // meshes alone are drawn by the A-buffer
  edits.apply(hybrid);
  EXPECT_TRUE(hybrid.fused.volumes.empty());
  EXPECT_EQ(hybrid.meshes.size(), 1u);
  edits.meshes()[0].visible = false;
  EXPECT_THROW(edits.apply(hybrid), Error);
}

TEST(SceneEdits, PlacementsMoveTheDrawnObjectsAndComposeInTheScene) {
  Fixture f;
  SceneEdits edits(f.scene, f.job, f.pointers, {});
  VolumeEdit& v = edits.volumes()[1];
  const glm::dmat4 loaded = f.volumes[1]->voxelToWorld;
  v.placement.translate = {1, 2, 3};
  edits.place(v);
  EXPECT_EQ(f.volumes[1]->voxelToWorld,
            glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) * loaded);
  MeshEdit& m = edits.meshes()[0];
  m.placement.translate = {0, 0, 10};
  const Mesh* before = m.drawn();
  edits.place(m);
  EXPECT_NE(m.drawn(), before);  // a new mesh: the renderers upload it again
  EXPECT_EQ(m.drawn()->positions[1], glm::vec3(2, 0, 10));
  EXPECT_EQ(f.mesh.positions[1], glm::vec3(2, 0, 0));  // the loaded mesh is kept
  m.placement = {};
  edits.place(m);
  EXPECT_EQ(m.drawn(), &f.mesh);

  m.colour = {0, 1, 0};
  m.opacity = 0.25;
  m.placement.translate = {0, 0, 10};
  edits.place(m);
  Scene saved = f.scene;
  edits.writeTo(saved);
  // The scene's own transform first, then the edit.
  EXPECT_EQ(saved.volumes[2].transform,
            glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) * f.scene.volumes[2].transform);
  EXPECT_EQ(saved.volumes[0].transform, glm::dmat4(1.0));
  EXPECT_EQ(saved.meshes[0].color, glm::dvec4(0, 1, 0, 0.25));
  EXPECT_EQ(saved.meshes[0].transform, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 10)));
  EXPECT_FALSE(saved.volumes[1].visible);
}

}  // namespace
}  // namespace easel
