// The A-buffer on real data, against the CPU reference: the arcuate tracts of a pyAFQ example
// (TRX, 508 streamlines, as translucent tubes) inside their b0 volume
// (scenes/dwi-tracts-hybrid.json), and a CTA with the surfaces of two of its masks
// (scenes/cta-aorta-masks-hybrid.json). No method but the static baseline (and ppAO alone,
// beyond 256) drops a fragment.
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

// Every method against the reference on this frame. Pixels whose lists differ from the
// reference's (a pixel centre within float rounding of an edge: common with thin tubes, at most
// 3%) or hold a neighbouring facet instead (same count, other primitive: at most 1%) are left
// out of the colour comparison; elsewhere colours agree to 2e-3.
void compareMethods(const HybridJob& job) {
  HybridReferenceStats ref;
  const Image want = renderHybridReference(job, &ref, 2);
  HybridReferenceOptions keep64;
  keep64.keepNearest = 64;
  HybridReferenceStats ref64;
  renderHybridReference(job, &ref64, 2, keep64);
  std::uint32_t deepest = 0;
  for (std::uint32_t c : ref.depthComplexity.count) deepest = std::max(deepest, c);
  ::testing::Test::RecordProperty("deepest_pixel", int(deepest));
  ABufferRenderer renderer;
  for (ABufferMethod m : {ABufferMethod::Static, ABufferMethod::PpAO, ABufferMethod::PpDP,
                          ABufferMethod::PpAOPpDP}) {
    SCOPED_TRACE(abufferMethodName(m));
    ABufferOptions o;
    o.method = m;
    ABufferStats st;
    const Image got = renderer.render(job, o, &st);
    const HybridReferenceStats& r = m == ABufferMethod::Static ? ref64 : ref;
    if (m == ABufferMethod::Static) {
      EXPECT_EQ(st.dropped > 0, deepest > 64);
    } else if (m != ABufferMethod::PpAO || deepest <= 256) {
      EXPECT_EQ(st.dropped, 0u);
    }
    std::size_t listsDiffer = 0, orderDiffers = 0;
    double colour = 0.0;
    for (std::size_t p = 0; p < st.depthComplexity.size(); ++p) {
      if (st.depthComplexity[p] != r.depthComplexity.count[p]) {
        ++listsDiffer;
        continue;
      }
      if (st.pixelStats[p].y != r.orderHash[p]) {
        ++orderDiffers;
        continue;
      }
      for (int k = 0; k < 3; ++k)
        colour = std::max(colour, std::abs(double(got.rgba[p][k]) - double(want.rgba[p][k])));
    }
    EXPECT_LE(listsDiffer, st.depthComplexity.size() * 3 / 100);
    EXPECT_LE(orderDiffers, st.depthComplexity.size() / 100);
    ::testing::Test::RecordProperty(std::string(abufferMethodName(m)) + "_lists_differ",
                                    int(listsDiffer));
    ::testing::Test::RecordProperty(std::string(abufferMethodName(m)) + "_order_differs",
                                    int(orderDiffers));
    if (m != ABufferMethod::Static) {
      EXPECT_LE(colour, 2e-3);
    }
  }
}

TEST_F(ABufferDataTest, TractsThroughTheB0Volume) {
  EASEL_REQUIRE_DATA(trx, "dwi-tracts-afq-niivue/sub-01_ses-01_dwi_space-RASMM_model-probCSD_"
                          "algo-AFQ_tractography.trx");
  Scene scene = loadScene(sourceRoot() / "scenes/dwi-tracts-hybrid.json", presetNames());
  scene.volumes[0].file = (trx.parent_path() / "sub-01_ses-01_dwi_desc-b0_dwi.nii.gz").string();
  scene.meshes[0].file = trx.string();
  scene.render.width = scene.render.height = 96;
  const HybridFrame frame = prepareHybridFrame(scene);
  compareMethods(frame.job);
}

// A CT and its masks make a hybrid scene: the surfaces of two TotalSegmentator masks
// (discrete flying edges, smoothed) inside the CTA crop.
TEST_F(ABufferDataTest, ACtAndTheSurfacesOfItsMasks) {
  EASEL_REQUIRE_DATA(dir, "cta-aorta-chest-totalseg/aorta_crop");
  Scene scene = loadScene(sourceRoot() / "scenes/cta-aorta-masks-hybrid.json", presetNames());
  scene.volumes[0].file = (dir / "ct_cropped.nii.gz").string();
  scene.meshes[0].file = (dir / "aorta.nii.gz").string();
  scene.meshes[1].file = (dir / "vertebrae_T12.nii.gz").string();
  scene.render.width = scene.render.height = 64;
  const HybridFrame frame = prepareHybridFrame(scene);
  ASSERT_EQ(frame.job.meshes.size(), 2u);
  for (const TranslucentMesh& m : frame.job.meshes) EXPECT_GT(m.mesh->triangles.size(), 1000u);
  compareMethods(frame.job);
}

}  // namespace
}  // namespace easel::test
