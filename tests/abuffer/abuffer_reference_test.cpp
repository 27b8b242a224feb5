// The CPU reference of the hybrid A-buffer against closed forms: parallel translucent quads,
// coplanar meshes, a quad inside a volume, the eye inside a box, truncation to the nearest
// fragments; and the hybrid job's validation.
#include "fusion/abuffer/abuffer_reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "fusion/abuffer/fragment_list.h"
#include "fusion/render/fused_reference.h"
#include "tests/abuffer/hybrid_scenes.h"
#include "tests/support/error_message.h"

namespace easel {
namespace {

using test::HybridScene;

// TF tables hold float entries (what the GPU samples): corrected opacities carry float rounding.
constexpr double kTableRounding = 1e-6;

// |a - b| within tol relative to max(1, |b|).
::testing::AssertionResult nearRel(double a, double b, double tol) {
  if (std::abs(a - b) <= tol * std::max(1.0, std::abs(b))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << " (diff " << a - b << ")";
}

// Front-to-back over (rgb, a) layers: premultiplied colour and opacity.
glm::dvec4 composite(const std::vector<glm::dvec4>& layers) {
  glm::dvec3 c(0.0);
  double alpha = 0.0;
  for (const glm::dvec4& l : layers) {
    c += (1.0 - alpha) * l.a * glm::dvec3(l);
    alpha += (1.0 - alpha) * l.a;
  }
  return {c, alpha};
}

// N quads facing the camera, each of colour c and opacity a, covering the whole image, given
// in shuffled order (mesh index != depth order). Returns the mesh indices front to back.
std::vector<std::uint32_t> parallelQuads(HybridScene& s, int n, glm::dvec4 colour) {
  std::vector<int> depthOf(std::size_t(n), 0);
  std::iota(depthOf.begin(), depthOf.end(), 0);
  std::mt19937 rng(17);
  std::shuffle(depthOf.begin(), depthOf.end(), rng);
  std::vector<std::uint32_t> frontToBack(std::size_t(n), 0u);
  for (int i = 0; i < n; ++i) {
    s.addMesh(test::quadY(0.05 * depthOf[std::size_t(i)] + 0.0123), colour);
    frontToBack[std::size_t(depthOf[std::size_t(i)])] = std::uint32_t(i);
  }
  return frontToBack;
}

TEST(HybridReference, ParallelQuadsCompositeInClosedForm) {
  // N quads of colour c and opacity a over every pixel: depth complexity N everywhere, and the
  // pixel is c (1 - (1 - a)^N) + background (1 - a)^N. Flat shading (ambient 1, diffuse 0)
  // keeps the colour c at every angle. Each pixel centre lies above the quads' diagonals (far
  // below the view), so every ray hits triangle 1 of every quad, front to back.
  for (bool ortho : {true, false}) {
    for (int n : {1, 7, 64, 1000}) {
      SCOPED_TRACE((ortho ? "orthographic, N = " : "perspective, N = ") + std::to_string(n));
      HybridScene s;
      test::axisCamera(s.job, 64, ortho);
      s.job.fused.meshShading = {1.0, 0.0};
      const double a = n <= 64 ? 0.3 : 0.02;
      const glm::dvec3 c(0.8, 0.4, 0.1);
      const std::vector<std::uint32_t> order = parallelQuads(s, n, glm::dvec4(c, a));
      const double left = std::pow(1.0 - a, n);
      const glm::dvec3 bg(s.job.fused.settings.background);
      const glm::dvec3 want = c * (1.0 - left) + bg * left;
      std::uint32_t hash = kOrderHashSeed;
      for (std::uint32_t m : order) hash = orderHashStep(hash, {0.0f, m, 1u});

      HybridReferenceStats stats;
      const auto start = std::chrono::steady_clock::now();
      const Image img = renderHybridReference(s.job, &stats, 2);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (n == 1000) {
        std::cout << (ortho ? "orthographic" : "perspective")
                  << ": 1000 quads at 64x64 on 2 threads: " << seconds << " s\n";
        RecordProperty(ortho ? "ortho_1000_quads_s" : "persp_1000_quads_s",
                       std::to_string(seconds));
      }
      ASSERT_EQ(stats.dch.size(), std::size_t(n) + 1);
      EXPECT_EQ(stats.dch[std::size_t(n)], 4096u);
      EXPECT_EQ(std::accumulate(stats.dch.begin(), stats.dch.end(), std::uint64_t(0)), 4096u);
      EXPECT_EQ(stats.totalFragments, std::uint64_t(n) * 4096u);
      EXPECT_EQ(stats.droppedFragments, 0u);
      int bad = 0;
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
          const std::size_t p = std::size_t(y) * 64 + std::size_t(x);
          bad += stats.depthComplexity.at(x, y) != std::uint32_t(n) ||
                 stats.resolved[p] != std::uint32_t(n) || stats.orderHash[p] != hash;
          for (int ch = 0; ch < 3; ++ch) bad += std::abs(img.at(x, y)[ch] - want[ch]) > 1e-6;
          // The double-precision ray (every triangle tested) to 1e-9.
          HybridRayStats rs;
          const RayResult r =
              traceHybridReferenceRay(s.job, cameraRay(s.job.fused.camera, x, y, 64, 64), {}, &rs);
          for (int ch = 0; ch < 3; ++ch) bad += !nearRel(r.rgba[ch], c[ch] * (1.0 - left), 1e-9);
          bad += !nearRel(r.rgba.a, 1.0 - left, 1e-9);
          bad += rs.fragments != std::uint32_t(n) || rs.orderHash != hash;
        }
      EXPECT_EQ(bad, 0);
    }
  }
}

TEST(HybridReference, CoplanarMeshesCompositeInMeshIndexOrder) {
  // Three meshes with the same quad (z-fighting): their fragments tie in t, so the key orders
  // them by mesh index. Reversing the list reverses the composite, which differs clearly; a
  // different Mesh object (other triangle order) at the same index changes nothing.
  const glm::dvec4 red(1.0, 0.0, 0.0, 0.5), green(0.0, 1.0, 0.0, 0.3), blue(0.0, 0.0, 1.0, 0.7);
  auto make = [](const std::vector<glm::dvec4>& colours, bool reorderTriangles) {
    auto s = std::make_unique<HybridScene>();
    test::axisCamera(s->job, 16, true);
    for (std::size_t i = 0; i < colours.size(); ++i) {
      Mesh m = test::quadY(10.0123);
      if (reorderTriangles && i != 1) std::reverse(m.triangles.begin(), m.triangles.end());
      if (reorderTriangles && i == 1)  // the same triangles, vertices rotated
        for (auto& t : m.triangles) std::rotate(t.begin(), t.begin() + 1, t.end());
      s->addMesh(std::move(m), colours[i]);
    }
    return s;
  };
  const Ray ray{{0.3, -100.0, 0.7}, {0.0, 1.0, 0.0}};

  const auto first = make({red, green, blue}, false);
  const RayResult r = traceHybridReferenceRay(first->job, ray);
  const glm::dvec4 want = composite({red, green, blue});
  const glm::dvec4 reversed = composite({blue, green, red});
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(r.rgba[c], want[c], 1e-12) << c;
  EXPECT_GT(std::abs(want.r - reversed.r) + std::abs(want.b - reversed.b), 0.3);
  const std::vector<Fragment> f = collectFragments(first->job, ray);
  ASSERT_EQ(f.size(), 3u);
  for (std::uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(f[i].key.t, f[0].key.t);
    EXPECT_EQ(f[i].key.object, i);
  }

  // The meshes in another order, colours travelling with them: the new indices decide.
  const auto permuted = make({blue, red, green}, false);
  const RayResult p = traceHybridReferenceRay(permuted->job, ray);
  const glm::dvec4 wantPermuted = composite({blue, red, green});
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(p.rgba[c], wantPermuted[c], 1e-12) << c;
  EXPECT_GT(std::abs(p.rgba.r - r.rgba.r) + std::abs(p.rgba.b - r.rgba.b), 0.3);

  // Other geometry objects (triangles listed in another order) with the colours by index: the
  // same picture, exactly, in every pixel.
  const auto regeometry = make({red, green, blue}, true);
  const Image a = renderHybridReference(first->job, nullptr, 2);
  const Image b = renderHybridReference(regeometry->job, nullptr, 2);
  EXPECT_EQ(compareImages(a, b).maxError, 0.0);
  const glm::dvec3 bg(first->job.fused.settings.background);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(a.at(5, 9)[c], want[c] + (1.0 - want.a) * bg[c], 1e-6) << c;
}

TEST(HybridReference, QuadInsideAVolumeSplitsItsSegment) {
  // The ray x = z = 0 from y = -100.2 enters the cube [-10, 10] at t = 90.2, meets the quad
  // y = 0.33 at t = 100.53 and leaves at t = 110.2: lattice samples (dt = 0.5) at t = 90.5 ..
  // 100.5 (21) before the quad, 101 .. 110 (19) after. Sample opacity a = 1 - 0.95^0.5; the
  // quad faces the ray, so it is shaded (0.25 + 0.75) times its colour.
  HybridScene s;
  test::axisCamera(s.job, 8, true);
  s.addVolume(test::constantCube(), test::flatTf({1.0, 0.0, 0.0}, 0.05));
  const glm::dvec3 cq(0.0, 0.5, 1.0);
  s.addMesh(test::quadY(0.33, -30.3, 30.7, -30.9, 30.2), glm::dvec4(cq, 0.4));
  const Ray ray{{0.0, -100.2, 0.0}, {0.0, 1.0, 0.0}};
  HybridRayStats rs;
  const RayResult r = traceHybridReferenceRay(s.job, ray, {}, &rs);
  const double a = 1.0 - std::pow(0.95, 0.5);
  const glm::dvec4 want =
      composite({glm::dvec4(1.0, 0.0, 0.0, 1.0 - std::pow(1.0 - a, 21)), glm::dvec4(cq, 0.4),
                 glm::dvec4(1.0, 0.0, 0.0, 1.0 - std::pow(1.0 - a, 19))});
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(r.rgba[c], want[c], kTableRounding) << c;
  EXPECT_EQ(r.samples, 40u);
  EXPECT_EQ(rs.fragments, 3u);
  EXPECT_EQ(rs.resolved, 3u);
  const std::vector<Fragment> f = collectFragments(s.job, ray);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].key.object, 1u);  // the volume's proxy: meshes.size() + 0
  EXPECT_EQ(f[0].key.primitive, kProxyEntry);
  EXPECT_NEAR(f[0].t, 90.2, 1e-9);
  EXPECT_EQ(f[1].key.object, 0u);
  EXPECT_NEAR(f[1].t, 100.53, 1e-5);  // the quad's float vertices
  EXPECT_EQ(f[2].key.primitive, kProxyExit);
  EXPECT_NEAR(f[2].t, 110.2, 1e-9);
  std::uint32_t hash = kOrderHashSeed;
  for (const Fragment& g : f) hash = orderHashStep(hash, g.key);
  EXPECT_EQ(rs.orderHash, hash);

