// Extremes (issue 12), case 3: 16-bit and float data with values near the type limits, float
// denormals, and NaN / +-Inf voxels.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <string>

#include "data/camera.h"
#include "tests/extremes/extremes_util.h"

namespace easel {
namespace {

using test::Bound;
using test::Rendered;

using ExtremeData = test::GpuTest;

// 8^3 voxels stepping from lo (i = 0) to hi (i = 7) in 7 equal steps along x, so the TF is
// sampled over its whole range by the voxels themselves (nearest) and between them (trilinear).
Volume ladder(VoxelType type, double lo, double hi) {
  Volume v({8, 8, 8}, type);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) v.setStored(i, j, k, i == 7 ? hi : lo + (hi - lo) * (i / 7.0));
  v.invalidateStatistics();
  return v;
}

// A ramp over [lo, hi]: blue and faint at lo, orange and denser at hi.
TransferFunction spanning(double lo, double hi) {
  return TransferFunction({{lo, {0.2, 0.3, 0.9, 0.02}}, {hi, {0.9, 0.4, 0.1, 0.3}}});
}

RenderJob limitJob(const Volume& v, const TransferFunction& tf, Kernel kernel) {
  RenderJob job = test::baseJob(v, tf, 24);
  job.camera = Camera::framing(v.worldBounds(), {0.3, 1.0, -0.4}, {0.0, 0.0, 1.0}, 30.0);
  job.settings.kernel = kernel;
  return job;
}

struct LimitCase {
  const char* name;
  VoxelType type;
  double lo, hi;  // stored values, also the TF's range
  Bound bound;
};

// Bounds: 16-bit and float data elsewhere in the suite agree to ~1e-5 rmse and ~1e-3 max;
// int16 SNORM maps -32768 to -32767 (1.5e-5 of the range: invisible).
constexpr Bound kClose{1e-3, 2e-2};

void expectLimitCase(GpuRaycaster& gpu, const LimitCase& lc) {
  const Volume v = ladder(lc.type, lc.lo, lc.hi);
  const TransferFunction tf = spanning(lc.lo, lc.hi);
  for (Kernel kernel : {Kernel::Nearest, Kernel::Trilinear, Kernel::TricubicBSpline}) {
    const std::string what = std::string(lc.name) + ", " + kernelName(kernel);
    SCOPED_TRACE(what);
    const RenderJob job = limitJob(v, tf, kernel);
    const Rendered r = test::renderBoth(gpu, job, what);
    test::expectWithin(r, lc.bound, what);
    EXPECT_GT(test::coveredPixels(r.ref, job.settings.background), 50) << "the volume is seen";
  }
  // The same through the analytic widget path (the points widget evaluated per sample).
  RenderJob job = limitJob(v, tf, Kernel::Nearest);
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  const std::string what = std::string(lc.name) + ", nearest, analytic TF";
  const Rendered r = test::renderBoth(gpu, job, what);
  test::expectWithin(r, lc.bound, what);
}

TEST_F(ExtremeData, Int16AtBothLimits) {
  GpuRaycaster gpu;
  expectLimitCase(gpu, {"int16 -32768..32767", VoxelType::I16, -32768.0, 32767.0, kClose});
}

TEST_F(ExtremeData, Uint16AtBothLimits) {
  GpuRaycaster gpu;
  expectLimitCase(gpu, {"uint16 0..65535", VoxelType::U16, 0.0, 65535.0, kClose});
}

TEST_F(ExtremeData, FloatNearFltMaxOfOneSign) {
  GpuRaycaster gpu;
  expectLimitCase(gpu, {"float 3e38..FLT_MAX", VoxelType::F32, 3e38, double(FLT_MAX), kClose});
}

// Fixed (was a bug): the GPU's 1D table lookup (shaders/tf/table1d.glsl) formed (value - lo) * (n - 1) /
// (hi - lo) in float, and value - lo overflows to +inf once it exceeds FLT_MAX. With data and
// TF over [-3e38, 3e38] (table lo = -3.006e38 after padding) every value above ~+0.4e38
// classifies as the table's top entry: on this 8-voxel ladder voxels 4..7 all come out at
// opacity 0.3 instead of 0.18..0.3: rmse 0.061 / max 0.32 (nearest), 0.049 / 0.27 (trilinear)
// against the reference. The analytic path fails too (shaders/tf/widgets.glsl piecewise(): the
// points' span b.x - a.x = 6e38 is +inf, so values below +0.4e38 get the first point's opacity
// and those above inf / inf = NaN, which classify() drops as transparent): rmse 0.117, max 0.56.
// Now the scale is folded in first (value * s - lo * s) and spans are formed from halves.
TEST_F(ExtremeData, FloatSpanningPlusMinus3e38) {
  GpuRaycaster gpu;
  expectLimitCase(gpu, {"float -3e38..3e38", VoxelType::F32, -3e38, 3e38, kClose});
}

// Fixed (was a bug) as above, and worse: padding the TF domain [-FLT_MAX, FLT_MAX] by 1e-3 of its range
// (tf/transfer_function.cpp padded()) puts the table ends beyond FLT_MAX, so float(lo) = -inf in
// RaycastParams::tfRange (renderer/raycast/tf_upload.cpp setX; a double-to-float conversion out
// of range, undefined in C++, -inf on x86) and value - lo = +inf for every value: the GPU
// classifies the whole volume as the table's top entry (rmse 0.19, max 0.77; analytic: 0.117 /
// 0.56 as above).
TEST_F(ExtremeData, FloatSpanningPlusMinusFltMax) {
  GpuRaycaster gpu;
  expectLimitCase(gpu,
                  {"float -FLT_MAX..FLT_MAX", VoxelType::F32, -double(FLT_MAX), double(FLT_MAX),
                   kClose});
}

// Denormal voxels (1e-40 is below FLT_MIN = 1.2e-38) under a TF spanning them. The table's
// padding (1e-9 at least, tf/transfer_function.cpp) is far wider than the data, so through the
// table every voxel classifies like 0; analytically the reference resolves them.
TEST_F(ExtremeData, FloatDenormals) {
  GpuRaycaster gpu;
  expectLimitCase(gpu, {"float denormals -1e-40..1e-40", VoxelType::F32, -1e-40, 1e-40, kClose});
  const Volume v = ladder(VoxelType::F32, -1e-40, 1e-40);
  RenderJob job = limitJob(v, spanning(-1e-40, 1e-40), Kernel::Trilinear);
  job.settings.tfEvaluation = TfEvaluation::Analytic;
  const Rendered r = test::renderBoth(gpu, job, "float denormals, analytic TF");
  // llvmpipe keeps denormals (measured max 4e-6). A GPU that flushes them to zero sees the
  // points widget collapse to a step at 0, and the ladder's voxels classify at either end of
  // the ramp instead of along it: float (FTZ) behaviour, bounded here by the ramp's full range.
  test::expectWithin(r, {0.3, 0.6}, "float denormals, analytic TF");
}

// ---------------------------------------------------------------------------------------------
// NaN and +-Inf voxels: a sample whose kernel touches one is transparent (render_job.h), so the
// output never carries them, whatever the path.

struct NonFiniteMode {
  const char* name;
  Kernel kernel;
  Classification classification;
  TfEvaluation evaluation;
  bool shading;
  Bound bound;
};

// Bounds. Nearest, trilinear and pre-classification read the same voxels as the reference:
// ~1e-7 measured, bound as for finite data. The tricubic 8-fetch form (Sigg & Hadwiger) folds
// each axis' outer tap into a fetch offset h0 = b - 1 + w1 / (w0 + w1) ~ b - 6 w0 near f = 1;
// where w0 < ~1e-7 (a sample within ~0.01 voxel of voxel b + 1's centre) h0 rounds to b in
// float and the fetch no longer touches voxel b - 1, so a NaN/Inf there, of weight ~1e-10,
// leaves the GPU sample finite while the 64-tap reference makes it transparent: float
// precision, measured rmse 2.2e-3, max 0.073 (blocks), 1.2e-4 / 3.3e-3 (sparse).
constexpr Bound kNonFiniteExact{2e-3, 3e-2};
constexpr Bound kNonFiniteCubic{4e-3, 0.1};

constexpr NonFiniteMode kNonFiniteModes[] = {
    {"nearest", Kernel::Nearest, Classification::Post, TfEvaluation::Table, false,
     kNonFiniteExact},
    {"trilinear", Kernel::Trilinear, Classification::Post, TfEvaluation::Table, false,
     kNonFiniteExact},
    {"trilinear shaded", Kernel::Trilinear, Classification::Post, TfEvaluation::Table, true,
     kNonFiniteExact},
    {"tricubic", Kernel::TricubicBSpline, Classification::Post, TfEvaluation::Table, false,
     kNonFiniteCubic},
    {"tricubic shaded", Kernel::TricubicBSpline, Classification::Post, TfEvaluation::Table, true,
     kNonFiniteCubic},
    {"analytic", Kernel::Trilinear, Classification::Post, TfEvaluation::Analytic, false,
     kNonFiniteExact},
    {"pre-classified", Kernel::Trilinear, Classification::Pre, TfEvaluation::Table, false,
     kNonFiniteExact},
    {"pre-integrated", Kernel::Trilinear, Classification::PreIntegrated, TfEvaluation::Table,
     false, kNonFiniteExact},
};

void expectNonFiniteSafe(const Volume& v, const char* pattern) {
  GpuRaycaster gpu;
  for (const NonFiniteMode& m : kNonFiniteModes) {
    const std::string what = std::string("NaN/Inf ") + pattern + ", " + m.name;
    SCOPED_TRACE(what);
    RenderJob job = test::baseJob(v, test::ballTf(), 24);
    job.camera = Camera::framing(v.worldBounds(), {0.3, 1.0, -0.4}, {0.0, 0.0, 1.0}, 30.0);
    job.settings.kernel = m.kernel;
    job.settings.classification = m.classification;
    job.settings.tfEvaluation = m.evaluation;
    job.settings.shading = m.shading;
    const Rendered r = test::renderBoth(gpu, job, what);
    test::expectWithin(r, m.bound, what);
  }
}

// A 3^3 block of NaN, a +Inf and a -Inf slab inside the ball: holes through it.
TEST_F(ExtremeData, NonFiniteBlocksAreTransparentHoles) {
  Volume v = test::ballVolume(16);
  float* f = v.as<float>();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (int k = 6; k < 9; ++k)
    for (int j = 6; j < 9; ++j)
      for (int i = 6; i < 9; ++i) f[(k * 16 + j) * 16 + i] = nan;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j) {
      f[(k * 16 + j) * 16 + 3] = inf;
      f[(k * 16 + j) * 16 + 12] = -inf;
    }
  v.invalidateStatistics();
  ASSERT_EQ(v.nonFiniteCount(), 27u + 2u * 256u);
  expectNonFiniteSafe(v, "blocks");
}

