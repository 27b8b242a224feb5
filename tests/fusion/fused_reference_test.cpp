// The fused CPU reference against closed forms, and the GL-free pieces of the fused renderer:
// visible extents, the shader key, the mesh hit test and projection, job validation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <glm/geometric.hpp>

#include "data/error.h"
#include "fusion/bsp/convex_polyhedron.h"
#include "fusion/render/fused_reference.h"
#include "fusion/render/fused_shader_key.h"
#include "fusion/render/mesh_hit.h"
#include "fusion/render/region_tiles.h"
#include "fusion/render/visible_boxes.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/fusion/fused_scenes.h"

namespace easel {
namespace {

using test::FusedScene;

// TF tables hold float entries (what the GPU samples): corrected opacities carry float rounding.
constexpr double kTableRounding = 1e-7;

using test::constantCube;
using test::flatTf;

FusedJob axisJob(FusedScene& s) {
  s.job.settings.width = s.job.settings.height = 8;
  s.job.settings.step = 0.5;
  s.job.settings.earlyTermination = 1.0;
  s.job.settings.background = {0.0, 0.0, 0.0, 0.0};
  s.job.camera.eye = {0.0, -100.0, 0.0};
  s.job.camera.target = {0.0, 0.0, 0.0};
  return s.job;
}

// Along the y axis through the cube: samples at t = k * 0.5 with t in [90, 110].
int samplesThroughCube() {
  int n = 0;
  for (int k = 0; k <= 400; ++k)
    if (k * 0.5 >= 90.0 && k * 0.5 <= 110.0) ++n;
  return n;
}

TEST(FusedReference, TwoCoincidentVolumesCombineAsStackedAbsorbers) {
  FusedScene s;
  s.add(constantCube(), glm::dmat4(1.0), flatTf({1.0, 0.0, 0.0}, 0.02));
  s.add(constantCube(), glm::dmat4(1.0), flatTf({0.0, 0.0, 1.0}, 0.06));
  FusedJob job = axisJob(s);
  const Ray ray{{0.0, -100.0, 0.0}, {0.0, 1.0, 0.0}};
  const RayResult r = traceFusedReferenceRay(job, ray);
  // Per sample: a_i corrected for 0.5 mm, A = 1 - (1-a1)(1-a2), C = (a1 c1 + a2 c2) / (a1 + a2).
  const double a1 = 1.0 - std::pow(1.0 - 0.02, 0.5), a2 = 1.0 - std::pow(1.0 - 0.06, 0.5);
  const double A = 1.0 - (1.0 - a1) * (1.0 - a2);
  const double alpha = 1.0 - std::pow(1.0 - A, samplesThroughCube());
  EXPECT_NEAR(r.rgba.a, alpha, 1e-6);
  EXPECT_NEAR(r.rgba.r, alpha * a1 / (a1 + a2), 1e-6);
  EXPECT_NEAR(r.rgba.b, alpha * a2 / (a1 + a2), 1e-6);
  EXPECT_EQ(r.samples, std::uint64_t(samplesThroughCube()));
}

TEST(FusedReference, WeightScalesTheSampleOpacityAndZeroHidesTheVolume) {
  FusedScene s;
  s.add(constantCube(), glm::dmat4(1.0), flatTf({1.0, 0.0, 0.0}, 0.05)).weight = 0.5;
  s.add(constantCube(), glm::dmat4(1.0), flatTf({0.0, 1.0, 0.0}, 0.5)).weight = 0.0;
  FusedJob job = axisJob(s);
  const RayResult r = traceFusedReferenceRay(job, {{0.0, -100.0, 0.0}, {0.0, 1.0, 0.0}});
  const double a = 0.5 * (1.0 - std::pow(1.0 - 0.05, 0.5));
  const double alpha = 1.0 - std::pow(1.0 - a, samplesThroughCube());
  EXPECT_NEAR(r.rgba.a, alpha, kTableRounding);
  EXPECT_NEAR(r.rgba.r, alpha, kTableRounding);
  EXPECT_EQ(r.rgba.g, 0.0);
}

TEST(FusedReference, OneVolumeRendersExactlyAsTheSingleVolumeReference) {
  FusedScene s = test::overlappingBlobs(32);
  s.job.volumes.resize(1);
  s.job.settings.shading = true;
  const Image fused = renderFusedReference(s.job);
  const Image single = renderReference(s.job.volumeJob(0));
  const ImageError e = compareImages(fused, single);
  EXPECT_LT(e.maxError, 1e-6);
}

TEST(FusedReference, AVolumeOutsideTheRayChangesNothing) {
  FusedScene s = test::overlappingBlobs(32);
  const Image both = renderFusedReference(s.job);
  s.job.volumes[1].volume = s.volumes[1].get();
  s.volumes[1]->voxelToWorld = test::rigid(0.0, {0, 0, 1}, {5000.0, 0.0, 0.0}) *
                               s.volumes[1]->voxelToWorld;
  const Image far = renderFusedReference(s.job);
  s.job.volumes.resize(1);
  const Image alone = renderFusedReference(s.job);
  EXPECT_EQ(compareImages(far, alone).maxError, 0.0);
  EXPECT_GT(compareImages(both, alone).maxError, 0.05);  // the overlap does show
}

TEST(FusedReference, NonFiniteVoxelsDropOnlyTheirVolumeFromTheSample) {
  FusedScene s;
  Volume broken = constantCube();
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 20; ++i) broken.setStored(i, j, k, std::nan(""));
  s.add(constantCube(), glm::dmat4(1.0), flatTf({1.0, 0.0, 0.0}, 0.05));
  s.add(std::move(broken), glm::dmat4(1.0), flatTf({0.0, 1.0, 0.0}, 0.5));
  FusedJob job = axisJob(s);
  const RayResult r = traceFusedReferenceRay(job, {{0.0, -100.0, 0.0}, {0.0, 1.0, 0.0}});
  const double a = 1.0 - std::pow(1.0 - 0.05, 0.5);
  EXPECT_NEAR(r.rgba.a, 1.0 - std::pow(1.0 - a, samplesThroughCube()), kTableRounding);
  EXPECT_EQ(r.rgba.g, 0.0);
}

TEST(FusedReference, TinyOpacitiesKeepTheirPrecision) {
  FusedScene s;
  s.add(constantCube(), glm::dmat4(1.0), flatTf({1.0, 1.0, 1.0}, 1e-12));
  s.add(constantCube(), glm::dmat4(1.0), flatTf({1.0, 1.0, 1.0}, 1e-12));
  FusedJob job = axisJob(s);
  job.settings.opacityCorrection = OpacityCorrection::PerSample;
  const RayResult r = traceFusedReferenceRay(job, {{0.0, -100.0, 0.0}, {0.0, 1.0, 0.0}});
  // Each sample: 2 * 0.5e-12 (corrected for half a unit); 1 - prod(1 - a_i) done naively in
  // double would lose a few digits here, the accumulated form does not.
  EXPECT_NEAR(r.rgba.a / (samplesThroughCube() * 1e-12), 1.0, 1e-6);
}

TEST(FusedReference, OpaqueMeshEndsTheRayAndShowsBehindTheVolume) {
  FusedScene s;
  s.add(constantCube(), glm::dmat4(1.0), flatTf({1.0, 0.0, 0.0}, 0.05));
  const Mesh wall = test::boxMesh({-30.0, 0.0, -30.0}, {30.0, 1.0, 30.0});
  s.job.meshes.push_back({&wall, {0.0, 1.0, 0.0}, "wall"});
  FusedJob job = axisJob(s);
  const RayResult r = traceFusedReferenceRay(job, {{0.0, -100.0, 0.0}, {0.0, 1.0, 0.0}});
  int n = 0;  // samples in [90, 100): the wall's front face is at y = 0, t = 100
  for (int k = 180; k < 200; ++k) ++n;
  const double a = 1.0 - std::pow(1.0 - 0.05, 0.5);
  const double front = 1.0 - std::pow(1.0 - a, n);
  EXPECT_NEAR(r.rgba.r, front, kTableRounding);
  // Face normal along the ray: ambient + diffuse = 1.
  EXPECT_NEAR(r.rgba.g, 1.0 - front, kTableRounding);
  EXPECT_EQ(r.rgba.a, 1.0);
  EXPECT_EQ(r.samples, std::uint64_t(n));
}

TEST(MeshHit, NearestTriangleInFrontOfTheOrigin) {
  FusedJob job;
  const Mesh a = test::boxMesh({-1, 5, -1}, {1, 6, 1});
  const Mesh b = test::boxMesh({-1, -8, -1}, {1, -7, 1});  // behind the ray origin
  job.meshes.push_back({&a, {1.0, 1.0, 1.0}, "a"});
  job.meshes.push_back({&b, {1.0, 1.0, 1.0}, "b"});
  const MeshHit hit = nearestMeshHit(job, {{0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}});
  ASSERT_TRUE(hit.hit());
  EXPECT_NEAR(hit.t, 5.0, 1e-12);
  EXPECT_FALSE(nearestMeshHit(job, {{5.0, 0.0, 0.0}, {0.0, 1.0, 0.0}}).hit());
  const glm::dvec3 grazing = shadeMesh({1.0, 0.5, 0.2}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {});
  EXPECT_NEAR(grazing.r, 0.25, 1e-12);  // ambient only
}

TEST(RegionTiles, ProjectedRectHoldsEveryPixelWhoseRayMeetsTheCell) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int w = 40, h = 30;
  int hits = 0;
  for (int trial = 0; trial < 200; ++trial) {
    fusion::OrientedBox box;
    box.indexToWorld = test::rigid(180.0 * u(rng), {u(rng), u(rng), 1.0},
                                   {20 * u(rng), 20 * u(rng), 20 * u(rng)});
    box.lo = glm::dvec3(-5.0 - 5.0 * std::abs(u(rng)));
    box.hi = glm::dvec3(5.0 + 20.0 * std::abs(u(rng)));
    const fusion::ConvexPolyhedron cell = fusion::ConvexPolyhedron::fromBox(box);
    Camera cam;
    cam.eye = glm::dvec3(60 * u(rng), -80.0 + 60 * u(rng), 60 * u(rng));  // sometimes inside
    cam.target = glm::dvec3(10 * u(rng), 0.0, 10 * u(rng));
    cam.orthographic = trial % 3 == 0;
    cam.orthoHeight = 80.0;
    const ScreenRect r = projectedRect(cell.vertices, cam, w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const Ray ray = cameraRay(cam, x, y, w, h);
        const auto span = cell.clipRay(ray.origin, ray.dir);
        if (!span || span->second < std::max(span->first, 0.0)) continue;
        ++hits;
        ASSERT_TRUE(x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1)
            << "trial " << trial << " pixel " << x << "," << y << " outside [" << r.x0 << ","
            << r.y0 << "]-[" << r.x1 << "," << r.y1 << "]";
      }
  }
  EXPECT_GT(hits, 10000);
}