  // The image is the per-ray reference over the background, pixel by pixel.
  HybridReferenceStats stats;
  s.job.fused.camera.eye.y = -100.2;
  s.job.fused.camera.orthoHeight = 16.0;  // every ray through the cube
  const Image img = renderHybridReference(s.job, &stats, 2);
  const glm::dvec4 bg = s.job.fused.settings.background;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      HybridRayStats prs;
      const RayResult pr =
          traceHybridReferenceRay(s.job, cameraRay(s.job.fused.camera, x, y, 8, 8), {}, &prs);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(img.at(x, y)[c], pr.rgba[c] + (1.0 - pr.rgba.a) * bg[c], 1e-6);
      EXPECT_EQ(stats.orderHash[std::size_t(y) * 8 + std::size_t(x)], prs.orderHash);
      EXPECT_EQ(stats.depthComplexity.at(x, y), 3u);
      for (int c = 0; c < 3; ++c)  // the orthographic rays all see the same thing
        EXPECT_NEAR(pr.rgba[c], want[c], kTableRounding);
    }
}

TEST(HybridReference, WithoutMeshesRendersAsTheFusedReference) {
  // Two overlapping, rotated blob volumes under a framing perspective camera, with and without
  // shading, and the constant cube: the hybrid walk (entry/exit proxies) and the brute-force
  // fused reference (every volume tested at every sample) agree. The blobs fade out to their
  // boxes' faces and the cube's faces are off the lattice, so no sample on a face matters.
  for (bool shading : {false, true}) {
    test::FusedScene blobs = test::overlappingBlobs(32);
    blobs.job.settings.shading = shading;
    HybridJob job;
    job.fused = blobs.job;
    const Image hybrid = renderHybridReference(job, nullptr, 2);
    const Image fused = renderFusedReference(blobs.job, nullptr, 2);
    const ImageError e = compareImages(hybrid, fused);
    EXPECT_LT(e.maxError, 1e-6) << "shading " << shading;
    FusedJob one = blobs.job;
    one.volumes.resize(1);
    EXPECT_GT(compareImages(hybrid, renderFusedReference(one, nullptr, 2)).maxError, 0.05)
        << "both volumes show";
  }
  HybridScene s;
  test::axisCamera(s.job, 16, false);
  s.job.fused.camera.eye = {0.3, -60.2, 1.1};
  s.addVolume(test::constantCube(), test::flatTf({0.2, 0.9, 0.4}, 0.08));
  const Image hybrid = renderHybridReference(s.job, nullptr, 2);
  const Image fused = renderFusedReference(s.job.fused, nullptr, 2);
  EXPECT_LT(compareImages(hybrid, fused).maxError, 1e-6);
}

