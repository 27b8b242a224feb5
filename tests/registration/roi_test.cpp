// Regions of interest without GL: the exact distance transform against brute force, the
// de-emphasis factor at its extremes, region names and numbers, transform files, label names,
// the scene's "atlas" block, and the whole atlas stage on a small synthetic atlas (registration,
// label transfer, distances, the disk cache, and its errors).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <random>

#include "classify/distance_transform.h"
#include "classify/registration/atlas_roi.h"
#include "classify/registration/transform_file.h"
#include "data/io/label_names.h"
#include "data/io/load_volume.h"
#include "data/io/write_volume.h"
#include "data/phantom/phantom.h"
#include "data/scene/scene.h"
#include "renderer/frame_setup.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/support/error_message.h"
#include "tests/support/scoped_env.h"

namespace easel {
namespace {

namespace fs = std::filesystem;
using test::errorMessageOf;
using test::inputErrorMessageOf;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("easel-roi-" + std::to_string(::getpid())) / name;
  fs::create_directories(d);
  return d;
}

void writeText(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// Squared distance to the nearest mask voxel by trying every one.
std::vector<double> bruteForce(const std::vector<std::uint8_t>& mask, std::array<int, 3> d,
                               glm::dvec3 s) {
  std::vector<double> out(mask.size(), std::numeric_limits<double>::infinity());
  auto idx = [&](int i, int j, int k) { return (std::size_t(k) * d[1] + j) * d[0] + i; };
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        for (int c = 0; c < d[2]; ++c)
          for (int b = 0; b < d[1]; ++b)
            for (int a = 0; a < d[0]; ++a)
              if (mask[idx(a, b, c)]) {
                const glm::dvec3 v = glm::dvec3(i - a, j - b, k - c) * s;
                out[idx(i, j, k)] = std::min(out[idx(i, j, k)], glm::dot(v, v));
              }
  return out;
}

TEST(DistanceTransform, MatchesBruteForceOnAnisotropicGrids) {
  std::mt19937 rng(7);
  const glm::dvec3 spacing(0.7, 1.3, 2.1);
  for (std::array<int, 3> d :
       {std::array<int, 3>{1, 1, 1}, {7, 5, 3}, {9, 1, 6}, {12, 10, 8}, {1, 13, 1}})
    for (double density : {0.01, 0.2, 0.8}) {
      std::vector<std::uint8_t> mask(static_cast<std::size_t>(d[0]) * d[1] * d[2]);
      std::bernoulli_distribution on(density);
      for (auto& m : mask) m = on(rng) ? 1 : 0;
      mask[mask.size() / 2] = 1;  // never empty
      const std::vector<double> fast = squaredDistanceToMask(mask, d, spacing, 2);
      const std::vector<double> slow = bruteForce(mask, d, spacing);
      for (std::size_t i = 0; i < mask.size(); ++i)
        ASSERT_NEAR(fast[i], slow[i], 1e-9 * (1.0 + slow[i]))
            << d[0] << "x" << d[1] << "x" << d[2] << " density " << density << " voxel " << i;
    }
}

TEST(DistanceTransform, EmptyAndFullMasks) {
  const std::array<int, 3> d{4, 3, 2};
  const ScalarGrid lattice = makeGrid(d, glm::dmat4(1.0));
  const ScalarGrid empty = signedDistance(std::vector<std::uint8_t>(24, 0), lattice);
  for (float x : empty.v) EXPECT_EQ(x, std::numeric_limits<float>::infinity());
  const ScalarGrid full = signedDistance(std::vector<std::uint8_t>(24, 1), lattice);
  for (float x : full.v) EXPECT_EQ(x, -std::numeric_limits<float>::infinity());
  EXPECT_EQ(errorMessageOf([&] {
              squaredDistanceToMask({1, 0}, d, glm::dvec3(1.0));
            }),
            "distance transform: the mask has 2 voxels, the grid 24");
  EXPECT_EQ(errorMessageOf([&] {
              squaredDistanceToMask(std::vector<std::uint8_t>(24), d, {1.0, 0.0, 1.0});
            }),
            "distance transform: spacing must be positive and finite");
}

TEST(DistanceTransform, SignedDistanceOfABallFollowsItsRadius) {
  const int n = 33;
  const glm::dmat4 m = glm::scale(glm::dmat4(1.0), glm::dvec3(0.5, 0.5, 0.75));
  const ScalarGrid lattice = makeGrid({n, n, n}, m);
  const glm::dvec3 c(8.0, 8.0, 12.0);
  const double r = 5.0;
  std::vector<std::uint8_t> mask(lattice.count());
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        mask[lattice.index(i, j, k)] =
            glm::length(glm::dvec3(m * glm::dvec4(i, j, k, 1)) - c) <= r ? 1 : 0;
  const ScalarGrid d = signedDistance(mask, lattice);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double truth = glm::length(glm::dvec3(m * glm::dvec4(i, j, k, 1)) - c) - r;
        const float v = d.at(i, j, k);
        EXPECT_EQ(v > 0.0f, !mask[lattice.index(i, j, k)]);
        // Between voxel centres: within a voxel diagonal (0.5, 0.5, 0.75 mm) of the truth.
        EXPECT_NEAR(v, truth, 1.04) << i << "," << j << "," << k;
      }
}

TEST(DistanceDeEmphasis, FactorAtTheExtremes) {
  DistanceDeEmphasis e{20.0, 0.25, DeEmphasis::Opacity};
  EXPECT_EQ(e.factor(-1e6), 1.0);
  EXPECT_EQ(e.factor(0.0), 1.0);
  EXPECT_DOUBLE_EQ(e.factor(10.0), 0.25 + 0.75 * 0.5);
  EXPECT_DOUBLE_EQ(e.factor(20.0), 0.25);
  EXPECT_DOUBLE_EQ(e.factor(1e30), 0.25);
  EXPECT_EQ(e.factor(std::numeric_limits<double>::infinity()), 0.25);
  e.margin = 0.0;  // a step
  EXPECT_EQ(e.factor(1e-12), 0.25);
  EXPECT_EQ(e.factor(0.0), 1.0);
  e.floor = 0.0;
  EXPECT_EQ(e.factor(1e-300), 0.0);
  e.floor = 1.0;  // nothing de-emphasised
  EXPECT_EQ(e.factor(50.0), 1.0);
}

TEST(DistanceDeEmphasis, ModesActOnOpacityAndSaturation) {
  const glm::dvec3 red(1.0, 0.0, 0.0);
  for (DeEmphasis mode : {DeEmphasis::Opacity, DeEmphasis::Saturation, DeEmphasis::Both}) {
    const DistanceDeEmphasis e{10.0, 0.0, mode};
    glm::dvec3 rgb = red;
    double a = 0.8;
    e.apply(5.0, rgb, a);
    EXPECT_DOUBLE_EQ(a, mode == DeEmphasis::Saturation ? 0.8 : 0.4);
    if (mode == DeEmphasis::Opacity) {
      EXPECT_EQ(rgb, red);
    } else {
      EXPECT_DOUBLE_EQ(rgb.r, 0.2126 + 0.5 * (1.0 - 0.2126));
      EXPECT_DOUBLE_EQ(rgb.g, 0.2126 * 0.5);
    }
    rgb = red;
    a = 0.8;
    e.apply(-3.0, rgb, a);  // inside: untouched
    EXPECT_EQ(rgb, red);
    EXPECT_EQ(a, 0.8);
  }
  EXPECT_EQ((DistanceDeEmphasis{-1.0, 0.1, DeEmphasis::Opacity}).problem(),
            "margin_mm must be in [0, 1000] mm, got -1.000000");
  EXPECT_EQ((DistanceDeEmphasis{5.0, 1.5, DeEmphasis::Opacity}).problem(),
            "floor must be in [0, 1], got 1.500000");
  EXPECT_NE((DistanceDeEmphasis{NAN, 0.1, DeEmphasis::Opacity}).problem(), "");
}

AtlasRoiSettings twoHemispheres(std::vector<std::string> regions) {
  AtlasRoiSettings s;
  s.enabled = true;
  s.templateFile = "t.nii.gz";
  s.labels = {{"lh.nii.gz", "left"}, {"rh.nii.gz", "right"}};
  s.regions = std::move(regions);
  return s;
}

TEST(AtlasRegions, ByNumberNameAndKey) {
  const std::vector<std::string> names{"", "Area hOc1 (V1, 17, CalcS)", "Area 4a (PreCG)"};
  const auto r = resolveRegions(
      twoHemispheres({"2", "Area hOc1 (V1, 17, CalcS)", "left:area 4a (precg)", "right:1"}), names,
      "scene.json:3");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].file, -1);
  EXPECT_EQ(r[0].label, 2);
  EXPECT_EQ(r[1].file, -1);
  EXPECT_EQ(r[1].label, 1);
  EXPECT_EQ(r[2].file, 0);
  EXPECT_EQ(r[2].label, 2);
  EXPECT_EQ(r[3].file, 1);
  EXPECT_EQ(r[3].label, 1);
  EXPECT_EQ(errorMessageOf([&] {
              resolveRegions(twoHemispheres({"Area hOc1 (V1, 17, CalcZ)"}), names, "s:3");
            }),
            "s:3: the atlas has no region named 'Area hOc1 (V1, 17, CalcZ)' (did you mean 'Area "
            "hOc1 (V1, 17, CalcS)'?); label files are qualified by left:, right:");
  EXPECT_EQ(errorMessageOf([&] { resolveRegions(twoHemispheres({"middle:4"}), names, "s:3"); }),
            "s:3: the atlas has no region named 'middle:4'; label files are qualified by left:, "
            "right:");
  EXPECT_EQ(errorMessageOf([&] { resolveRegions(twoHemispheres({"V1"}), {}, "s:3"); }),
            "s:3: region 'V1' is a name, but the atlas gives no 'names' file; give label numbers "
            "or a names file");
  EXPECT_EQ(errorMessageOf([&] { resolveRegions(twoHemispheres({"70000"}), {}, "s:3"); }),
            "s:3: region '70000': label numbers are at most 65535");
}

