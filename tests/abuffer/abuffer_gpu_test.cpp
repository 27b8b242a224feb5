// The GPU A-buffer (static, ppAO, ppDP, ppAO+ppDP) against the CPU reference and closed forms:
// depth complexity, fragments dropped, the order each pixel resolved its fragments in (hash),
// the colour (float against double: tolerance stated per test), bucket dispatches, pool growth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "data/error.h"
#include "fusion/abuffer/abuffer_reference.h"
#include "fusion/abuffer/abuffer_renderer.h"
#include "fusion/render/mesh_hit.h"
#include "tests/abuffer/hybrid_scenes.h"
#include "tests/raycast/gpu_fixture.h"

namespace easel::test {
namespace {

class ABufferGpuTest : public GpuTest {
 protected:
  ABufferRenderer& renderer() {
    if (!renderer_) renderer_ = std::make_unique<ABufferRenderer>();
    return *renderer_;
  }
  std::unique_ptr<ABufferRenderer> renderer_;
};

ABufferOptions optionsFor(ABufferMethod m) {
  ABufferOptions o;
  o.method = m;
  return o;
}

const ABufferMethod kAll[] = {ABufferMethod::Static, ABufferMethod::PpAO, ABufferMethod::PpDP,
                              ABufferMethod::PpAOPpDP};

// N parallel quads of colour c and opacity a in front of the camera.
HybridScene parallelQuads(int n, int size, bool orthographic, glm::dvec3 c, double a) {
  HybridScene s;
  axisCamera(s.job, size, orthographic);
  for (int i = 0; i < n; ++i) s.addMesh(quadY(-50.0 + 90.0 * i / std::max(n, 1)), {c, a});
  return s;
}

double maxChannelDifference(const Image& a, const Image& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(double(a.rgba[i][k]) - b.rgba[i][k]));
  return d;
}

// Every pixel of the N-quad scene has depth complexity N. The composite over the background is
// c (1 - (1 - a)^N) + bg (1 - a)^N for the methods that keep all N, and the same with N = 64
// for the static baseline, which drops N - 64 per pixel. Float against the closed form: 2e-5
// per layer composited.
TEST_F(ABufferGpuTest, ParallelQuadsMatchTheClosedFormForEveryMethod) {
  const glm::dvec3 c(0.9, 0.5, 0.2);
  const double a = 0.05;
  for (int n : {1, 7, 64, 300}) {
    for (bool ortho : {true, false}) {
      HybridScene s = parallelQuads(n, 32, ortho, c, a);
      for (ABufferMethod m : kAll) {
        SCOPED_TRACE(std::to_string(n) + " quads, " + abufferMethodName(m) +
                     (ortho ? ", orthographic" : ", perspective"));
        ABufferStats st;
        const Image img = renderer().render(s.job, optionsFor(m), &st);
        const int kept = m == ABufferMethod::Static ? std::min(n, 64)
                         : m == ABufferMethod::PpAO ? std::min(n, 256)
                                                    : n;
        EXPECT_EQ(st.fragments, std::uint64_t(n) * 32 * 32);
        EXPECT_EQ(st.dropped, std::uint64_t(n - kept) * 32 * 32);
        for (std::uint32_t dc : st.depthComplexity) ASSERT_EQ(dc, std::uint32_t(n));
        const double keep = std::pow(1.0 - a, kept);
        const glm::dvec4 bg = s.job.fused.settings.background;
        // The headlight's Lambert term is 1 for the orthographic rays, |n . d| otherwise.
        for (int y = 0; y < 32; y += 7)
          for (int x = 0; x < 32; x += 5) {
            const Ray ray = cameraRay(s.job.fused.camera, x, y, 32, 32);
            const glm::dvec3 shaded =
                shadeMesh(c, {0.0, 1.0, 0.0}, ray.dir, s.job.fused.meshShading);
            const glm::dvec3 want = shaded * (1.0 - keep) + glm::dvec3(bg) * keep;
            const glm::vec4 got = img.at(x, y);
            for (int k = 0; k < 3; ++k) ASSERT_NEAR(got[k], want[k], 2e-5 * kept) << x << "," << y;
          }
      }
    }
  }
}

// Every pixel resolves the reference's fragments in the reference's order (the order hash), on
// a scene of coplanar quads from several meshes (z-fighting: equal depths, ordered by mesh id),
// random triangles and two overlapping volumes; colours agree to 2e-4 wherever the lists do.
TEST_F(ABufferGpuTest, EveryMethodResolvesTheReferenceOrder) {
  HybridScene s;
  axisCamera(s.job, 48, false);
  s.job.fused.settings.earlyTermination = 1.0;
  std::mt19937 rng(7);
  for (int i = 0; i < 3; ++i)
    s.addMesh(quadY(-20.0, -15.3, 14.1, -13.2, 12.7), {0.3 * i, 0.6, 0.9 - 0.3 * i, 0.2});
  s.addMesh(randomTriangles(rng, 400, {-14, -30, -14}, {14, 25, 14}, 4.0), {0.8, 0.8, 0.3, 0.15});
  s.addVolume(constantCube(100.0), flatTf({0.2, 0.9, 0.4}, 0.02));
  s.addVolume(constantCube(120.0), flatTf({0.9, 0.2, 0.4}, 0.03),
              rigid(25.0, {0.2, 0.3, 1.0}, {4.0, 3.0, -2.0}));
  HybridReferenceStats ref;
  const Image want = renderHybridReference(s.job, &ref, 2);
  for (ABufferMethod m : {ABufferMethod::PpAO, ABufferMethod::PpDP, ABufferMethod::PpAOPpDP}) {
    SCOPED_TRACE(abufferMethodName(m));
    ABufferStats st;
    const Image got = renderer().render(s.job, optionsFor(m), &st);
    EXPECT_EQ(st.dropped, 0u);
    std::size_t complexityDiffers = 0, orderDiffers = 0;
    double colourDifference = 0.0;  // over the pixels whose lists agree
    for (std::size_t p = 0; p < st.depthComplexity.size(); ++p) {
      if (st.depthComplexity[p] != ref.depthComplexity.count[p]) {
        ++complexityDiffers;  // a proxy or triangle edge through a pixel centre (float)
        continue;
      }
      if (st.pixelStats[p].x != ref.resolved[p] || st.pixelStats[p].y != ref.orderHash[p])
        ++orderDiffers;
      for (int k = 0; k < 4; ++k)
        colourDifference =
            std::max(colourDifference, std::abs(double(got.rgba[p][k]) - double(want.rgba[p][k])));
    }
    // Rasterisation and double-precision ray hits may disagree on a pixel whose centre lies
    // within float rounding of an edge: at most 0.5% of the pixels.
    EXPECT_LE(complexityDiffers, st.depthComplexity.size() / 200);
    EXPECT_EQ(orderDiffers, 0u);
    EXPECT_LE(colourDifference, 2e-4);
  }
}

// Z-fighting: the build appends fragments in whatever order llvmpipe's threads reach them (the
// atomic counter's order differs from run to run), but the key orders them; five renders of
// coplanar meshes of different colours are identical to the last bit, and show the colour
// order the mesh indices give (the last mesh drawn over the first).
TEST_F(ABufferGpuTest, CoplanarMeshesResolveTheSameFromRunToRun) {
  HybridScene s;
  axisCamera(s.job, 40, false);
  const glm::dvec3 colours[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
  for (const glm::dvec3& c : colours) s.addMesh(quadY(-20.0, -15.3, 14.1, -13.2, 12.7), {c, 0.6});
  const Image first = renderer().render(s.job, optionsFor(ABufferMethod::PpAOPpDP));
  for (int run = 0; run < 4; ++run) {
    ABufferRenderer fresh;  // a new pool: other allocation order
    const Image again = fresh.render(s.job, optionsFor(ABufferMethod::PpDP));
    ASSERT_EQ(maxChannelDifference(first, again), 0.0) << "run " << run;
  }
  // Front to back by mesh index: red composited first, so it dominates.
  const glm::vec4 centre = first.at(20, 20);
  EXPECT_GT(centre.r, centre.g);
  EXPECT_GT(centre.g, centre.b);
  HybridReferenceStats ref;
  const Image want = renderHybridReference(s.job, &ref, 2);
  EXPECT_LE(maxChannelDifference(first, want), 1e-4);
}

// One pixel with 10,000 fragments (9,998 quads and a volume's two proxies) peeled with M = 8:
// exactly ceil(10000 / 8) = 1250 passes, every fragment resolved once in the reference's order.
TEST_F(ABufferGpuTest, PeelingTenThousandFragmentsTakesCeilNOverMPasses) {
  HybridScene s;
  axisCamera(s.job, 1, true);
  for (int i = 0; i < 9998; ++i)
    s.addMesh(quadY(-45.0 + 0.009 * i, -15.3, 14.1, -13.2, 12.7), {0.5, 0.7, 0.9, 0.0003});
  s.addVolume(constantCube(100.0), flatTf({0.2, 0.9, 0.4}, 0.01));
  HybridReferenceStats ref;
  const Image want = renderHybridReference(s.job, &ref, 2);
  ASSERT_EQ(ref.depthComplexity.count[0], 10000u);
  ABufferOptions o = optionsFor(ABufferMethod::PpDP);
  o.peelArray = 8;
  ABufferStats st;
  const Image got = renderer().render(s.job, o, &st);
  EXPECT_EQ(st.depthComplexity[0], 10000u);
  EXPECT_EQ(st.maxPasses, 1250u);
  EXPECT_EQ(st.pixelStats[0].x, 10000u);
  EXPECT_EQ(st.pixelStats[0].y, ref.orderHash[0]);
  EXPECT_LE(maxChannelDifference(got, want), 2e-4);
}

// The static baseline keeps the 64 nearest fragments, as the reference's keepNearest = 64.
TEST_F(ABufferGpuTest, StaticBaselineDropsWhatTheReferenceDrops) {
  HybridScene s = parallelQuads(100, 16, false, {0.4, 0.8, 0.3}, 0.04);
  HybridReferenceOptions keep64;
  keep64.keepNearest = 64;
  HybridReferenceStats ref;
  const Image want = renderHybridReference(s.job, &ref, 2, keep64);
  ABufferStats st;
  const Image got = renderer().render(s.job, optionsFor(ABufferMethod::Static), &st);
  EXPECT_EQ(st.dropped, ref.droppedFragments);
  EXPECT_EQ(st.dropped, 36u * 16 * 16);
  for (std::size_t p = 0; p < st.pixelStats.size(); ++p) {
    EXPECT_EQ(st.pixelStats[p].w, 64u);
    EXPECT_EQ(st.pixelStats[p].y, ref.orderHash[p]);
  }
  EXPECT_LE(maxChannelDifference(got, want), 1e-4);
}

// ppAO runs one program per non-empty bucket; the indirect dispatches read back cover exactly
// the bucket populations, which equal the DCH's (from the reference's fragment lists).
TEST_F(ABufferGpuTest, BucketDispatchesCoverTheDchPopulations) {
  HybridScene s;
  axisCamera(s.job, 64, false);
  // Nested spheres-like layering: quads of shrinking size make a rapidly decreasing DCH.
  for (int i = 0; i < 40; ++i) {
    const double r = 30.0 * std::pow(0.9, i) + 0.37;
    s.addMesh(quadY(-30.0 + i, -r, r * 1.01, -r * 0.99, r), {0.6, 0.4, 0.8, 0.05});
  }
  HybridReferenceStats ref;
  renderHybridReference(s.job, &ref, 2);
  ABufferStats st;
  renderer().render(s.job, optionsFor(ABufferMethod::PpAO), &st);
  const auto want =
      bucketPopulations(depthComplexityHistogram(DepthComplexity{64, 64, st.depthComplexity}),
                        ABufferOptions().bucketSizes);
  std::vector<std::uint64_t> got(want.size(), 0);
  std::set<std::string> programs;
  for (const BucketReport& b : st.buckets) {
    EXPECT_GT(b.population, 0u) << "empty buckets are skipped";
    EXPECT_EQ(b.dispatchGroups, (b.population + kResolveGroup - 1) / kResolveGroup);
    const std::vector<int> sizes = ABufferOptions().bucketSizes;
    const auto idx = std::find(sizes.begin(), sizes.end(), b.bucket.arraySize) - sizes.begin();
    got[std::size_t(idx)] = b.population;
    programs.insert(b.program);
  }
  EXPECT_EQ(got, want);
  EXPECT_EQ(programs.size(), st.buckets.size());
  // The GPU's complexities are the reference's but for pixels on an edge (float).
  std::size_t differs = 0;
  for (std::size_t p = 0; p < st.depthComplexity.size(); ++p)
    differs += st.depthComplexity[p] != ref.depthComplexity.count[p];
  EXPECT_LE(differs, st.depthComplexity.size() / 200);
  // Every covered pixel was resolved once, by its bucket's dispatch.
  for (std::size_t p = 0; p < st.pixelStats.size(); ++p)
    EXPECT_EQ(st.pixelStats[p].z, st.depthComplexity[p] > 0 ? 1u : 0u);
}

// A pool that starts at one fragment grows (doubling) and the frame is rebuilt until nothing
// overflows; the image is that of a pool large from the start. Past the cap: a LimitError.
TEST_F(ABufferGpuTest, PoolGrowsFromOneFragmentAndRefusesPastItsCap) {
  HybridScene s = parallelQuads(20, 24, false, {0.9, 0.9, 0.2}, 0.1);
  ABufferOptions big = optionsFor(ABufferMethod::PpAOPpDP);
  big.initialPoolFragments = 1 << 20;
  const Image want = ABufferRenderer().render(s.job, big);
  ABufferOptions tiny = big;
  tiny.initialPoolFragments = 1;
  ABufferStats st;
  const Image got = ABufferRenderer().render(s.job, tiny, &st);
  EXPECT_EQ(st.poolGrowths, 1);
  EXPECT_GE(st.poolCapacity, 20u * 24 * 24);
  EXPECT_EQ(maxChannelDifference(got, want), 0.0);
  ABufferOptions capped = tiny;
  capped.maxPoolBytes = 1000 * kFragmentBytes;
  try {
    ABufferRenderer().render(s.job, capped);
    FAIL() << "expected a LimitError";
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("11520 fragments"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cap of 1000"), std::string::npos) << e.what();
  }
}

// The deepest known-complexity scene: 1000 layers at 64x64 (4.1M fragments, within the
// 128 MiB pool llvmpipe allows). ppAO+ppDP resolves all of them (the deep pixels peel 256 per
// pass, the largest bucket's size); the static baseline keeps 64 and drops 936 per pixel.
TEST_F(ABufferGpuTest, ThousandLayersAtSixtyFour) {
  const glm::dvec3 c(0.3, 0.6, 0.9);
  const double a = 0.004;
  HybridScene s = parallelQuads(1000, 64, true, c, a);
  const ABufferOptions deep = optionsFor(ABufferMethod::PpAOPpDP);
  for (const ABufferOptions& o : {deep, optionsFor(ABufferMethod::Static)}) {
    SCOPED_TRACE(abufferMethodName(o.method));
    ABufferStats st;
    const Image img = renderer().render(s.job, o, &st);
    const int kept = o.method == ABufferMethod::Static ? 64 : 1000;
    EXPECT_EQ(st.fragments, 1000u * 64 * 64);
    EXPECT_EQ(st.dropped, std::uint64_t(1000 - kept) * 64 * 64);
    const double keep = std::pow(1.0 - a, kept);
    const glm::dvec3 shaded =
        shadeMesh(c, {0.0, 1.0, 0.0}, {0.0, 1.0, 0.0}, s.job.fused.meshShading);
    const glm::dvec3 want =
        shaded * (1.0 - keep) + glm::dvec3(s.job.fused.settings.background) * keep;
    for (const glm::vec4& px : img.rgba)
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(px[k], want[k], 2e-5 * kept);
    if (o.method != ABufferMethod::Static) {
      EXPECT_EQ(st.maxPasses, 4u);
    }
  }
}

// The eye inside a volume's box: its front faces are behind the eye, so there is only the exit
// fragment and the volume is active from the start, as in the reference.
TEST_F(ABufferGpuTest, EyeInsideTheVolume) {
  HybridScene s;
  axisCamera(s.job, 32, false);
  s.job.fused.camera.eye = {0.0, -5.0, 0.0};
  s.addMesh(quadY(4.0, -15.3, 14.1, -13.2, 12.7), {0.9, 0.3, 0.3, 0.3});
  s.addVolume(constantCube(100.0), flatTf({0.2, 0.9, 0.4}, 0.05));
  HybridReferenceStats ref;
  const Image want = renderHybridReference(s.job, &ref, 2);
  ABufferStats st;
  const Image got = renderer().render(s.job, optionsFor(ABufferMethod::PpAOPpDP), &st);
  for (std::size_t p = 0; p < st.depthComplexity.size(); ++p) {
    ASSERT_EQ(st.depthComplexity[p], 2u) << "the quad and the exit";
    EXPECT_EQ(st.pixelStats[p].y, ref.orderHash[p]);
  }
  EXPECT_LE(maxChannelDifference(got, want), 2e-4);
}

// A list longer than one shader invocation may loop over (llvmpipe ends any loop nest after
// 65,535 iterations) is reported as a LimitError, never resolved as if it were complete. GPUs
// without such a limit resolve it.
TEST_F(ABufferGpuTest, AListBeyondTheLoopLimitIsRefusedNotTruncated) {
  HybridScene s;
  axisCamera(s.job, 1, true);
  for (int i = 0; i < 70000; ++i)
    s.addMesh(quadY(-45.0 + 0.0012 * i, -15.3, 14.1, -13.2, 12.7), {0.5, 0.5, 0.5, 0.0001});
  ABufferOptions o = optionsFor(ABufferMethod::PpDP);
  o.peelArray = 1024;
  if (!sharedContext().isSoftware()) {
    ABufferStats st;
    renderer().render(s.job, o, &st);
    EXPECT_EQ(st.pixelStats[0].x, 70000u);
    return;
  }
  try {
    renderer().render(s.job, o);
    FAIL() << "expected a LimitError";
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("65,535"), std::string::npos) << e.what();
  }
}

TEST_F(ABufferGpuTest, BadOptionsAreRefused) {
  HybridScene s = parallelQuads(2, 8, false, {1, 1, 1}, 0.5);
  ABufferOptions o;
  o.bucketSizes = {8, 4};
  EXPECT_THROW(renderer().render(s.job, o), Error);
  o = ABufferOptions();
  o.peelArray = 0;
  EXPECT_THROW(renderer().render(s.job, o), Error);
  EXPECT_THROW(parseABufferMethod("ppx"), Error);
}

}  // namespace
}  // namespace easel::test
