// Vessel shifts on a real CT angiography crop (shared data, TotalSegmentator's aorta report: an
// aortic dissection, true lumen ~470 HU, false lumen ~230 HU, branches 345-520 HU) with its
// lumen masks as ground truth: per vessel the fraction of the lumen drawn and the apparent-to-
// true diameter (classify/vessel_metrics.h, measureMask) with the ct-vessels preset, the narrow
// widget alone and the narrow widget shifted; goldens of the last two.
#include <gtest/gtest.h>

#include <cstdio>

#include "data/io/load_volume.h"
#include "renderer/frame_setup.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/classify/vessel_test_util.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"
#include "tests/support/golden.h"
#include "tf/presets.h"

namespace easel {
namespace {

using VesselData = test::GpuTest;

const char* const kMasks[] = {"aorta_true_lumen",          "aorta_false_lumen",
                              "brachiocephalic_trunk",     "common_carotid_artery_left",
                              "subclavian_artery_left",    "celiac_trunk",
                              "superior_mesenteric_artery"};

TEST_F(VesselData, CtaLumensWithAndWithoutShifts) {
  EASEL_REQUIRE_DATA(dir, "cta-aorta-chest-totalseg/aorta_crop");
  Scene scene = sceneForInput((test::sourceRoot() / "scenes/cta-vessel-shifts.json").string());
  scene.volumes[0].file = (dir / "ct_cropped.nii.gz").string();  // the configured data root
  scene.volumes[0].vesselShift.cache = false;  // measured here, not read from a user's cache
  scene.render.width = scene.render.height = 160;
  Frame frame = prepareFrame(scene);
  const Volume& ct = *frame.volume;
  const VesselShiftStats& st = frame.shiftStats;
  std::printf(
      "[ figures  ] CTA tuning: %d coarse + %d fine candidates, sigma %.1f mm; search "
      "%.0f ms, raw vesselness %.0f ms, regularisation %.0f ms; shifts in [%.0f, %.0f] "
      "HU\n",
      st.coarseCandidates, st.fineCandidates, st.searchSigma, st.searchMilliseconds,
      st.weightMilliseconds, st.regulariseMilliseconds, st.minShift, st.maxShift);

  const Widget narrow = frame.job.tf.widgets()[std::size_t(frame.job.vesselShift.widget)];
  const TransferFunction presetTf = presetTransferFunction("ct-vessels");
  const Widget preset =
      presetTf.widgets()[std::size_t(vesselWidgetIndex(presetTf, "contrast", "ct-vessels"))];
  const ScalarGrid& field = *frame.job.vesselShift.field;
  struct Method {
    const char* name;
    OpacityAt opacity;
    double threshold;
  };
  const Method methods[] = {
      {"ct-vessels preset", test::vesselOpacity(ct, preset), visibilityThreshold(preset.opacity)},
      {"narrow (global)", test::vesselOpacity(ct, narrow), visibilityThreshold(narrow.opacity)},
      {"narrow + shifts", test::vesselOpacity(ct, narrow, &field),
       visibilityThreshold(narrow.opacity)}};
  std::printf("[ figures  ] %-28s %8s  %-20s %-20s %-20s\n", "lumen mask", "voxels",
              methods[0].name, methods[1].name, methods[2].name);
  double visible[3] = {0, 0, 0}, total = 0;
  MaskMetrics falseLumen[3], subclavian[3];
  for (const char* name : kMasks) {
    const Volume mask = loadVolume(dir / (std::string(name) + ".nii.gz"));
    std::printf("[ figures  ] %-28s", name);
    for (int m = 0; m < 3; ++m) {
      const MaskMetrics r = measureMask(ct, mask, methods[m].opacity, methods[m].threshold, name);
      if (m == 0) std::printf(" %8zu ", r.maskVoxels);
      std::printf(" %5.1f%% / %4.2f       ", 100.0 * r.visibleFraction, r.equivalentDiameterRatio);
      visible[m] += double(r.visibleInMask);
      if (m == 0) total += double(r.maskVoxels);
      if (std::string(name) == "aorta_false_lumen") falseLumen[m] = r;
      if (std::string(name) == "subclavian_artery_left") subclavian[m] = r;
    }
    std::printf("\n");
  }
  std::printf("[ figures  ] %-28s %8.0f ", "all lumen voxels", total);
  for (int m = 0; m < 3; ++m) std::printf(" %5.1f%%              ", 100.0 * visible[m] / total);
  std::printf("\n");
  // Shifts recover the dimmer tubular branches that the narrow widget alone loses (the left
  // subclavian, ~345 HU) and draw more of the lumens overall. They do not recover the false
  // lumen (~230 HU): a crescent around the true lumen, not a tube, so vesselness does not
  // respond to it (docs/vessels.md, "Limits").
  EXPECT_GT(subclavian[2].visibleFraction, subclavian[1].visibleFraction + 0.15);
  EXPECT_GT(subclavian[2].equivalentDiameterRatio, subclavian[1].equivalentDiameterRatio);
  EXPECT_GT(visible[2], visible[1]);
  EXPECT_LT(falseLumen[1].visibleFraction, 0.05);

  // Goldens: the narrow widget alone and shifted (each against the reference).
  frame.job.camera = Camera::framing(ct.worldBounds(), {0.0, -1.0, 0.0}, {0.0, 0.0, 1.0}, 30.0);
  for (double k : {0.0, 1.0}) {
    frame.job.vesselShift.strength = k;
    const std::string what = k == 0.0 ? "cta-vessels-global" : "cta-vessels-shifted";
    GpuRaycaster gpu;
    const Image image = gpu.render(frame.job);
    EXPECT_TRUE(test::matchesGolden(image, what));
  }
}

}  // namespace
}  // namespace easel