TEST(AtlasRegions, MaskIsTheUnionOfTheSelectors) {
  ScalarGrid a = makeGrid({4, 1, 1}, glm::dmat4(1.0)), b = a;
  a.v = {1, 2, 0, 2};
  b.v = {2, 1, 1, 0};
  EXPECT_EQ(regionMask({a, b}, {{-1, 1}}), (std::vector<std::uint8_t>{1, 1, 1, 0}));
  EXPECT_EQ(regionMask({a, b}, {{0, 2}}), (std::vector<std::uint8_t>{0, 1, 0, 1}));
  EXPECT_EQ(regionMask({a, b}, {{1, 2}, {0, 1}}), (std::vector<std::uint8_t>{1, 0, 0, 0}));
}

TEST(TransformFile, RoundTripsTheMappingInRas) {
  const fs::path dir = scratch("transform");
  const glm::dmat4 lattice = glm::translate(glm::dmat4(1.0), glm::dvec3(-10, 5, 2)) *
                             glm::scale(glm::dmat4(1.0), glm::dvec3(2.0, 1.5, 3.0));
  SpatialTransform t;
  t.affine = glm::translate(glm::dmat4(1.0), glm::dvec3(3, -4, 5)) *
             glm::rotate(glm::dmat4(1.0), 0.2, glm::dvec3(0.3, 0.4, 1.0));
  t.field = zeroField({9, 8, 7}, lattice);
  for (std::size_t i = 0; i < t.field.u.size(); ++i)
    t.field.u[i] = glm::vec3(std::sin(0.1 * double(i)), 0.5, -0.25 * std::cos(0.2 * double(i)));
  const fs::path file = dir / "field.nii.gz";
  writeTransformField(t, t.field.dims, lattice, file);
  const SpatialTransform back = loadTransformField(file);
  double worst = 0.0;
  for (int k = 0; k < 7; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 9; ++i) {
        const glm::dvec3 p(lattice * glm::dvec4(i, j, k, 1.0));
        worst = std::max(worst, glm::length(back.map(p) - t.map(p)));
      }
  EXPECT_LT(worst, 1e-4);  // float32 storage of displacements of ~20 mm
  // RAS in the file: x and y of the displacement negated.
  const Volume raw = loadVolume(file);
  const glm::dvec3 p0(lattice * glm::dvec4(0, 0, 0, 1.0));
  const glm::dvec3 d0 = t.map(p0) - p0;
  EXPECT_NEAR(raw.value(0, 0, 0, 0), -d0.x, 1e-4);
  EXPECT_NEAR(raw.value(0, 0, 0, 1), -d0.y, 1e-4);
  EXPECT_NEAR(raw.value(0, 0, 0, 2), d0.z, 1e-4);
}