// Sparse NaN, +Inf and -Inf voxels (about 9%): most kernels touch one. None in the second
// layer from a face (index 1 or 14), whose footprint case has its own test below.
TEST_F(ExtremeData, SparseNonFiniteVoxelsNeverReachThePixels) {
  Volume v = test::ballVolume(16);
  float* f = v.as<float>();
  auto secondLayer = [](int i) { return i == 1 || i == 14; };
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) {
        if (secondLayer(i) || secondLayer(j) || secondLayer(k)) continue;
        const std::size_t n = (std::size_t(k) * 16 + j) * 16 + i;
        if (n % 29 == 3) f[n] = std::numeric_limits<float>::quiet_NaN();
        else if (n % 31 == 5) f[n] = std::numeric_limits<float>::infinity();
        else if (n % 37 == 7) f[n] = -std::numeric_limits<float>::infinity();
      }
  v.invalidateStatistics();
  ASSERT_GT(v.nonFiniteCount(), 200u);
  expectNonFiniteSafe(v, "sparse");
}

// Trilinear samples in the outer half voxel of the box (an index coordinate in [-0.5, 0)): GL's
// CLAMP_TO_EDGE clamps the coordinate to the outer texel centre and fetches voxels 0 and 1 with
// weights 1 and 0, so a NaN in voxel 1 blanks the sample. The reference clamps its position the
// same way (renderer/reference/reconstruct.cpp); before it did, its taps were voxel 0 twice and
// the two renderers disagreed by rmse 0.053, max 0.084 here.
TEST_F(ExtremeData, NanInTheSecondLayerAgreesOnTheOuterHalfVoxel) {
  Volume v = test::filledVolume({8, 8, 8}, 100.0);
  v.as<float>()[(4 * 8 + 4) * 8 + 1] = std::numeric_limits<float>::quiet_NaN();
  v.invalidateStatistics();
  const glm::dvec4 c(0.8, 0.6, 0.4, 0.2);
  RenderJob job = test::baseJob(v, TransferFunction({{0.0, c}, {200.0, c}}), 16);
  job.settings.width = 4;
  job.camera.orthographic = true;
  job.camera.eye = {-0.25, -10.0, 4.0};
  job.camera.target = {-0.25, 0.0, 4.0};
  job.camera.up = {0.0, 0.0, 1.0};
  job.camera.orthoHeight = 2.0;  // x in -0.25 + [-0.1875, 0.1875], z in 4 + [-0.94, 0.94]
  job.settings.background = {0.0, 0.0, 0.0, 0.0};
  GpuRaycaster gpu;
  const Rendered r = test::renderBoth(gpu, job, "NaN in the second layer, outer half voxel");
  test::expectWithin(r, {1e-3, 1e-3}, "NaN in the second layer, outer half voxel");
}

}  // namespace
}  // namespace easel