TEST(HybridReference, EyeInsideTheBoxHasOnlyTheExitFragment) {
  // From (0.1, 0.2, 0.3) along +y the cube's exit is at y = 10, t = 9.8; the volume is active
  // from the eye: samples t = 0, 0.5 .. 9.5 (20). A quad behind the eye (y = -3) is no fragment.
  HybridScene s;
  test::axisCamera(s.job, 8, false);
  s.job.fused.camera.eye = {0.1, 0.2, 0.3};
  s.job.fused.camera.target = {0.1, 10.0, 0.3};
  s.addVolume(test::constantCube(), test::flatTf({0.0, 0.0, 1.0}, 0.05));
  s.addMesh(test::quadY(-3.0), glm::dvec4(1.0, 1.0, 1.0, 0.9));
  const Ray ray{{0.1, 0.2, 0.3}, {0.0, 1.0, 0.0}};
  const std::vector<Fragment> f = collectFragments(s.job, ray);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].key.object, 1u);
  EXPECT_EQ(f[0].key.primitive, kProxyExit);
  EXPECT_NEAR(f[0].t, 9.8, 1e-12);
  HybridRayStats rs;
  const RayResult r = traceHybridReferenceRay(s.job, ray, {}, &rs);
  const double a = 1.0 - std::pow(0.95, 0.5);
  const double alpha = 1.0 - std::pow(1.0 - a, 20);
  EXPECT_NEAR(r.rgba.a, alpha, kTableRounding);
  EXPECT_NEAR(r.rgba.b, alpha, kTableRounding);
  EXPECT_EQ(r.rgba.r, 0.0);
  EXPECT_EQ(r.samples, 20u);
  EXPECT_EQ(rs.resolved, 1u);

  HybridReferenceStats stats;
  renderHybridReference(s.job, &stats, 2);
  ASSERT_EQ(stats.dch.size(), 2u);  // every ray leaves the box once and meets nothing else
  EXPECT_EQ(stats.dch[1], 64u);
}

