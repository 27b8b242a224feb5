// Iodine against bone between the voxels of the dual-energy phantom: which material a sample
// draws, with standard (trilinear) and boundary-aware reconstruction, against the phantom's
// analytic truth at the sample's position. Both read the same per-feature visual tables
// (classify/boundary_features.h), so only the reconstruction differs. The figures are printed
// and recorded; docs/dual-energy.md quotes them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "classify/boundary_aware.h"
#include "data/error.h"
#include "data/phantom/dual_energy_phantom.h"
#include "renderer/reference/reconstruct.h"
#include "tests/support/data_root.h"
#include "tf/labels.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

struct Tally {
  int samples = 0, errors = 0;
  double rate() const { return samples ? double(errors) / samples : 0.0; }
};

struct Figures {
  Tally standard, boundaryAware;          // every sample whose truth is iodine or bone
  Tally standardEdge, boundaryAwareEdge;  // those within 1.5 mm of an insert's surface
};

// The label drawn most opaquely among the features' visuals, "" when none draws.
std::string strongest(const BoundaryFeatures& f, const std::vector<double>& alphas) {
  int best = -1;
  for (int i = 0; i < f.count(); ++i)
    if (alphas[std::size_t(i)] > 0.0 &&
        (best < 0 || alphas[std::size_t(i)] > alphas[std::size_t(best)]))
      best = i;
  return best < 0 ? "" : f.labels[std::size_t(best)];
}

Figures measure(const DualEnergyPhantom& phantom, const Volume& volume,
                const TransferFunction& tf) {
  const auto data = computeBoundaryAware(volume, tf, 256, "dect-iodine-bone-2d.json", 1);
  const BoundaryFeatures& features = data->features;
  const BoundaryAwareReference ba(volume, *data, BoundaryAwareSettings{});
  const glm::dmat4 toWorld = volume.voxelToWorld;
  Figures out;
  std::vector<FeatureContribution> contributions;
  const auto& d = volume.dims();
  for (int j = 0; j + 1 < d[1]; ++j)
    for (int i = 0; i + 1 < d[0]; ++i) {
      // Cell centres: as far from the voxels as a sample gets.
      const glm::dvec3 p(i + 0.5, j + 0.5, 1.5);
      const glm::dvec3 w(toWorld * glm::dvec4(p, 1.0));
      const Material truth = phantom.material(w);
      if (truth != Material::Iodine && truth != Material::Bone) continue;
      const std::string want = truth == Material::Iodine ? "contrast" : "bone";
      double edge = 1e9;
      for (const DualEnergyInsert& insert : phantom.inserts())
        edge = std::min(
            edge, std::abs(glm::length(glm::dvec2(w) - insert.centre) - phantom.insertRadius()));
      const bool nearEdge = edge < 1.5;

      const double a = sampleTrilinear(volume, p, 0), b = sampleTrilinear(volume, p, 1);
      std::vector<double> alphas(std::size_t(features.count()));
      for (int f = 0; f < features.count(); ++f)
        alphas[std::size_t(f)] = features.visualAt(f, a, b).a;
      const bool standardWrong = strongest(features, alphas) != want;

      if (!ba.sample(p, &contributions)) throw Error("the phantom has no non-finite voxel");
      std::fill(alphas.begin(), alphas.end(), 0.0);
      for (const FeatureContribution& c : contributions) alphas[std::size_t(c.feature)] = c.alpha;
      const bool boundaryWrong = strongest(features, alphas) != want;

      for (auto [tally, wrong] : {std::pair{&out.standard, standardWrong},
                                  std::pair{&out.boundaryAware, boundaryWrong}}) {
        ++tally->samples;
        tally->errors += wrong;
      }
      if (nearEdge)
        for (auto [tally, wrong] : {std::pair{&out.standardEdge, standardWrong},
                                    std::pair{&out.boundaryAwareEdge, boundaryWrong}}) {
          ++tally->samples;
          tally->errors += wrong;
        }
    }
  return out;
}

TEST(DectReconstruction, IodineAgainstBoneBetweenVoxelsWithBothReconstructions) {
  PhantomOptions o;
  o.dims = {96, 96, 4};
  o.seed = 3;
  o.noiseHU = 10;
  const DualEnergyPhantom phantom(o);
  const Volume volume = phantom.sampleDualEnergy();
  const TransferFunction tf =
      loadTransferFunction(test::sourceRoot() / "scenes/tf/dect-iodine-bone-2d.json");
  const Figures f = measure(phantom, volume, tf);
  std::printf(
      "iodine vs bone at %d cell centres (%d within 1.5 mm of an insert's surface):\n"
      "  standard:       %.2f%% wrong (edge %.2f%%)\n"
      "  boundary-aware: %.2f%% wrong (edge %.2f%%)\n",
      f.standard.samples, f.standardEdge.samples, 100 * f.standard.rate(),
      100 * f.standardEdge.rate(), 100 * f.boundaryAware.rate(), 100 * f.boundaryAwareEdge.rate());
  RecordProperty("standard_error", std::to_string(f.standard.rate()));
  RecordProperty("boundary_aware_error", std::to_string(f.boundaryAware.rate()));
  RecordProperty("standard_edge_error", std::to_string(f.standardEdge.rate()));
  RecordProperty("boundary_aware_edge_error", std::to_string(f.boundaryAwareEdge.rate()));
  ASSERT_GT(f.standard.samples, 1000);
  ASSERT_GT(f.standardEdge.samples, 300);
  // Away from the edges both reconstructions read pure material: the 2D function's own error.
  const int interior = f.standard.samples - f.standardEdge.samples;
  const int stdInterior = f.standard.errors - f.standardEdge.errors;
  const int baInterior = f.boundaryAware.errors - f.boundaryAwareEdge.errors;
  EXPECT_LT(double(stdInterior) / interior, 0.02);
  EXPECT_LT(double(baInterior) / interior, 0.02);
  // At the edges trilinear mixes an insert with the soft tissue around it into values the
  // function gives no label (or the other one); boundary-aware reconstruction keeps each
  // insert's signal to its own voxels. Measured 32.9% against 25.5% (seed 3).
  EXPECT_LT(f.boundaryAwareEdge.rate(), f.standardEdge.rate() - 0.03);
}

}  // namespace
}  // namespace easel
