#pragma once
// Shared helpers of the "extremes" suite (issue 12): every case renders with the GPU raycaster
// and the double-precision CPU reference, checks that both images are finite and bounded, and
// measures the float-vs-double deviation, printed as one line per case:
//   [extremes] <case>: rmse ... max ...
// where max is the largest absolute difference over all four channels (colour and alpha).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "data/image.h"
#include "data/volume.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "renderer/reference/reference_raycaster.h"
#include "renderer/render_job.h"
#include "tests/raycast/gpu_fixture.h"
#include "tf/transfer_function.h"
#include "tf/widget.h"

namespace easel::test {

struct Deviation {
  double rmse = 0.0;     // over RGB (compareImages)
  double maxRgb = 0.0;   // largest RGB channel difference (compareImages)
  double maxRgba = 0.0;  // largest difference over all four channels
  double over = 0.0;     // fraction of pixels off by more than 1/255 in RGB
};

inline Deviation measure(const Image& a, const Image& b) {
  const ImageError e = compareImages(a, b);
  Deviation d{e.rmse, e.maxError, 0.0, e.fractionOver1of255};
  for (std::size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); ++i)
    for (int c = 0; c < 4; ++c) {
      const double diff = std::abs(double(a.rgba[i][c]) - double(b.rgba[i][c]));
      d.maxRgba = std::max(d.maxRgba, std::isfinite(diff) ? diff : 1e30);
    }
  return d;
}

// Every channel finite and in [0, 1] (to within `slack` above 1); depth not NaN and either
// finite >= 0 or +inf.
inline ::testing::AssertionResult sane(const Image& img, float slack = 0.0f) {
  int bad = 0;
  std::string first;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const glm::vec4 px = img.at(x, y);
      bool ok = true;
      for (int c = 0; c < 4; ++c)
        ok = ok && std::isfinite(px[c]) && px[c] >= 0.0f && px[c] <= 1.0f + slack;
      const std::size_t i = std::size_t(y) * img.width + x;
      if (!img.depth.empty()) {
        const float dz = img.depth[i];
        ok = ok && !std::isnan(dz) && dz >= 0.0f;  // +inf allowed, -inf not
      }
      if (!ok && bad++ == 0) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "pixel (%d, %d) rgba (%.9g, %.9g, %.9g, %.9g) depth %g", x, y,
                      double(px.r), double(px.g), double(px.b), double(px.a),
                      img.depth.empty() ? 0.0 : double(img.depth[i]));
        first = buf;
      }
    }
  if (bad == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << bad << " pixel(s) not finite or outside [0, 1]; first: "
                                       << first;
}

inline std::string propertyKey(const std::string& what) {
  std::string k = what;
  for (char& c : k)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return k;
}

inline void report(const std::string& what, const Deviation& d) {
  std::printf("[extremes] %s: rmse %.3g max %.3g (rgb max %.3g, over-1/255 %.4f)\n",
              what.c_str(), d.rmse, d.maxRgba, d.maxRgb, d.over);
  std::fflush(stdout);
  ::testing::Test::RecordProperty(propertyKey(what) + "_rmse", std::to_string(d.rmse));
  ::testing::Test::RecordProperty(propertyKey(what) + "_max", std::to_string(d.maxRgba));
}

struct Rendered {
  Image gpu, ref;
  Deviation dev;
  RaycastStats stats;
  ReferenceStats refStats;
};

// Renders `job` both ways, checks both images are sane, prints and records the deviation.
// `slack`: how far above 1 a channel may go (0 unless a case says why).
inline Rendered renderBoth(GpuRaycaster& gpu, const RenderJob& job, const std::string& what,
                           float slack = 0.0f) {
  Rendered out;
  out.gpu = gpu.render(job, &out.stats);
  out.ref = renderReference(job, &out.refStats);
  EXPECT_TRUE(sane(out.gpu, slack)) << what << " (GPU)";
  EXPECT_TRUE(sane(out.ref, slack)) << what << " (reference)";
  out.dev = measure(out.gpu, out.ref);
  report(what, out.dev);
  return out;
}

struct Bound {
  double rmse;
  double max;  // over all four channels
};

inline void expectWithin(const Rendered& r, Bound b, const std::string& what) {
  EXPECT_LT(r.dev.rmse, b.rmse) << what;
  EXPECT_LT(r.dev.maxRgba, b.max) << what;
}

// Pixels where the two images disagree on whether anything was hit (alpha above the
// background's), for rays that graze a face and land on either side of it in float.
inline int alphaCount(const Image& img, float above) {
  int n = 0;
  for (const auto& px : img.rgba) n += px.a > above;
  return n;
}

// Pixels whose colour differs from the background by more than 1e-3 in some channel.
inline int coveredPixels(const Image& img, const glm::dvec4& background) {
  int n = 0;
  for (const auto& px : img.rgba) {
    bool differs = false;
    for (int c = 0; c < 4; ++c) differs = differs || std::abs(px[c] - background[c]) > 1e-3;
    n += differs;
  }
  return n;
}

inline Volume filledVolume(std::array<int, 3> dims, double value, VoxelType type = VoxelType::F32) {
  Volume v(dims, type);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) v.setStored(i, j, k, value);
  v.invalidateStatistics();
  return v;
}

// A smooth n^3 ball (values 0..~230) with some structure at the voxel scale, for cases that
// need gradients; centred at the origin of index space's box.
inline Volume ballVolume(int n, VoxelType type = VoxelType::F32) {
  Volume v({n, n, n}, type);
  const double c = 0.5 * (n - 1), r0 = 0.42 * n;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i - c) / r0, y = (j - c) / r0, z = (k - c) / r0;
        const double r2 = x * x + y * y + z * z;
        double val = r2 < 1.0 ? 200.0 * (1.0 - r2) : 0.0;
        val += 30.0 * std::max(0.0, std::sin(0.9 * i + 0.4 * j) * std::cos(0.5 * k));
        v.setStored(i, j, k, val);
      }
  v.invalidateStatistics();
  return v;
}

// A ramp from transparent blue to half-opaque orange over the ball's values.
inline TransferFunction ballTf(double scale = 1.0) {
  return TransferFunction({{0.0, {0.2, 0.3, 0.8, 0.0}},
                           {40.0, {0.3, 0.6, 0.9, 0.05 * scale}},
                           {150.0, {0.9, 0.7, 0.3, 0.2 * scale}},
                           {230.0, {1.0, 0.9, 0.7, 0.5 * scale}}});
}

inline RenderJob baseJob(const Volume& v, const TransferFunction& tf, int size) {
  RenderJob job;
  job.volume = &v;
  setTransferFunction(job, tf);
  job.settings.width = job.settings.height = size;
  job.settings.step = 0.5;
  job.settings.emptySpaceSkipping = false;
  job.settings.background = {0.05, 0.05, 0.1, 1.0};
  return job;
}

inline Widget widget(WidgetShape shape, std::array<double, 4> p, glm::dvec3 colour,
                     double opacity, std::string label = {}) {
  Widget w;
  w.shape = shape;
  w.p = p;
  w.colour = colour;
  w.opacity = opacity;
  w.label = std::move(label);
  return w;
}

// Alpha of n samples of per-sample opacity a.
inline double latticeAlpha(double a, double n) { return 1.0 - std::pow(1.0 - a, n); }

}  // namespace easel::test