TEST(TransformFile, RefusesWhatIsNotADisplacementField) {
  const fs::path dir = scratch("transform-bad");
  Volume scalar({3, 3, 3}, VoxelType::F32);
  writeVolume(scalar, dir / "scalar.nii");
  EXPECT_EQ(inputErrorMessageOf([&] { loadTransformField(dir / "scalar.nii"); }),
            (dir / "scalar.nii").string() +
                ": a displacement field has 3 components per voxel (x, y, z in mm); this file "
                "has 1");
  Volume wild({2, 2, 2}, VoxelType::F32, 3);
  wild.as<float>()[7] = std::numeric_limits<float>::quiet_NaN();
  writeVolume(wild, dir / "nan.nii");
  EXPECT_NE(inputErrorMessageOf([&] {
              loadTransformField(dir / "nan.nii");
            }).find("nan.nii: voxel (0, 1, 0) holds displacement nan mm"),
            std::string::npos);
}

TEST(LabelNames, NiiVueColormapsAndBareArrays) {
  const fs::path dir = scratch("names");
  writeText(dir / "cmap.json", R"({"R": [0, 1], "labels": ["", "Area 1"]})");
  EXPECT_EQ(loadLabelNames((dir / "cmap.json").string()), (std::vector<std::string>{"", "Area 1"}));
  writeText(dir / "bare.json", R"(["a", "b", "c"])");
  EXPECT_EQ(loadLabelNames((dir / "bare.json").string()).size(), 3u);
  writeText(dir / "none.json", "{\"R\": [0]}");
  EXPECT_NE(errorMessageOf([&] {
              loadLabelNames((dir / "none.json").string());
            }).find("needs a \"labels\" array"),
            std::string::npos);
  writeText(dir / "number.json", "{\"labels\": [\n\"a\",\n 7]}");
  const std::string m = errorMessageOf([&] { loadLabelNames((dir / "number.json").string()); });
  EXPECT_NE(m.find("number.json:3"), std::string::npos) << m;
  EXPECT_NE(m.find("a label name must be a string"), std::string::npos) << m;
  writeText(dir / "broken.json", "{\"labels\": [\"a\",");
  EXPECT_NE(errorMessageOf([&] { loadLabelNames((dir / "broken.json").string()); }), "(no error)");
  EXPECT_NE(
      errorMessageOf([&] { loadLabelNames((dir / "missing.json").string()); }).find("missing.json"),
      std::string::npos);
}