TEST(RegionTiles, BinningKeepsFrontToBackOrderWithinEachTile) {
  const std::vector<ScreenRect> rects = {{0, 0, 40, 40}, {20, 20, 25, 25}, {}, {0, 0, 5, 5}};
  const RegionTiles t = binRegions(rects, 48, 32, 16);
  EXPECT_EQ(t.tilesX, 3);
  EXPECT_EQ(t.tilesY, 2);
  auto list = [&](int tile) {
    return std::vector<std::uint32_t>(t.entries.begin() + t.offsets[tile],
                                      t.entries.begin() + t.offsets[tile + 1]);
  };
  EXPECT_EQ(list(0), (std::vector<std::uint32_t>{0, 3}));
  EXPECT_EQ(list(4), (std::vector<std::uint32_t>{0, 1}));  // tile (1, 1)
  EXPECT_EQ(list(2), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(t.offsets.back(), t.entries.size());
}

TEST(VisibleBoxes, ShrinkToTheBricksTheTfCanShowAndVanishWhenNothingShows) {
  Volume v({64, 64, 64}, VoxelType::F32);
  for (int k = 20; k < 30; ++k)
    for (int j = 40; j < 50; ++j)
      for (int i = 5; i < 12; ++i) v.setStored(i, j, k, 500.0);
  const MinMaxGrid grid = computeMinMaxGrid(v, kExtentBlock);
  const TfLut showBright = flatTf({1, 1, 1}, 0.0).bake(64);  // transparent everywhere
  EXPECT_FALSE(visibleBox(v, grid, showBright, 1.0).has_value());
  const TfLut bright = TransferFunction({{300.0, {1, 1, 1, 0.0}}, {400.0, {1, 1, 1, 0.5}}}).bake(64);
  const auto box = visibleBox(v, grid, bright, 1.0);
  ASSERT_TRUE(box.has_value());
  // Bricks hold the range of their samples' kernel footprint (2 voxels beyond): the box covers
  // the bright voxels with a brick's margin at most, and is well inside the volume.
  for (int a = 0; a < 3; ++a) {
    const int lo[3] = {5, 40, 20}, hi[3] = {11, 49, 29};
    EXPECT_LE(box->lo[a], lo[a] - 0.5);
    EXPECT_GE(box->hi[a], hi[a] + 0.5);
    EXPECT_GE(box->lo[a], lo[a] - 2.5 - kExtentBlock);
    EXPECT_LE(box->hi[a], hi[a] + 2.5 + kExtentBlock);
  }
  EXPECT_FALSE(visibleBox(v, grid, bright, 0.0).has_value());  // weight 0: invisible
}

TEST(FusedShaderKey, SpecialisesThePresentMasksMostFrequentFirst) {
  std::map<std::uint32_t, std::uint32_t> caseOf;
  // Shares: mask 3 has 3, mask 1 has 2.5, mask 2 has 4 (one big region).
  const FusedShaderKey k = fusedShaderKey(RenderSettings{}, 3, false, {1, 3, 3, 2, 3, 1},
                                          {1.0, 1.0, 1.0, 4.0, 1.0, 1.5}, kMaxSpecialisedCombos,
                                          &caseOf);
  EXPECT_EQ(k.combos, (std::vector<std::uint32_t>{2, 3, 1}));
  EXPECT_FALSE(k.generic);
  EXPECT_EQ(caseOf.at(2), 0u);
  const auto d = k.defines();
  EXPECT_EQ(d.at("FUSION_VOLUMES"), "3");
  EXPECT_EQ(d.at("FUSION_COMBOS"), "3");
  EXPECT_EQ(d.at("FUSION_COMBO_2"), "1u");
  EXPECT_EQ(d.count("FUSION_COMBO_3"), 0u);
  EXPECT_EQ(k.name(), "fused-trilinear-3v-m2.3.1");
  // A limit of one: the rest share the generic case.
  const FusedShaderKey one = fusedShaderKey(RenderSettings{}, 3, false, {1, 3, 2},
                                            {1.0, 1.0, 1.0}, 1);
  EXPECT_EQ(one.combos.size(), 1u);
  EXPECT_TRUE(one.generic);
}

TEST(FusedShaderKey, MasksBeyondTheSpecialisedOnesShareTheGenericCase) {
  std::vector<std::uint32_t> masks;
  for (std::uint32_t m = 1; m <= 20; ++m) masks.push_back(m);
  std::map<std::uint32_t, std::uint32_t> caseOf;
  const FusedShaderKey k = fusedShaderKey(RenderSettings{}, 5, true, masks,
                                          std::vector<double>(masks.size(), 1.0),
                                          kMaxSpecialisedCombos, &caseOf);
  EXPECT_EQ(int(k.combos.size()), kMaxSpecialisedCombos);
  EXPECT_TRUE(k.generic);
  EXPECT_GE(caseOf.at(20), std::uint32_t(kMaxSpecialisedCombos));
  EXPECT_EQ(k.defines().count("FUSION_GENERIC"), 1u);
  EXPECT_EQ(k.defines().count("MESH_DEPTH"), 1u);
}

TEST(FusedJob, CommonStepAndPerVolumeJobs) {
  FusedScene s = test::nestedPhantoms(16);
  EXPECT_NEAR(s.job.worldStep(), 1.0 * 0.6, 1e-12);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(s.job.volumeJob(i).worldStep(), 0.6, 1e-12);
}

std::string errorOf(const FusedJob& job) {
  try {
    job.checkSupported();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FusedJob, RefusesWhatFusionCannotDrawSayingWhatToChange) {
  FusedScene s = test::overlappingBlobs(16);
  EXPECT_EQ(errorOf(s.job), "");
  FusedJob j = s.job;
  j.settings.tfEvaluation = TfEvaluation::Analytic;
  EXPECT_NE(errorOf(j).find("tf_evaluation \"table\""), std::string::npos) << errorOf(j);
  j = s.job;
  j.settings.classification = Classification::PreIntegrated;
  EXPECT_NE(errorOf(j).find("classification \"post\""), std::string::npos);
  j = s.job;
  j.volumes[1].weight = 1.5;
  EXPECT_NE(errorOf(j).find("volume 1: weight"), std::string::npos) << errorOf(j);
  j = s.job;
  while (int(j.volumes.size()) <= kMaxFusedVolumes) j.volumes.push_back(j.volumes[0]);
  EXPECT_NE(errorOf(j).find("at most 13"), std::string::npos) << errorOf(j);
  j = s.job;
  const Mesh lines;  // no triangles
  j.meshes.push_back({&lines, {1, 1, 1}, "tracts.trx"});
  EXPECT_NE(errorOf(j).find("tracts.trx: the mesh has no triangles"), std::string::npos);
  j = s.job;
  j.volumes.clear();
  EXPECT_NE(errorOf(j).find("at least one volume"), std::string::npos);
}

}  // namespace
}  // namespace easel