TEST(HybridReference, KeepNearestDropsTheFarthestFragments) {
  // 100 quads of distinct colours, given in shuffled order; keeping the 64 nearest drops 36 per
  // pixel and composites exactly the 64 nearest, front to back.
  HybridScene s;
  test::axisCamera(s.job, 16, true);
  s.job.fused.meshShading = {1.0, 0.0};
  std::vector<int> depthOf(100);
  std::iota(depthOf.begin(), depthOf.end(), 0);
  std::mt19937 rng(5);
  std::shuffle(depthOf.begin(), depthOf.end(), rng);
  auto colourAt = [](int d) { return glm::dvec4(d / 99.0, 1.0 - d / 99.0, 0.5, 0.05); };
  for (int d : depthOf) s.addMesh(test::quadY(0.37 * d + 0.0123), colourAt(d));
  std::vector<glm::dvec4> nearest, all;
  for (int d = 0; d < 100; ++d) (d < 64 ? nearest : all).push_back(colourAt(d));
  all.insert(all.begin(), nearest.begin(), nearest.end());
  const glm::dvec4 want = composite(nearest), wantAll = composite(all);

  HybridReferenceStats stats;
  const Image img = renderHybridReference(s.job, &stats, 2, {64});
  EXPECT_EQ(stats.totalFragments, 100u * 256u);
  EXPECT_EQ(stats.droppedFragments, 36u * 256u);
  const glm::dvec3 bg(s.job.fused.settings.background);
  int bad = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      bad += stats.resolved[std::size_t(y) * 16 + std::size_t(x)] != 64u;
      for (int c = 0; c < 3; ++c)
        bad += std::abs(img.at(x, y)[c] - (want[c] + (1.0 - want.a) * bg[c])) > 1e-6;
    }
  EXPECT_EQ(bad, 0);
  HybridRayStats rs;
  const Ray ray{{0.3, -100.0, 0.7}, {0.0, 1.0, 0.0}};
  const RayResult r = traceHybridReferenceRay(s.job, ray, {64}, &rs);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(r.rgba[c], want[c], 1e-12) << c;
  EXPECT_EQ(rs.dropped, 36u);
  EXPECT_EQ(rs.resolved, 64u);
  // Keeping everything (0, or more than there are) composites all 100, visibly different.
  for (int keep : {0, 100, 200}) {
    const RayResult full = traceHybridReferenceRay(s.job, ray, {keep});
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(full.rgba[c], wantAll[c], 1e-12) << c;
  }
  EXPECT_GT(std::abs(wantAll.a - want.a), 0.01);
  EXPECT_EQ(test::errorMessageOf([&] { traceHybridReferenceRay(s.job, ray, {-1}); }),
            "keepNearest -1 must be 0 (keep every fragment) or positive");
}

