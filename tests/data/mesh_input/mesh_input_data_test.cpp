// Mesh inputs from the shared studies (label data): the AFQ tractography TRX with its b0 volume
// (both RAS files, both converted to LPS: the streamlines must lie inside the volume), tubes
// around all of it, and a TotalSegmentator aorta mask's surface in its CT's frame.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "data/geometry/tube_mesh.h"
#include "data/io/label_surface.h"
#include "data/io/load_volume.h"
#include "data/io/trx_file.h"
#include "tests/support/data_root.h"
#include "tests/support/mesh_checks.h"

namespace easel::test {
namespace {

constexpr const char* kTracts =
    "dwi-tracts-afq-niivue/sub-01_ses-01_dwi_space-RASMM_model-probCSD_algo-AFQ_tractography.trx";
constexpr const char* kB0 = "dwi-tracts-afq-niivue/sub-01_ses-01_dwi_desc-b0_dwi.nii.gz";

void expectInside(const Mesh& m, const Bounds& b, double margin) {
  std::size_t outside = 0;
  for (const glm::vec3& p : m.positions)
    for (int a = 0; a < 3; ++a)
      if (p[a] < b.min[a] - margin || p[a] > b.max[a] + margin) {
        if (outside++ < 5)
          ADD_FAILURE() << "vertex (" << p.x << ", " << p.y << ", " << p.z
                        << ") outside the volume's world bounds";
        break;
      }
  EXPECT_EQ(outside, 0u);
}

TEST(TrxData, AfqTractsLieInTheirB0Volume) {
  EASEL_REQUIRE_DATA(tracts, kTracts);
  EASEL_REQUIRE_DATA(b0Path, kB0);
  const Mesh m = loadTrx(tracts);
  EXPECT_EQ(m.polylines.size(), 508u);
  EXPECT_EQ(m.positions.size(), 141447u);
  EXPECT_TRUE(m.triangles.empty());
  std::size_t used = 0;
  for (const auto& line : m.polylines) {
    EXPECT_GE(line.size(), 2u);
    used += line.size();
  }
  EXPECT_EQ(used, 141447u);
  const Volume b0 = loadVolume(b0Path);
  expectInside(m, b0.worldBounds(), 0.0);
  // Tracked inside the brain: nearly every vertex falls in a voxel with signal (b0 > 300; the
  // background is below 40). Mirroring y puts 7% of them outside, mirroring z 25%.
  const glm::dmat4 toIndex = glm::inverse(b0.voxelToWorld);
  std::size_t inBrain = 0;
  for (const glm::vec3& p : m.positions) {
    const glm::dvec3 q(toIndex * glm::dvec4(glm::dvec3(p), 1.0));
    const int i = int(std::lround(q.x)), j = int(std::lround(q.y)), k = int(std::lround(q.z));
    if (b0.valueClamped(i, j, k) > 300.0) ++inBrain;
  }
  EXPECT_GT(double(inBrain), 0.99 * double(m.positions.size()));
  EXPECT_EQ(loadMesh(tracts).positions, m.positions);

  TubeOptions tube;
  tube.radius = 0.4;
  tube.sides = 6;
  const Mesh tubes = tubesFromPolylines(m, tube);
  EXPECT_GT(tubes.triangles.size(), 0u);
  EXPECT_EQ(tubes.normals.size(), tubes.positions.size());
  expectInside(tubes, b0.worldBounds(), tube.radius);
}

TEST(LabelSurfaceData, AortaMaskInItsCtFrame) {
  EASEL_REQUIRE_DATA(maskPath, "cta-aorta-chest-totalseg/aorta_crop/aorta.nii.gz");
  EASEL_REQUIRE_DATA(ctPath, "cta-aorta-chest-totalseg/aorta_crop/ct_cropped.nii.gz");
  const Volume mask = loadVolume(maskPath);
  const Volume ct = loadVolume(ctPath);
  const Mesh m = labelSurface(mask, {1});
  EXPECT_GT(m.triangles.size(), 1000u);
  // The enclosed volume is the mask's voxels' volume (less what the surface cuts off corners).
  std::size_t voxels = 0;
  const auto& d = mask.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) voxels += mask.stored(i, j, k) == 1;
  const double voxelVolume = std::abs(glm::determinant(glm::dmat3(mask.voxelToWorld)));
  EXPECT_NEAR(signedVolume(m), double(voxels) * voxelVolume, 0.05 * double(voxels) * voxelVolume);
  EXPECT_EQ(edgeDefects(m), 0u);
  EXPECT_GT(signedVolume(m), 0.0);
  expectInside(m, mask.worldBounds(), 1e-3);
  expectInside(m, ct.worldBounds(), 1e-3);
}

}  // namespace
}  // namespace easel::test
