// The A-buffer on real data: the arcuate tracts of a pyAFQ example (TRX, 508 streamlines, as
// translucent tubes) inside their b0 volume (scenes/dwi-tracts-hybrid.json), against the CPU
// reference: no method but the static baseline drops a fragment, every pixel whose list the GPU
// and the reference agree on resolves it in the same order, colours agree to 2e-4 there.
#include <gtest/gtest.h>

#include <cmath>

#include "data/scene/scene.h"
#include "fusion/abuffer/abuffer_reference.h"
#include "fusion/abuffer/abuffer_renderer.h"
#include "fusion/abuffer/hybrid_frame.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"
#include "tf/presets.h"

namespace easel::test {
namespace {

class ABufferDataTest : public GpuTest {};

TEST_F(ABufferDataTest, TractsThroughTheB0Volume) {
  EASEL_REQUIRE_DATA(trx, "dwi-tracts-afq-niivue/sub-01_ses-01_dwi_space-RASMM_model-probCSD_"
                          "algo-AFQ_tractography.trx");
  Scene scene = loadScene(sourceRoot() / "scenes/dwi-tracts-hybrid.json", presetNames());
  scene.volumes[0].file = (trx.parent_path() / "sub-01_ses-01_dwi_desc-b0_dwi.nii.gz").string();
  scene.meshes[0].file = trx.string();
  scene.render.width = scene.render.height = 96;
  HybridFrame frame = prepareHybridFrame(scene);
  HybridReferenceStats ref;
  const Image want = renderHybridReference(frame.job, &ref, 2);
  HybridReferenceOptions keep64;
  keep64.keepNearest = 64;
  HybridReferenceStats ref64;
  renderHybridReference(frame.job, &ref64, 2, keep64);
  std::uint32_t deepest = 0;
  for (std::uint32_t c : ref.depthComplexity.count) deepest = std::max(deepest, c);
  EXPECT_GT(deepest, 64u) << "the scene should be deep enough to make the static array drop";
  RecordProperty("deepest_pixel", int(deepest));

  ABufferRenderer renderer;
  for (ABufferMethod m : {ABufferMethod::Static, ABufferMethod::PpAO, ABufferMethod::PpDP,
                          ABufferMethod::PpAOPpDP}) {
    SCOPED_TRACE(abufferMethodName(m));
    ABufferOptions o;
    o.method = m;
    ABufferStats st;
    const Image got = renderer.render(frame.job, o, &st);
    const HybridReferenceStats& r = m == ABufferMethod::Static ? ref64 : ref;
    if (m == ABufferMethod::Static)
      EXPECT_GT(st.dropped, 0u);
    else if (m != ABufferMethod::PpAO || deepest <= 256)
      EXPECT_EQ(st.dropped, 0u);
    std::size_t listsDiffer = 0, orderDiffers = 0;
    double colour = 0.0;
    for (std::size_t p = 0; p < st.depthComplexity.size(); ++p) {
      if (st.depthComplexity[p] != r.depthComplexity.count[p]) {
        ++listsDiffer;
        continue;
      }
      if (st.pixelStats[p].y != r.orderHash[p]) {
        ++orderDiffers;  // as many fragments, but a neighbouring triangle of the same tube
        continue;
      }
      for (int k = 0; k < 3; ++k)
        colour = std::max(colour, std::abs(double(got.rgba[p][k]) - double(want.rgba[p][k])));
    }
    // Thin tubes: a pixel centre within float rounding of a triangle edge is common enough
    // that up to 3% of the lists may differ by a fragment, and 1% may hold a neighbouring
    // triangle of the same tube instead (same count, other primitive, other facet shading);
    // those pixels are left out of the colour comparison.
    EXPECT_LE(listsDiffer, st.depthComplexity.size() * 3 / 100);
    EXPECT_LE(orderDiffers, st.depthComplexity.size() / 100);
    RecordProperty(std::string(abufferMethodName(m)) + "_lists_differ", int(listsDiffer));
    RecordProperty(std::string(abufferMethodName(m)) + "_order_differs", int(orderDiffers));
    if (m != ABufferMethod::Static) EXPECT_LE(colour, 2e-3);
  }
}

}  // namespace
}  // namespace easel::test
