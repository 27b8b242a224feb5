// Clipping in the A-buffer's CPU reference: the cut narrows the volumes' intervals between
// fragments on the same lattice and leaves the meshes whole, so a ray the cut removes from the
// volume shows the meshes alone, bit for bit, and a ray it does not touch is unchanged.
#include <gtest/gtest.h>

#include "fusion/abuffer/abuffer_reference.h"
#include "tests/abuffer/hybrid_scenes.h"

namespace easel::test {
namespace {

// A translucent quad inside a constant cube ([-10, 10]^3), seen along +y.
HybridScene quadInCube(bool withVolume) {
  HybridScene s;
  axisCamera(s.job, 32, true);
  s.addMesh(quadY(4.0, -15.3, 14.1, -13.2, 12.7), {0.9, 0.3, 0.3, 0.3});
  if (withVolume) s.addVolume(constantCube(100.0), flatTf({0.2, 0.9, 0.4}, 0.05));
  return s;
}

TEST(HybridClipping, EverythingClippedAwayLeavesTheMeshes) {
  HybridScene s = quadInCube(true);
  s.job.fused.settings.clipping.cropBox = CropBox{glm::dvec3(50.0), glm::dvec3(60.0)};
  const Image meshesOnly = renderHybridReference(quadInCube(false).job, nullptr, 2);
  const Image cut = renderHybridReference(s.job, nullptr, 2);
  EXPECT_EQ(compareImages(cut, meshesOnly).maxError, 0.0);
}

TEST(HybridClipping, PlaneParallelToTheRaysKeepsOneSideExactly) {
  HybridScene s = quadInCube(true);
  const Image plain = renderHybridReference(s.job, nullptr, 2);
  const Image meshesOnly = renderHybridReference(quadInCube(false).job, nullptr, 2);
  s.job.fused.settings.clipping.planes = {{{3.3, 0.0, 0.0}, {1.0, 0.0, 0.0}}};  // keep x >= 3.3
  const Image cut = renderHybridReference(s.job, nullptr, 2);
  int kept = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const Ray r = cameraRay(s.job.fused.camera, x, y, 32, 32);
      const bool keep = r.origin.x >= 3.3;
      kept += keep;
      EXPECT_EQ(cut.at(x, y), keep ? plain.at(x, y) : meshesOnly.at(x, y)) << x << "," << y;
    }
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, 32 * 32);
}

}  // namespace
}  // namespace easel::test
