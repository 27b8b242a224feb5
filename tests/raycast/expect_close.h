#pragma once
// The GPU raycaster against the CPU reference on one job, within stated bounds: the check the
// raycaster, TF-mode and spatial-condition tests share. Records the errors as test properties and
// prints them with the shader variant that drew the frame.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"

namespace easel::test {

struct Bound {
  double rmse, maxError, fractionOver;  // fractionOver: of pixels more than 1/255 off
};

// Float against double arithmetic: what the table and analytic paths are held to.
inline constexpr Bound kFloatBound{1e-3, 2e-2, 0.002};

inline void expectClose(const RenderJob& job, Bound bound, const std::string& what) {
  GpuRaycaster gpu;
  RaycastStats stats;
  const Image g = gpu.render(job, &stats);
  const ImageError e = compareImages(g, renderReference(job));
  ::testing::Test::RecordProperty(what + "_rmse", std::to_string(e.rmse));
  ::testing::Test::RecordProperty(what + "_max", std::to_string(e.maxError));
  EXPECT_LT(e.rmse, bound.rmse) << what << " (" << stats.key.name() << ")";
  EXPECT_LT(e.maxError, bound.maxError) << what;
  EXPECT_LE(e.fractionOver1of255, bound.fractionOver) << what;
  std::printf("[%s %s] rmse %.2e max %.2e over-1/255 %.4f\n", what.c_str(),
              stats.key.name().c_str(), e.rmse, e.maxError, e.fractionOver1of255);
}

}  // namespace easel::test