constexpr const char* kAtlasScene = R"({
  "version": 1,
  "volumes": [{
    "phantom": "torso", "dims": [24, 24, 24],
    "atlas": {
      "template": "t.nii.gz",
      "labels": ["lh.nii.gz", {"file": "rh.nii.gz", "key": "right"}],
      "names": "names.json",
      "regions": ["right:3", "Heart", 2],
      "registration": {"method": "demons", "affine": false, "levels": 1, "iterations": 3},
      "deemphasis": {"margin_mm": 12.5, "floor": 0.2, "mode": "both"}
    }
  }]
})";

TEST(AtlasScene, ParsesWritesAndRefuses) {
  const Scene s = parseScene(kAtlasScene, "/scenes/a.json");
  const AtlasRoiSettings& a = s.volumes[0].atlas;
  EXPECT_TRUE(a.enabled);
  EXPECT_EQ(a.templateFile, "/scenes/t.nii.gz");
  ASSERT_EQ(a.labels.size(), 2u);
  EXPECT_EQ(a.labels[0].key, "lh");
  EXPECT_EQ(a.labels[1].key, "right");
  EXPECT_EQ(a.regions, (std::vector<std::string>{"right:3", "Heart", "2"}));
  EXPECT_EQ(a.method, RegistrationMethod::Demons);
  EXPECT_FALSE(a.affine);
  EXPECT_EQ(a.deEmphasis, (DistanceDeEmphasis{12.5, 0.2, DeEmphasis::Both}));
  const Scene back = parseScene(sceneToJson(s), "/scenes/a.json");
  EXPECT_EQ(sceneDifference(s, back), "");

  auto refusal = [](const std::string& atlas) {
    const std::string text =
        R"({"version": 1, "volumes": [{"phantom": "torso", "atlas": )" + atlas + "}]}";
    return errorMessageOf([&] { parseScene(text, "x.json"); });
  };
  EXPECT_NE(refusal(R"({"labels": "l.nii", "regions": [1]})").find("needs 'template'"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"template": "t.nii", "labels": "l.nii", "regions": []})")
                .find("expected a list of label names or numbers"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"template": "t.nii", "labels": "l.nii", "regions": [1],
                        "registration": {"method": "demon"}})")
                .find("unknown registration method 'demon'"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"template": "t.nii", "labels": "l.nii", "regions": [1],
                        "deemphasis": {"floor": 2}})")
                .find("floor"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"template": "t.nii", "labels": ["a/l.nii", "b/l.nii"], "regions": [1]})")
                .find("two atlas label files have the key 'l'"),
            std::string::npos);
}

