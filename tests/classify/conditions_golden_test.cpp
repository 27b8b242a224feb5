// Golden images of spatial conditions, each also checked against the CPU reference (the
// reference is the authority; the golden catches any change): the air-pocket phantom and a real
// CT angiography crop, unconditioned, opacity-conditioned and desaturation-conditioned.
#include "tests/classify/conditions_golden.h"

#include <gtest/gtest.h>

#include "renderer/frame_setup.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"

namespace easel {
namespace {

using ConditionsGolden = test::GpuTest;

TEST_F(ConditionsGolden, AirPocketPhantom) {
  Scene scene = sceneForInput((test::sourceRoot() / "scenes/air-pockets.json").string());
  scene.volumes[0].phantomOptions.dims = {96, 96, 96};
  test::expectConditionGoldens(scene, "air-pockets");
}

}  // namespace
}  // namespace easel
