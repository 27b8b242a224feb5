// The raycaster's GLSL building blocks against the CPU reference, value by value.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "renderer/raycast/probe.h"
#include "tf/opacity_correction.h"
#include "renderer/reference/reconstruct.h"
#include "tests/raycast/gpu_fixture.h"

namespace easel {
namespace {

using ProbeTest = test::GpuTest;

// Smooth-ish random field in [0, 1] so that errors are relative to the value range.
Volume unitField(VoxelType type) {
  Volume v({20, 18, 16}, type);
  std::mt19937 rng(7);
  const double scale = type == VoxelType::U8 ? 255.0 : (type == VoxelType::U16 ? 65535.0 : 1.0);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 18; ++j)
      for (int i = 0; i < 20; ++i)
        v.setStored(i, j, k, std::round(scale * (0.5 + 0.4 * std::sin(0.7 * i + 0.3 * j) *
                                                           std::cos(0.5 * k) +
                                                 0.1 * (rng() % 1000) / 1000.0)));
  v.rescaleSlope = 1.0 / scale;
  return v;
}

std::vector<glm::vec3> randomPositions(const Volume& v, int n) {
  std::mt19937 rng(11);
  std::vector<glm::vec3> p;
  for (int i = 0; i < n; ++i) {
    glm::vec3 q;
    for (int a = 0; a < 3; ++a)
      q[a] = -0.5f + float(v.dims()[a]) * float(rng() % 100000) / 100000.0f;
    p.push_back(q);
  }
  return p;
}

double worstError(const Volume& v, Kernel kernel,
                  double (*reference)(const Volume&, const glm::dvec3&, int)) {
  const auto pos = randomPositions(v, 4000);
  const auto gpu = gpuReconstruct(v, kernel, pos);
  double worst = 0.0;
  for (std::size_t i = 0; i < pos.size(); ++i)
    worst = std::max(worst, std::abs(double(gpu[i]) - reference(v, glm::dvec3(pos[i]), 0)));
  return worst;
}

TEST_F(ProbeTest, TricubicEightFetchMatchesTheSixtyFourTapBSpline) {
  // The brief's bound: 1e-4 of the value range, for float and 16-bit data.
  for (VoxelType t : {VoxelType::F32, VoxelType::U16}) {
    const double err = worstError(unitField(t), Kernel::TricubicBSpline, sampleBSpline64);
    RecordProperty(std::string("tricubic_max_error_") + voxelTypeName(t), std::to_string(err));
    EXPECT_LT(err, 1e-4) << voxelTypeName(t);
  }
}

TEST_F(ProbeTest, TrilinearAndNearestMatchTheReference) {
  for (VoxelType t : {VoxelType::F32, VoxelType::U16, VoxelType::U8}) {
    EXPECT_LT(worstError(unitField(t), Kernel::Trilinear, sampleTrilinear), 1e-4)
        << voxelTypeName(t);
    EXPECT_LT(worstError(unitField(t), Kernel::Nearest, sampleNearest), 1e-6)
        << voxelTypeName(t);
  }
}

TEST_F(ProbeTest, OpacityCorrectionOnTheGpuMatchesDoublePrecision) {
  std::vector<glm::vec2> in;
  for (float s : {1e-4f, 1e-3f, 0.01f, 0.1f, 0.5f, 1.0f, 4.0f, 8.0f})
    for (float a : {0.0f, 1e-7f, 1e-6f, 1e-4f, 0.01f, 0.1f, 0.5f, 0.9f, 0.999f, 1.0f})
      in.emplace_back(a, s);
  const auto out = gpuCorrectOpacity(in);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const double exact = correctedOpacity(in[i].x, in[i].y);
    ASSERT_TRUE(std::isfinite(out[i]));
    EXPECT_NEAR(out[i], exact, 1e-6 * exact + 1e-7) << "a=" << in[i].x << " s=" << in[i].y;
  }
  // The brief's case: a = 1e-6 at a step of 1e-4 units is 1e-10 in double precision.
  const auto tiny = gpuCorrectOpacity({{1e-6f, 1e-4f}});
  EXPECT_NEAR(tiny[0], 1e-10, 1e-13);
}

}  // namespace
}  // namespace easel