// A synthetic atlas on the volume's own grid: the template is the volume itself, so the
// registration has nothing to do and the labels land where they were drawn.
struct SyntheticAtlas {
  fs::path dir, scene;
  Volume volume;
};

SyntheticAtlas writeSyntheticAtlas(const std::string& name, const std::string& extra = "") {
  SyntheticAtlas a;
  a.dir = scratch(name);
  PhantomOptions o;
  o.dims = {24, 24, 24};
  o.spacing = {4.0, 4.0, 4.0};
  a.volume = makePhantom("torso", o);
  writeVolume(a.volume, a.dir / "t.nii.gz");
  Volume labels(o.dims, VoxelType::U8);
  for (int k = 4; k < 10; ++k)
    for (int j = 6; j < 12; ++j)
      for (int i = 12; i < 20; ++i) labels.setStored(i, j, k, 3.0);
  labels.voxelToWorld = a.volume.voxelToWorld;
  writeVolume(labels, a.dir / "lh.nii.gz");
  writeText(a.dir / "names.json", R"({"labels": ["", "x", "y", "Box"]})");
  a.scene = a.dir / "scene.json";
  writeText(a.scene, R"({"version": 1, "volumes": [{"phantom": "torso", "dims": [24, 24, 24],
    "spacing": [4, 4, 4], "transfer_function": "ct-soft-tissue",
    "atlas": {"template": "t.nii.gz", "labels": "lh.nii.gz", "names": "names.json",
              "regions": ["box"], "registration": {"method": "demons", "levels": 1,
              "iterations": 2)" +
                         extra + R"(}, "deemphasis": {"margin_mm": 16, "floor": 0.1}}}],
    "render": {"size": [48, 48]}})");
  return a;
}