TEST(HybridReference, ADroppedExitSamplesTheVolumeToTheEndOfItsBox) {
  // Two quads in front of the cube (t = 50, 60), then its entry (90.2) and exit (110.2):
  // keeping 3 drops only the exit, and the volume still runs to the end of its box (the same
  // result as keeping all); keeping 2 drops the entry too, leaving the two quads alone.
  HybridScene s;
  test::axisCamera(s.job, 4, true);
  s.addVolume(test::constantCube(), test::flatTf({1.0, 0.5, 0.0}, 0.05));
  const glm::dvec4 q0(0.2, 0.2, 1.0, 0.3), q1(0.9, 0.9, 0.9, 0.2);
  s.addMesh(test::quadY(-50.2), q0);
  s.addMesh(test::quadY(-40.2), q1);
  const Ray ray{{0.0, -100.2, 0.0}, {0.0, 1.0, 0.0}};
  HybridRayStats rs;
  const RayResult all = traceHybridReferenceRay(s.job, ray);
  const RayResult three = traceHybridReferenceRay(s.job, ray, {3}, &rs);
  EXPECT_EQ(rs.dropped, 1u);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(three.rgba[c], all.rgba[c], 1e-12) << c;
  EXPECT_EQ(three.samples, all.samples);
  const RayResult two = traceHybridReferenceRay(s.job, ray, {2});
  const glm::dvec4 quads = composite({q0, q1});
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(two.rgba[c], quads[c], 1e-12) << c;
  EXPECT_GT(all.rgba.a - quads.a, 0.1);
}

