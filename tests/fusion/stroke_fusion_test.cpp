// The stroke study's T1, T2 and FLAIR fused with artificial rigid transforms (each its own
// rotation and shift, as if registered from separate sessions): the BSP raycaster and the
// brute-force GPU baseline against the brute-force CPU reference.
#include <gtest/gtest.h>

#include <cstdio>

#include "data/io/load_volume.h"
#include "fusion/render/fused_raycaster.h"
#include "fusion/render/fused_reference.h"
#include "tests/fusion/fused_scenes.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"
#include "tests/support/golden.h"

namespace easel {
namespace {

using StrokeFusion = test::GpuTest;

// A rotation about the volume's own centre, then a shift (mm).
glm::dmat4 aboutCentre(const Volume& v, double degrees, glm::dvec3 axis, glm::dvec3 shift) {
  const glm::dvec3 c = v.worldBounds().centre();
  return test::rigid(0.0, {0, 0, 1}, c + shift) * test::rigid(degrees, axis, {0, 0, 0}) *
         test::rigid(0.0, {0, 0, 1}, -c);
}

TEST_F(StrokeFusion, T1T2FlairWithRigidTransformsMatchTheReference) {
  EASEL_REQUIRE_DATA(dir, "mr-multicontrast-stroke");
  test::FusedScene s;
  test::smallSettings(s.job, 96);
  s.job.settings.step = 1.0;
  const Volume t1 = loadVolume(dir / "T1.nii.gz");
  const Volume t2 = loadVolume(dir / "T2.nii.gz");
  const Volume flair = loadVolume(dir / "FLAIR.nii.gz");
  // T1: grey-white matter in grey; T2: CSF and the lesion (bright) in blue; FLAIR: the lesion
  // and white-matter hyperintensities (bright, CSF dark) in red.
  s.add(t1, glm::dmat4(1.0),
        TransferFunction({{60.0, {0.8, 0.8, 0.8, 0.0}}, {200.0, {1.0, 1.0, 1.0, 0.05}}}));
  s.add(t2, aboutCentre(t2, 4.0, {0.0, 0.0, 1.0}, {3.0, -2.0, 1.0}),
        TransferFunction({{120.0, {0.1, 0.3, 1.0, 0.0}}, {230.0, {0.3, 0.6, 1.0, 0.12}}}));
  s.add(flair, aboutCentre(flair, -6.0, {1.0, 0.2, 0.0}, {-2.0, 4.0, 2.5}),
        TransferFunction({{140.0, {1.0, 0.2, 0.1, 0.0}}, {230.0, {1.0, 0.5, 0.2, 0.3}}}));
  s.frame({0.2, 1.0, -0.3});
  FusedRaycaster gpu;
  FusedStats st;
  const Image bsp = gpu.render(s.job, &st);
  const Image brute = gpu.render(s.job, nullptr, FusionMode::BruteForce);
  const Image ref = renderFusedReference(s.job);
  for (const auto& [name, img] : {std::pair{"bsp", &bsp}, std::pair{"brute-force", &brute}}) {
    const ImageError e = compareImages(*img, ref);
    std::printf("[stroke %s] rmse %.2e max %.2e over-1/255 %.4f (%d regions)\n", name, e.rmse,
                e.maxError, e.fractionOver1of255, st.regions);
    EXPECT_LT(e.rmse, 1e-4) << name;
    EXPECT_LT(e.maxError, 8e-3) << name;
    EXPECT_LE(e.fractionOver1of255, 0.001) << name;
  }
  EXPECT_TRUE(test::matchesGolden(bsp, "stroke-t1-t2-flair"));
  EXPECT_EQ(st.visibleVolumes, 3);
  EXPECT_GE(st.regions, 3);
}

}  // namespace
}  // namespace easel
