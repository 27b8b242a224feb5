// Vessel shifts on the GPU against the CPU reference (same tables, same field; float against
// double, and the sampler's interpolation of the field), over strength, colour coding, shading,
// the additive rule and skipping; the shader keys; goldens of the vessel tree with the narrow
// widget alone, shifted, and coloured by shift.
#include <gtest/gtest.h>

#include "classify/vessel_shift.h"
#include "data/phantom/vessel_phantom.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/raycast/shader_key.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/classify/vessel_test_util.h"
#include "tests/raycast/expect_close.h"
#include "tests/raycast/gpu_fixture.h"
#include "tests/support/golden.h"

namespace easel {
namespace {

using VesselGpu = test::GpuTest;

const Volume& twoVessels() {
  static const Volume v = test::cylinderVolume(
      {44, 36, 24}, {{{-9, 0, 0}, {0, 0.3, 1}, 2.5, 410.0}, {{9, 0, 0}, {0.2, 0, 1}, 2.5, 210.0}});
  return v;
}

std::shared_ptr<const ScalarGrid> twoVesselField() {
  static const auto f = [] {
    VesselTuning t;
    t.maxDiameter = 6.0;
    return std::make_shared<const ScalarGrid>(
        tuneVesselShifts(twoVessels(), test::narrowVesselWidget(), t, "test").shift);
  }();
  return f;
}

// The field is read through the sampler's trilinear filtering, whose weights may carry only 8
// fractional bits; it varies by at most ~60 HU per coarse voxel here, so a shift is off by up to
// a quarter HU, a hundredth of the widget's 40 HU ramps: the float bound holds.
TEST_F(VesselGpu, MatchesTheReference) {
  for (double k : {1.0, 0.5})
    for (bool shading : {false, true}) {
      RenderJob job = test::vesselJob(twoVessels(), test::narrowVesselTf(), twoVesselField(), k);
      job.settings.shading = shading;
      test::expectClose(job, test::kFloatBound,
                        "k" + std::to_string(k).substr(0, 3) + (shading ? "-shaded" : ""));
    }
  RenderJob coloured = test::vesselJob(twoVessels(), test::narrowVesselTf(), twoVesselField());
  coloured.vesselShift.colourByShift = true;
  test::expectClose(coloured, test::kFloatBound, "colour-by-shift");
  RenderJob additive = test::vesselJob(
      twoVessels(),
      TransferFunction(test::narrowVesselTf().widgets(), CombineRule::Additive, "additive"),
      twoVesselField());
  additive.settings.emptySpaceSkipping = false;
  test::expectClose(additive, test::kFloatBound, "additive-noskip");
}

TEST_F(VesselGpu, ShaderKeysCompileOnlyWhatTheFrameUses) {
  RenderJob job = test::vesselJob(twoVessels(), test::narrowVesselTf(), twoVesselField());
  ShaderKey key = shaderKeyFor(job);
  EXPECT_EQ(key.tfSource, TfSource::ShiftTables);
  EXPECT_EQ(key.defines().count("TF_SHIFT_TABLES"), 1u);
  EXPECT_EQ(key.defines().count("SHIFT_COLOUR"), 0u);
  EXPECT_TRUE(key.opacityPerSample);
  EXPECT_NE(key.name().find("-shifted"), std::string::npos);
  job.vesselShift.colourByShift = true;
  EXPECT_EQ(shaderKeyFor(job).defines().count("SHIFT_COLOUR"), 1u);
  // Strength 0 without colour coding: the plain 1D table.
  job.vesselShift.colourByShift = false;
  job.vesselShift.strength = 0.0;
  EXPECT_EQ(shaderKeyFor(job).tfSource, TfSource::Table1D);
  GpuRaycaster gpu;
  RaycastStats stats;
  gpu.render(job, &stats);
  EXPECT_EQ(stats.key.tfSource, TfSource::Table1D);
}

// The vessel tree (128^3 voxels of 0.75 mm in the evaluation; 96^3 of 1 mm here, same shape)
// blurred by a 0.8 mm PSF: the narrow widget alone shows the root only; shifted, the tree.
TEST_F(VesselGpu, VesselTreeGoldens) {
  PhantomOptions o;
  o.dims = {96, 96, 96};
  o.noiseHU = 10.0;
  Volume v = VesselPhantom(o).sample();
  const ScalarGrid blurred = gaussianSmooth(physicalValues(v), 0.8);
  for (std::size_t n = 0; n < blurred.count(); ++n)
    v.as<std::int16_t>()[n] = std::int16_t(std::lround(blurred.v[n]));
  v.invalidateStatistics();
  VesselTuning t;
  t.maxDiameter = 10.0;
  const auto field = std::make_shared<const ScalarGrid>(
      tuneVesselShifts(v, test::narrowVesselWidget(), t, "vessel phantom").shift);
  struct Case {
    const char* name;
    std::shared_ptr<const ScalarGrid> field;
    bool colour;
  };
  for (const Case& c :
       {Case{"vessels-global", nullptr, false}, Case{"vessels-shifted", field, false},
        Case{"vessels-shift-colour", field, true}}) {
    RenderJob job = test::vesselJob(v, test::narrowVesselTf(), c.field, 1.0, 144);
    job.camera = Camera::framing(v.worldBounds(), {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}, 30.0);
    job.settings.shading = true;
    job.vesselShift.colourByShift = c.colour;
    GpuRaycaster gpu;
    const Image image = gpu.render(job);
    const ImageError err = compareImages(image, renderReference(job));
    std::printf("[%s] rmse %.2e max %.2e over-1/255 %.4f\n", c.name, err.rmse, err.maxError,
                err.fractionOver1of255);
    EXPECT_LT(err.rmse, test::kFloatBound.rmse) << c.name;
    EXPECT_LT(err.fractionOver1of255, test::kFloatBound.fractionOver) << c.name;
    EXPECT_TRUE(test::matchesGolden(image, c.name));
  }
}

}  // namespace
}  // namespace easel
