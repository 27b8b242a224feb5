// Clipping in the GPU A-buffer's resolve against the CPU reference: volumes cut, meshes whole.
#include <gtest/gtest.h>

#include "fusion/abuffer/abuffer_reference.h"
#include "fusion/abuffer/abuffer_renderer.h"
#include "tests/abuffer/hybrid_scenes.h"
#include "tests/raycast/gpu_fixture.h"

namespace easel::test {
namespace {

using ABufferClipping = GpuTest;

TEST_F(ABufferClipping, ResolveMatchesTheReference) {
  for (bool orthographic : {true, false}) {
    HybridScene s;
    axisCamera(s.job, 32, orthographic);
    s.addMesh(quadY(4.0, -15.3, 14.1, -13.2, 12.7), {0.9, 0.3, 0.3, 0.3});
    s.addVolume(constantCube(100.0), flatTf({0.2, 0.9, 0.4}, 0.05));
    Clipping& c = s.job.fused.settings.clipping;
    c.planes = {{{3.3, 0.0, 0.0}, {1.0, 0.0, 0.0}}};
    c.cropBox = CropBox{{-30.0, -6.3, -7.7}, {30.0, 30.0, 30.0}};
    const Image want = renderHybridReference(s.job, nullptr, 2);
    ABufferRenderer renderer;
    ABufferOptions o;
    o.method = ABufferMethod::PpAOPpDP;
    const Image got = renderer.render(s.job, o, nullptr);
    // Float against double over a few dozen samples and one fragment (EyeInsideTheVolume's
    // bound in abuffer_gpu_test.cpp).
    EXPECT_LE(compareImages(got, want).maxError, 2e-4) << (orthographic ? "ortho" : "persp");
    // The cut shows: the unclipped frame differs.
    HybridJob plain = s.job;
    plain.fused.settings.clipping = {};
    EXPECT_GT(compareImages(renderHybridReference(plain, nullptr, 2), want).maxError, 0.01);
  }
}

}  // namespace
}  // namespace easel::test
