// Spatial conditions on a real CT angiography crop (shared data): "air near blood" keeps the air
// beside contrast-filled vessels. Goldens of the three renderings, each against the reference.
#include <gtest/gtest.h>

#include "renderer/frame_setup.h"
#include "tests/classify/conditions_golden.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"

namespace easel {
namespace {

using ConditionsData = test::GpuTest;

TEST_F(ConditionsData, CtaAirNearBlood) {
  EASEL_REQUIRE_DATA(file, "cta-aorta-chest-totalseg/aorta_crop/ct_cropped.nii.gz");
  Scene scene = sceneForInput((test::sourceRoot() / "scenes/cta-air-near-blood.json").string());
  scene.volumes[0].file = file.string();  // the configured data root, not the scene's path
  test::expectConditionGoldens(scene, "cta-air-near-blood");
}

}  // namespace
}  // namespace easel
