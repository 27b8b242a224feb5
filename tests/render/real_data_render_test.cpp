// Real studies through the whole path: load, render on the GPU, compare with the CPU reference.
#include <gtest/gtest.h>

#include "renderer/frame_setup.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/data_root.h"
#include "tests/support/golden.h"

namespace easel {
namespace {

using RealDataRender = test::GpuTest;

Frame frameFor(const std::filesystem::path& file, const std::string& preset, int size) {
  Scene scene;
  VolumeEntry e;
  e.file = file.string();
  e.transferFunction = preset;
  scene.volumes.push_back(e);
  scene.render.width = scene.render.height = size;
  return prepareFrame(scene);
}

void expectMatchesReference(const RenderJob& job, const char* what) {
  GpuRaycaster gpu;
  const Image image = gpu.render(job);
  const ImageError err = compareImages(image, renderReference(job));
  std::printf("[%s] rmse %.2e max %.2e over-1/255 %.4f\n", what, err.rmse, err.maxError,
              err.fractionOver1of255);
  EXPECT_LT(err.rmse, 1e-3) << what;
  EXPECT_LT(err.maxError, 4.0 / 255.0) << what;
  EXPECT_LT(err.fractionOver1of255, 0.002) << what;
  EXPECT_TRUE(test::matchesGolden(image, what));
}

TEST_F(RealDataRender, BonsaiMatchesReference) {
  EASEL_REQUIRE_DATA(file, "vr-bonsai-opensci/bonsai.nii.gz");
  expectMatchesReference(frameFor(file, "ramp", 96).job, "bonsai-ramp");
}

TEST_F(RealDataRender, EngineMatchesReference) {
  EASEL_REQUIRE_DATA(file, "vr-engine-opensci/engine.nii.gz");
  expectMatchesReference(frameFor(file, "ramp", 96).job, "engine-ramp");
}

TEST_F(RealDataRender, CerrDicomSeriesMatchesReference) {
  EASEL_REQUIRE_DATA(dir, "ct-dicom-headneck-cerr/dicom");
  expectMatchesReference(frameFor(dir, "ct-bone", 96).job, "cerr-ct-bone");
}

TEST_F(RealDataRender, EmptySpaceSkippingOnBonsaiTakesFarFewerSamples) {
  EASEL_REQUIRE_DATA(file, "vr-bonsai-opensci/bonsai.nii.gz");
  Frame frame = frameFor(file, "ramp", 128);
  GpuRaycaster gpu;
  RaycastStats skip, full;
  frame.job.settings.emptySpaceSkipping = true;
  const Image a = gpu.render(frame.job, &skip);
  frame.job.settings.emptySpaceSkipping = false;
  const Image b = gpu.render(frame.job, &full);
  std::printf("bonsai samples: %llu with skipping, %llu without (%.1fx fewer)\n",
              (unsigned long long)skip.samples, (unsigned long long)full.samples,
              double(full.samples) / double(skip.samples));
  EXPECT_LT(skip.samples * 2, full.samples);
  EXPECT_LE(compareImages(a, b).maxError, 1.0 / 255.0);
}

}  // namespace
}  // namespace easel