TEST(HybridReference, EarlyTerminationStopsTheWalkAndTheHash) {
  // Opaque-ish quads: with earlyTermination 0.9 and a = 0.5 the walk stops after the 4th
  // (1 - 0.5^4 = 0.9375): 4 fragments resolved, the hash over those 4 only.
  HybridScene s;
  test::axisCamera(s.job, 4, true);
  s.job.fused.settings.earlyTermination = 0.9;
  for (int i = 0; i < 10; ++i) s.addMesh(test::quadY(1.1 * i), glm::dvec4(0.5, 0.5, 0.5, 0.5));
  HybridRayStats rs;
  const Ray ray{{0.3, -100.0, 0.7}, {0.0, 1.0, 0.0}};
  const RayResult r = traceHybridReferenceRay(s.job, ray, {}, &rs);
  EXPECT_EQ(rs.fragments, 10u);
  EXPECT_EQ(rs.resolved, 4u);
  EXPECT_NEAR(r.rgba.a, 0.9375, 1e-15);
  const std::vector<Fragment> f = collectFragments(s.job, ray);
  std::uint32_t hash = kOrderHashSeed;
  for (int i = 0; i < 4; ++i) hash = orderHashStep(hash, f[std::size_t(i)].key);
  EXPECT_EQ(rs.orderHash, hash);
  EXPECT_NEAR(r.depth, f[0].t, 1e-12);  // alpha reaches 0.5 at the first quad
}

TEST(HybridJob, RefusesWhatItCannotDrawSayingWhatToChange) {
  HybridScene s;
  test::axisCamera(s.job, 4, true);
  EXPECT_EQ(test::errorMessageOf([&] { s.job.checkSupported(); }),
            "a hybrid frame needs at least one volume or translucent mesh to draw");
  TranslucentMesh& m = s.addMesh(test::quadY(1.0), glm::dvec4(1.0, 1.0, 1.0, 0.5));
  EXPECT_EQ(test::errorMessageOf([&] { s.job.checkSupported(); }), "(no error)");  // no volume
  EXPECT_EQ(test::errorMessageOf([&] { FusedJob(s.job.fused).checkSupported(); }),
            "a fused frame needs at least one volume");  // unchanged for fused frames
  m.colour.a = 1.5;
  EXPECT_EQ(test::errorMessageOf([&] { s.job.checkSupported(); }),
            "mesh 0: opacity 1.500000 is outside [0, 1]");
  m.colour = {1.2, 0.0, 0.0, 0.5};
  EXPECT_EQ(test::errorMessageOf([&] { s.job.checkSupported(); }),
            "mesh 0: colour components must lie in [0, 1]");
  m.colour = {1.0, 0.0, 0.0, 0.5};
  s.meshes[0]->triangles.push_back({0, 2, 7});
  EXPECT_EQ(test::errorMessageOf([&] { s.job.checkSupported(); }),
            "mesh 0: triangle 2 refers to vertex 7 of 4 (a broken mesh file?)");
  s.meshes[0]->triangles.pop_back();
  s.meshes[0]->positions[3].x = std::nanf("");
  EXPECT_EQ(test::errorMessageOf([&] { s.job.checkSupported(); }),
            "mesh 0: vertex 3 is not finite (a broken mesh file?)");
  s.meshes[0]->positions[3].x = 0.0f;
  Mesh empty;
  s.job.meshes.push_back({&empty, glm::dvec4(1.0), "lines.trx"});
  EXPECT_EQ(test::errorMessageOf([&] { s.job.checkSupported(); }),
            "lines.trx: the mesh has no triangles to draw");
  s.job.meshes.pop_back();
  const Mesh wall = test::quadY(2.0);
  s.job.fused.meshes.push_back({&wall, glm::dvec3(1.0), "wall.stl"});
  EXPECT_EQ(test::errorMessageOf([&] { s.job.checkSupported(); }),
            "wall.stl: hybrid frames draw every mesh through the A-buffer; give opaque meshes as "
            "translucent meshes of opacity 1");
  s.job.fused.meshes.clear();
  s.job.fused.settings.classification = Classification::Pre;
  EXPECT_EQ(test::errorMessageOf([&] { s.job.checkSupported(); }),
            "fused rendering classifies after reconstruction; classification \"pre\" is "
            "single-volume only (use classification \"post\")");
  s.job.fused.settings.classification = Classification::Post;
  for (int i = 0; i <= kMaxFusedVolumes; ++i)
    s.addVolume(test::constantCube(), test::flatTf({1.0, 1.0, 1.0}, 0.1));
  EXPECT_EQ(test::errorMessageOf([&] { s.job.checkSupported(); }),
            "the scene has 14 visible volumes; a fused frame samples at most 13 (one texture "
            "unit each); hide some with \"visible\": false");
}

}  // namespace
}  // namespace easel
