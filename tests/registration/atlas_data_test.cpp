// Registration on the Julich-Brain atlas (shared data, docs/atlas-roi.md):
//  - known deformation: the ICBM 2009 template and its left-hemisphere labels warped by a
//    smooth synthetic field, registered back by Demons and Morphons, with and without a
//    non-linear remapping of the moving image's intensities (as between scanners): Dice per
//    label and the end-point error of the recovered transform;
//  - real: the template registered to a clinical MR (with skull, another scanner) and the Dice
//    of the warped brain (template > 0) against that set's brain mask: reported, not gated.
// Both run at 2 mm (the template halved) to keep CI short; scripts/bench.sh has the 1 mm grid.
// The tables go to <test-output>/atlas-dice.csv and the test log.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <map>

#include "classify/registration/registration.h"
#include "classify/registration/registration_grid.h"
#include "data/io/load_volume.h"
#include "renderer/frame_setup.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/support/data_root.h"
#include "tests/support/scoped_env.h"

namespace easel {
namespace {

struct Dice {
  double mean = 0.0;  // over labels with at least kMinVoxels voxels in the truth
  int labels = 0;
  std::map<int, double> perLabel;
};

constexpr std::size_t kMinVoxels = 50;
// The remapping v -> 255 (v / 255)^kGamma.
constexpr float kGamma = 0.5f;

Dice diceOf(const ScalarGrid& truth, const ScalarGrid& result) {
  std::map<int, std::size_t> a, b, both;
  for (std::size_t i = 0; i < truth.v.size(); ++i) {
    const int t = int(truth.v[i]), r = int(result.v[i]);
    if (t) ++a[t];
    if (r) ++b[r];
    if (t && t == r) ++both[t];
  }
  Dice d;
  for (const auto& [label, n] : a) {
    if (n < kMinVoxels) continue;
    const double dice = 2.0 * double(both[label]) / double(n + b[label]);
    d.perLabel[label] = dice;
    d.mean += dice;
    ++d.labels;
  }
  if (d.labels) d.mean /= d.labels;
  return d;
}

// Nearest-voxel halving of a label volume onto downsampleHalf's lattice.
ScalarGrid halveLabels(const ScalarGrid& labels, const ScalarGrid& coarseImage) {
  return resampleLabels(labels, SpatialTransform(), coarseImage.dims, coarseImage.voxelToWorld);
}

// A smooth field of Gaussian bumps (sigma 20 mm, up to 7 mm displacement) over the brain.
DisplacementField syntheticField(const ScalarGrid& g) {
  DisplacementField f = zeroField(g.dims, g.voxelToWorld);
  const glm::dvec3 c(g.voxelToWorld *
                     glm::dvec4(glm::dvec3(g.dims[0], g.dims[1], g.dims[2]) * 0.5, 1.0));
  const struct {
    glm::dvec3 at, push;
  } bumps[] = {{{25, 10, 15}, {5, -3, 2}},  {{-25, -20, 5}, {-4, 4, -3}},
               {{0, 30, -15}, {2, 3, 5}},   {{10, -35, 25}, {-3, -5, 4}},
               {{-30, 25, 30}, {4, 2, -4}}, {{30, -10, -25}, {-4, 3, 3}},
               {{0, 0, 0}, {3, -3, -3}}};
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const glm::dvec3 p = glm::dvec3(g.voxelToWorld * glm::dvec4(i, j, k, 1)) - c;
        glm::dvec3 u(0.0);
        for (const auto& b : bumps) {
          const double r2 = glm::dot(p - b.at, p - b.at);
          u += b.push * std::exp(-r2 / (2.0 * 20.0 * 20.0));
        }
        f.u[f.index(i, j, k)] = glm::vec3(u);
      }
  return f;
}

struct Case {
  ScalarGrid templ, labels;       // moving
  ScalarGrid fixed, fixedLabels;  // the warped truth
  SpatialTransform truth;
};

const Case& knownDeformation() {
  static const Case c = [] {
    const auto root = test::dataRoot() / "atlas-julich-icbm2009";
    Case k;
    const ScalarGrid fullTemplate = physicalValues(loadVolume(root / "ICBM2009asym.nii.gz"));
    k.templ = downsampleHalf(fullTemplate);
    k.labels =
        halveLabels(physicalValues(loadVolume(root / "JulichBrainAtlas31_LH.nii.gz")), k.templ);
    k.truth.field = syntheticField(k.templ);
    k.fixed = resample(k.templ, k.truth, k.templ.dims, k.templ.voxelToWorld, 0.0f);
    k.fixedLabels = resampleLabels(k.labels, k.truth, k.templ.dims, k.templ.voxelToWorld);
    return k;
  }();
  return c;
}

struct Outcome {
  Dice dice;
  double endPointMm = 0.0;  // mean |T(p) - truth(p)| over the warped brain
  double seconds = 0.0;
};

Outcome registerBack(RegistrationMethod method, bool remap) {
  const Case& c = knownDeformation();
  ScalarGrid moving = c.templ;
  // A monotone, strongly non-linear change of contrast (grey matter brighter relative to white,
  // as between sequences): the images' min/max normalisation cannot undo it.
  if (remap)
    for (float& v : moving.v) v = 255.0f * std::pow(std::max(v, 0.0f) / 255.0f, kGamma);
  RegistrationOptions o;
  o.method = method;
  o.affine = false;  // the synthetic field is purely deformable
  const auto t0 = std::chrono::steady_clock::now();
  const SpatialTransform t = registerImages(c.fixed, moving, o, {});
  Outcome out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.dice = diceOf(c.fixedLabels, resampleLabels(c.labels, t, c.templ.dims, c.templ.voxelToWorld));
  std::size_t n = 0;
  for (int k = 0; k < c.templ.dims[2]; ++k)
    for (int j = 0; j < c.templ.dims[1]; ++j)
      for (int i = 0; i < c.templ.dims[0]; ++i) {
        if (!(c.fixed.at(i, j, k) > 10.0f)) continue;
        const glm::dvec3 p(c.templ.voxelToWorld * glm::dvec4(i, j, k, 1));
        out.endPointMm += glm::length(t.map(p) - c.truth.map(p));
        ++n;
      }
  out.endPointMm /= double(n);
  return out;
}

void report(const std::string& what, const Outcome& o) {
  std::printf("[atlas] %-22s mean Dice %.3f over %d labels, end-point error %.2f mm, %.1f s\n",
              what.c_str(), o.dice.mean, o.dice.labels, o.endPointMm, o.seconds);
  ::testing::Test::RecordProperty(what + "_dice", std::to_string(o.dice.mean));
  ::testing::Test::RecordProperty(what + "_epe_mm", std::to_string(o.endPointMm));
}

TEST(AtlasRegistration, KnownDeformationDemonsAndMorphons) {
  EASEL_REQUIRE_DATA(root, "atlas-julich-icbm2009");
  const Case& c = knownDeformation();
  Outcome before;
  before.dice = diceOf(c.fixedLabels, c.labels);
  {
    // The identity's end-point error is the synthetic field's own size.
    double sum = 0.0;
    std::size_t n = 0;
    for (int k = 0; k < c.templ.dims[2]; ++k)
      for (int j = 0; j < c.templ.dims[1]; ++j)
        for (int i = 0; i < c.templ.dims[0]; ++i)
          if (c.fixed.at(i, j, k) > 10.0f) {
            sum += glm::length(glm::dvec3(c.truth.field.u[c.truth.field.index(i, j, k)]));
            ++n;
          }
    before.endPointMm = sum / double(n);
  }
  report("unregistered", before);
  const Outcome demons = registerBack(RegistrationMethod::Demons, false);
  const Outcome morphons = registerBack(RegistrationMethod::Morphons, false);
  const Outcome demonsRemap = registerBack(RegistrationMethod::Demons, true);
  const Outcome morphonsRemap = registerBack(RegistrationMethod::Morphons, true);
  report("demons", demons);
  report("morphons", morphons);
  report("demons-remapped", demonsRemap);
  report("morphons-remapped", morphonsRemap);

  std::ofstream csv(test::outputDir() / "atlas-dice.csv");
  csv << "label,unregistered,demons,morphons,demons_remapped,morphons_remapped\n";
  for (const auto& [label, d] : before.dice.perLabel)
    csv << label << "," << d << "," << demons.dice.perLabel.at(label) << ","
        << morphons.dice.perLabel.at(label) << "," << demonsRemap.dice.perLabel.at(label) << ","
        << morphonsRemap.dice.perLabel.at(label) << "\n";
  csv << "mean," << before.dice.mean << "," << demons.dice.mean << "," << morphons.dice.mean << ","
      << demonsRemap.dice.mean << "," << morphonsRemap.dice.mean << "\n";
  csv << "end_point_mm," << before.endPointMm << "," << demons.endPointMm << ","
      << morphons.endPointMm << "," << demonsRemap.endPointMm << "," << morphonsRemap.endPointMm
      << "\n";

  // Both recover most of the field on equal intensities.
  EXPECT_LT(demons.endPointMm, 0.6 * before.endPointMm);
  EXPECT_LT(morphons.endPointMm, 0.6 * before.endPointMm);
  EXPECT_GT(demons.dice.mean, before.dice.mean + 0.05);
  EXPECT_GT(morphons.dice.mean, before.dice.mean + 0.05);
  // Under the remapping Morphons still improves on the unregistered labels (local phase moves
  // little under a monotone change of contrast; measured 0.81 against 0.74)...
  EXPECT_GT(morphonsRemap.dice.mean, before.dice.mean + 0.03);
  EXPECT_LT(morphonsRemap.endPointMm, 0.85 * before.endPointMm);
  // ...while Demons, matching intensities that no longer correspond, makes them worse than
  // doing nothing (measured 0.59).
  EXPECT_LT(demonsRemap.dice.mean, before.dice.mean);
  EXPECT_GT(morphonsRemap.dice.mean, demonsRemap.dice.mean + 0.15);
}

// The template has no skull (and the region labels cover only part of it): its brain is
// template > 0, compared with the set's brain mask on the MR's grid.
TEST(AtlasRegistration, TemplateToClinicalMrBrainMask) {
  EASEL_REQUIRE_DATA(atlas, "atlas-julich-icbm2009/ICBM2009asym.nii.gz");
  EASEL_REQUIRE_DATA(mr, "mr-brain-masks-seg3d/MR.nii.gz");
  EASEL_REQUIRE_DATA(mask, "mr-brain-masks-seg3d/Brain.nrrd");
  const ScalarGrid fixed = downsampleHalf(physicalValues(loadVolume(mr)));
  const ScalarGrid moving = downsampleHalf(physicalValues(loadVolume(atlas)));
  const ScalarGrid brain = halveLabels(physicalValues(loadVolume(mask)), fixed);
  ScalarGrid templateBrain = moving;
  for (float& v : templateBrain.v) v = v > 0.0f ? 1.0f : 0.0f;
  for (RegistrationMethod method : {RegistrationMethod::Demons, RegistrationMethod::Morphons}) {
    for (bool deformable : {false, true}) {
      RegistrationOptions o;
      o.method = method;
      o.deformable = deformable;
      if (!deformable && method == RegistrationMethod::Demons) continue;  // the same affine
      const auto t0 = std::chrono::steady_clock::now();
      const SpatialTransform t = registerImages(fixed, moving, o, {});
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const ScalarGrid warped = resampleLabels(templateBrain, t, fixed.dims, fixed.voxelToWorld);
      std::size_t a = 0, b = 0, both = 0;
      for (std::size_t i = 0; i < warped.v.size(); ++i) {
        const bool x = warped.v[i] > 0.0f, y = brain.v[i] > 0.0f;
        a += x;
        b += y;
        both += x && y;
      }
      const double dice = 2.0 * double(both) / double(a + b);
      const std::string what =
          deformable ? std::string(registrationMethodName(method)) : std::string("affine");
      std::printf("[atlas] real MR, %-9s brain Dice %.3f (%zu / %zu voxels), %.1f s\n",
                  what.c_str(), dice, a, b, s);
      ::testing::Test::RecordProperty("mr_" + what + "_dice", std::to_string(dice));
      EXPECT_TRUE(std::isfinite(dice));  // reported, not gated
    }
  }
}

// The demo scene end to end: the atlas registered to the MR on load, the primary visual cortex
// of both hemispheres as the region. V1 lies at the occipital pole: the region must sit in the
// back of the head (LPS +y), above the bottom of the brain, and de-emphasis must change the
// picture.
TEST(AtlasRegistration, SceneFindsTheVisualCortexAtTheBackOfTheHead) {
  EASEL_REQUIRE_DATA(atlas, "atlas-julich-icbm2009/ICBM2009asym.nii.gz");
  EASEL_REQUIRE_DATA(mr, "mr-brain-masks-seg3d/MR.nii.gz");
  const auto cache = test::outputDir() / "atlas-scene-cache";
  std::filesystem::remove_all(cache);
  test::ScopedEnv env("EASEL_CACHE_DIR", cache.string());
  Scene scene = sceneForInput((test::sourceRoot() / "scenes" / "mr-brain-atlas-roi.json").string());
  // The scene's files are relative to the checkout; the data may live elsewhere.
  AtlasRoiSettings& a = scene.volumes[0].atlas;
  scene.volumes[0].file = mr.string();
  a.templateFile = atlas.string();
  a.labels[0].file =
      (test::dataRoot() / "atlas-julich-icbm2009/JulichBrainAtlas31_LH.nii.gz").string();
  a.labels[1].file =
      (test::dataRoot() / "atlas-julich-icbm2009/JulichBrainAtlas31_RH.nii.gz").string();
  a.names = (test::dataRoot() / "atlas-julich-icbm2009/Julich.json").string();
  scene.render.width = scene.render.height = 48;
  const Frame frame = prepareFrame(scene);
  ASSERT_TRUE(frame.job.roiDeEmphasis());
  const AtlasRoiReport& r = frame.atlasReport;
  std::printf(
      "[atlas] scene: V1 covers %zu voxels; registered in %.1f s (affine %.1f s, "
      "deformable %.1f s)\n",
      r.regionVoxels, r.seconds, r.registration.affineSeconds, r.registration.deformableSeconds);
  EXPECT_GT(r.regionVoxels, 5000u);  // V1 is ~10 cm^3 per hemisphere: 12,000 voxels of 0.8 mm^3
  const ScalarGrid& d = *frame.job.roi.distance;
  glm::dvec3 centroid(0.0);
  std::size_t n = 0;
  for (int k = 0; k < d.dims[2]; ++k)
    for (int j = 0; j < d.dims[1]; ++j)
      for (int i = 0; i < d.dims[0]; ++i)
        if (d.at(i, j, k) < 0.0f) {
          centroid += glm::dvec3(d.voxelToWorld * glm::dvec4(i, j, k, 1.0));
          ++n;
        }
  centroid /= double(n);
  const Bounds head = frame.volume->worldBounds();
  const glm::dvec3 rel = (centroid - head.min) / head.extent();
  std::printf("[atlas] scene: V1 centroid at (%.2f, %.2f, %.2f) of the head's box (LPS)\n", rel.x,
              rel.y, rel.z);
  EXPECT_GT(rel.y, 0.65);         // posterior
  EXPECT_NEAR(rel.x, 0.5, 0.15);  // both hemispheres: about the midline
  RenderJob plain = frame.job;
  plain.roi = RoiJob();
  EXPECT_GT(compareImages(renderReference(frame.job), renderReference(plain)).maxError, 0.05);
}

}  // namespace
}  // namespace easel