TEST(AtlasRoiStage, CarriesLabelsOverAndCachesTheRegistration) {
  const SyntheticAtlas a = writeSyntheticAtlas("stage", R"(, "affine": false)");
  test::ScopedEnv cache("EASEL_CACHE_DIR", (a.dir / "cache").string());
  const Scene scene = sceneForInput(a.scene.string());
  const Frame first = prepareFrame(scene);
  ASSERT_TRUE(first.job.roiDeEmphasis());
  EXPECT_FALSE(first.atlasReport.cacheHit);
  EXPECT_EQ(first.atlasReport.cacheMiss, "missing");
  EXPECT_EQ(first.atlasReport.cacheWriteError, "");
  EXPECT_EQ(first.atlasReport.regionVoxels, 6u * 6u * 8u);
  const ScalarGrid& d = *first.job.roi.distance;
  EXPECT_LT(d.at(15, 8, 6), 0.0f);                  // inside the box
  EXPECT_NEAR(d.at(15, 8, 12), 4.0f * 3.0f, 1e-4);  // three voxels above its top (k = 9)
  const Frame second = prepareFrame(scene);
  EXPECT_TRUE(second.atlasReport.cacheHit);
  EXPECT_EQ(second.job.roi.distance->v, d.v);
  // The render: context outside the margin keeps a tenth of its opacity.
  RenderJob plain = first.job;
  plain.roi = RoiJob();
  const Image roi = renderReference(first.job), all = renderReference(plain);
  EXPECT_GT(compareImages(roi, all).maxError, 0.1);
}

TEST(AtlasRoiStage, RefusesBadAtlases) {
  const SyntheticAtlas a = writeSyntheticAtlas("bad", R"(, "affine": false)");
  test::ScopedEnv cache("EASEL_CACHE_DIR", (a.dir / "cache").string());
  Scene scene = sceneForInput(a.scene.string());
  AtlasRoiSettings& s = scene.volumes[0].atlas;
  const std::string where = scene.volumes[0].where;
  s.regions = {"Boxx"};
  EXPECT_EQ(errorMessageOf([&] { prepareFrame(scene); }),
            where +
                ": the atlas has no region named 'Boxx' (did you mean 'Box'?); label files "
                "are qualified by lh:");
  s.regions = {"2"};
  EXPECT_EQ(errorMessageOf([&] { prepareFrame(scene); }),
            where +
                ": the regions '2' cover no voxel of the volume once the atlas is registered "
                "to it");
  Volume small({5, 5, 5}, VoxelType::U8);
  writeVolume(small, a.dir / "small.nii.gz");
  s.regions = {"3"};
  s.labels = {{(a.dir / "small.nii.gz").string(), "small"}};
  EXPECT_NE(errorMessageOf([&] {
              prepareFrame(scene);
            }).find("are 5x5x5, the template " + (a.dir / "t.nii.gz").string() + " 24x24x24"),
            std::string::npos);
  s.labels = {{(a.dir / "absent.nii.gz").string(), "absent"}};
  EXPECT_NE(errorMessageOf([&] {
              prepareFrame(scene);
            }).find(where + ": the atlas labels cannot be read: "),
            std::string::npos);
  scene.render.classification = Classification::PreIntegrated;
  s.labels = {{(a.dir / "lh.nii.gz").string(), "lh"}};
  EXPECT_NE(errorMessageOf([&] { prepareFrame(scene); }).find("pre-integrated"), std::string::npos);
}

}  // namespace
}  // namespace easel
