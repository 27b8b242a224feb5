// The evaluation on the sinus phantom (data/phantom/sinus_phantom.h): an air core
// against a bone shell, inside soft tissue, blurred by a Gaussian PSF. Four reconstructions of
// the same soft-tissue widget are compared:
//  (a) false soft-tissue opacity in the air-bone band, integrated per unit boundary area;
//  (b) the classified samples inside solid material against post-classified trilinear;
//  (c) rendered images against the render of the noise-free labelled phantom.
// All CPU reference (no GL); the GPU is held to the reference in boundary_gpu_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "data/phantom/sinus_phantom.h"
#include "renderer/reference/feature_opacity.h"
#include "renderer/reference/reference_raycaster.h"
#include "renderer/reference/truth_render.h"
#include "tests/classify/boundary_test_util.h"

namespace easel {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::jobFor;
using test::kMethods;

// World points on a regular grid of `spacing` mm with lo <= |p| <= hi.
std::vector<glm::dvec3> shellPoints(double lo, double hi, double spacing) {
  std::vector<glm::dvec3> points;
  const int n = int(std::ceil(hi / spacing));
  for (int k = -n; k <= n; ++k)
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i) {
        // Offset by a quarter step: no point on a voxel centre or face of the phantom's grid.
        const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.25) * spacing;
        const double r = glm::length(p);
        if (r >= lo && r <= hi) points.push_back(p);
      }
  return points;
}

struct BandFigures {
  double falseShell[4];    // soft tissue in the air-bone band, per mm^2 of boundary
  double trueBoundary[4];  // soft tissue in the soft-bone band
};

BandFigures bandFigures(const SinusPhantom& truth, const Volume& v, double halfWidth) {
  const TransferFunction tf = test::softTissueShellTf();
  constexpr double kSpacing = 0.5;
  const auto airBone = shellPoints(truth.r1() - halfWidth, truth.r1() + halfWidth, kSpacing);
  const auto softBone = shellPoints(truth.r2() - halfWidth, truth.r2() + halfWidth, kSpacing);
  BandFigures f{};
  for (int m = 0; m < 4; ++m) {
    const RenderJob job = jobFor(v, tf, kMethods[m]);
    const double cell = kSpacing * kSpacing * kSpacing;
    f.falseShell[m] = integratedOpacity(job, "soft-tissue", airBone, cell,
                                        4.0 * kPi * truth.r1() * truth.r1(), 2);
    f.trueBoundary[m] = integratedOpacity(job, "soft-tissue", softBone, cell,
                                          4.0 * kPi * truth.r2() * truth.r2(), 2);
  }
  return f;
}

PhantomOptions sinusOptions(double psf, double noise = 0.0, int n = 64) {
  PhantomOptions o;
  o.dims = {n, n, n};
  o.psfSigma = psf;
  o.noiseHU = noise;
  return o;
}

TEST(BoundaryPhantom, RemovesTheFalseShellAndKeepsTheTrueBoundary) {
  for (double psf : {0.5, 1.0, 1.5}) {
    const SinusPhantom truth(sinusOptions(psf));
    const Volume v = truth.sample();
    const BandFigures f = bandFigures(truth, v, 3.0 * psf + 1.0);
    std::printf("[psf %.1f mm] false soft-tissue opacity in the air-bone band (per mm^2):\n", psf);
    for (int m = 0; m < 4; ++m)
      std::printf("  %-15s %.4f  (soft-bone band: %.4f)\n", kMethods[m].name, f.falseShell[m],
                  f.trueBoundary[m]);
    const double reduction = 1.0 - f.falseShell[3] / f.falseShell[0];
    std::printf("  boundary-aware removes %.1f%% of it\n", 100.0 * reduction);
    // The wider footprint removes it too (the speed/accuracy table, docs/benchmarks.md).
    RenderJob wide = jobFor(v, test::softTissueShellTf(), kMethods[3]);
    wide.settings.boundaryAware.footprint = 4;
    const double wideShell = integratedOpacity(
        wide, "soft-tissue",
        shellPoints(truth.r1() - 3.0 * psf - 1.0, truth.r1() + 3.0 * psf + 1.0, 0.5), 0.125,
        4.0 * kPi * truth.r1() * truth.r1(), 2);
    EXPECT_LE(wideShell, 0.1 * f.falseShell[0]) << "psf " << psf;
    EXPECT_GE(reduction, 0.9) << "psf " << psf;
    // The real soft-tissue boundary keeps at least 90% of what trilinear shows there.
    EXPECT_GE(f.trueBoundary[3], 0.9 * f.trueBoundary[0]) << "psf " << psf;
  }
}

