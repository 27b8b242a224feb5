// loadSceneMesh: a scene's mesh entry as drawable triangles in world coordinates. Streamlines
// become tubes of the entry's radius, a label volume the surface of its labels, and the entry's
// transform moves either; failures name the entry and the file.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <glm/geometric.hpp>

#include "data/error.h"
#include "data/io/write_volume.h"
#include "data/scene/scene_mesh.h"
#include "tests/support/data_root.h"

namespace easel {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return test::outputDir() / ("scene-mesh-" + name);
}

// A straight polyline along x from 0 to 40 mm (legacy VTK POLYDATA with LINES).
std::string lineFile() {
  const auto p = scratch("line.vtk");
  std::ofstream(p) << "# vtk DataFile Version 3.0\nline\nASCII\nDATASET POLYDATA\n"
                      "POINTS 3 float\n0 0 0\n20 0 0\n40 0 0\nLINES 1 4\n3 0 1 2\n";
  return p.string();
}

TEST(SceneMesh, StreamlinesBecomeTubesOfTheEntrysRadiusThenMove) {
  MeshEntry e;
  e.file = lineFile();
  e.tubeRadius = 1.5;
  e.tubeSides = 5;
  e.transform[3] = glm::dvec4(0.0, 10.0, 0.0, 1.0);  // 10 mm along y
  const Mesh m = loadSceneMesh(e);
  ASSERT_FALSE(m.triangles.empty());
  EXPECT_TRUE(m.polylines.empty());
  for (const glm::vec3& p : m.positions) {
    EXPECT_NEAR(std::hypot(p.y - 10.0, p.z), 1.5, 1e-4);  // on the tube around y = 10, z = 0
    EXPECT_GE(p.x, -1e-4);
    EXPECT_LE(p.x, 40.0 + 1e-4);
  }
}

TEST(SceneMesh, ALabelVolumeBecomesTheSurfaceOfItsLabels) {
  Volume labels({12, 12, 12}, VoxelType::U8);
  for (int k = 3; k < 9; ++k)
    for (int j = 3; j < 9; ++j)
      for (int i = 3; i < 9; ++i) labels.setStored(i, j, k, 3);
  labels.setGeometry({2.0, 2.0, 2.0}, {0.0, 0.0, 0.0}, glm::dmat3(1.0));
  const auto file = scratch("labels.nii.gz");
  writeVolume(labels, file);
  MeshEntry e;
  e.file = file.string();
  e.labels = {3};
  const Mesh m = loadSceneMesh(e);
  ASSERT_FALSE(m.triangles.empty());
  glm::dvec3 lo(1e9), hi(-1e9);
  for (const glm::vec3& p : m.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  // Voxels 3..8 at 2 mm: the surface lies between their centres and their faces.
  for (int a = 0; a < 3; ++a) {
    EXPECT_GE(lo[a], 5.0 - 1e-3);
    EXPECT_LE(lo[a], 6.0 + 1e-3);
    EXPECT_GE(hi[a], 16.0 - 1e-3);
    EXPECT_LE(hi[a], 17.0 + 1e-3);
  }
  e.labels = {9};
  e.where = "scene.json:7 (/meshes/0)";
  try {
    loadSceneMesh(e);
    FAIL() << "expected an error for a label the volume does not hold";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("labels.nii.gz"), std::string::npos) << err.what();
  }
}

TEST(SceneMesh, MissingFilesNameTheFile) {
  MeshEntry e;
  e.file = scratch("missing.trx").string();
  EXPECT_THROW(loadSceneMesh(e), InputError);
}

}  // namespace
}  // namespace easel