TEST(BoundaryPhantom, NoiseDoesNotBringTheShellBack) {
  const SinusPhantom truth(sinusOptions(1.0, 20.0));
  const Volume v = truth.sample();
  const BandFigures f = bandFigures(truth, v, 4.0);
  const double reduction = 1.0 - f.falseShell[3] / f.falseShell[0];
  std::printf("[psf 1 mm, noise 20 HU] post-trilinear %.4f, boundary-aware %.4f: %.1f%% removed\n",
              f.falseShell[0], f.falseShell[3], 100.0 * reduction);
  EXPECT_GE(reduction, 0.9);
}

// Inside solid material (every kernel voxel of one material) boundary-aware is trilinear
// post-classification: the same colour and corrected opacity to 1/255.
TEST(BoundaryPhantom, InsideSolidMaterialItMatchesPostClassification) {
  const SinusPhantom truth(sinusOptions(1.0, 0.0, 96));
  const Volume v = truth.sample();
  const TransferFunction tf = test::softTissueShellTf();
  const RenderJob standard = jobFor(v, tf, kMethods[0]);
  const RenderJob aware = jobFor(v, tf, kMethods[3]);
  const glm::dmat4 toIndex = glm::inverse(v.voxelToWorld);
  std::vector<glm::dvec3> points;
  // 3 sigma (the blur is then under 1.5 HU, inside the widgets' plateaus) + the 2-voxel
  // footprint away from every boundary: soft tissue and bone interiors.
  const double margin = 3.0 + 2.0;
  for (const auto& [lo, hi] : {std::pair(truth.r2() + margin, truth.r3() - margin),
                               std::pair(truth.r1() + margin, truth.r2() - margin)})
    for (const glm::dvec3& w : shellPoints(lo, hi, 0.8))
      points.push_back(glm::dvec3(toIndex * glm::dvec4(w, 1.0)));
  ASSERT_GT(points.size(), 1000u);
  const auto a = referenceSamples(standard, points), b = referenceSamples(aware, points);
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double aa = a[i].a, ab = b[i].a;
    worst = std::max(worst, std::abs(aa - ab));
    if (aa > 0.0 || ab > 0.0)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[i][c] - b[i][c]));
  }
  std::printf("interior: %zu samples, largest difference %.2e (1/255 = %.2e)\n", points.size(),
              worst, 1.0 / 255.0);
  EXPECT_LE(worst, 1.0 / 255.0);
}

TEST(BoundaryPhantom, RendersCloserToTheLabelledPhantom) {
  const SinusPhantom truth(sinusOptions(1.0));
  const Volume v = truth.sample();
  const TransferFunction tf = test::softTissueShellTf();
  const auto trueValue = [&](const glm::dvec3& p) {
    return SinusPhantom::nominalHU(truth.material(p));
  };
  double rmse[4];
  for (int m = 0; m < 4; ++m) {
    const RenderJob job = jobFor(v, tf, kMethods[m], 96);
    const Image truthImage = renderTruth(job, trueValue, 2);
    rmse[m] = compareImages(renderReference(job, nullptr, 2), truthImage).rmse;
    std::printf("image RMSE against the labelled phantom, %-15s %.4f\n", kMethods[m].name, rmse[m]);
  }
  // Pre-classification comes closer still (0.044 against 0.049 here): the picture is dominated
  // by the outer soft-tissue surface, whose blurred falloff it happens to average best, while it
  // paints the false shell like the others (the band figure above).
  EXPECT_LT(rmse[3], rmse[0]);
  EXPECT_LT(rmse[3], rmse[2]);
}

}  // namespace
}  // namespace easel
