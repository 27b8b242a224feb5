#include "data/phantom/torso_phantom.h"

#include <cmath>
#include <cstring>
#include <map>

#include <gtest/gtest.h>

namespace easel {
namespace {

using T = TorsoPhantom;

PhantomOptions grid(int n = 64, bool contrast = false) {
  PhantomOptions o;
  o.dims = {n, n, n};
  o.spacing = {2.0, 2.0, 2.0};
  o.contrast = contrast;
  return o;
}

// The HU a material may take in the torso (noise free).
std::pair<double, double> huRange(Material m, bool contrast) {
  switch (m) {
    case Material::Air: return {T::kAirHU, T::kAirHU};
    case Material::Fat: return {-120.0, -80.0};
    case Material::SoftTissue: return {20.0, 60.0};
    case Material::Lung: return {-900.0, -800.0};
    case Material::Blood: return contrast ? std::pair{250.0, 350.0} : std::pair{30.0, 60.0};
    case Material::Bone: return {700.0, 1200.0};
    case Material::Vessel:
    case Material::Iodine: break;
  }
  return {1.0, -1.0};  // no torso point may be a vessel or iodine
}

TEST(TorsoPhantom, EveryPointsHuFitsItsMaterial) {
  for (bool contrast : {false, true}) {
    const T torso(grid(64, contrast));
    const glm::dvec3 h = torso.halfExtent();
    std::map<Material, int> seen;
    const int n = 41;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const glm::dvec3 p = h * (glm::dvec3(i, j, k) / double(n - 1) * 2.0 - 1.0);
          const Material m = torso.material(p);
          const auto [lo, hi] = huRange(m, contrast);
          const double v = torso.hu(p);
          ASSERT_GE(v, lo) << materialName(m) << " at " << p.x << "," << p.y << "," << p.z;
          ASSERT_LE(v, hi) << materialName(m) << " at " << p.x << "," << p.y << "," << p.z;
          ++seen[m];
        }
    for (Material m : {Material::Air, Material::Fat, Material::SoftTissue, Material::Blood,
                       Material::Bone, Material::Lung})
      EXPECT_GT(seen[m], 0) << materialName(m) << " missing";
    EXPECT_EQ(seen[Material::Vessel], 0);
  }
}

TEST(TorsoPhantom, NamedStructuresHaveTheirKnownValues) {
  const T torso(grid());
  EXPECT_EQ(torso.material(torso.heartCentre()), Material::Blood);
  EXPECT_EQ(torso.hu(torso.heartCentre()), T::kBloodHU);
  EXPECT_EQ(torso.hu(torso.leftLungCentre()), T::kLungHU);
  EXPECT_EQ(torso.hu(torso.rightLungCentre()), T::kLungHU);
  EXPECT_EQ(torso.hu(torso.vertebraCentre()), T::kCancellousBoneHU);
  EXPECT_EQ(torso.material(torso.tracheaPoint()), Material::Air);
  const glm::dvec3 h = torso.halfExtent();
  EXPECT_EQ(torso.hu({0.95 * h.x, 0.95 * h.y, 0.0}), T::kAirHU);  // outside the body
  EXPECT_EQ(torso.hu({0.0, -0.585 * h.y, 0.0}), T::kFatHU);       // anterior fat layer
  EXPECT_EQ(torso.hu({0.0, -0.45 * h.y, 0.5 * h.z}), T::kSoftTissueHU);
  // A vertebral body has a cortical shell around its cancellous core.
  EXPECT_EQ(torso.hu(torso.vertebraCentre() + glm::dvec3(0.11 * h.x, 0, 0)), T::kCorticalBoneHU);
}

TEST(TorsoPhantom, AnatomyIsInLpsOrientation) {
  const T torso(grid());
  EXPECT_GT(torso.heartCentre().x, 0.0);     // patient's left
  EXPECT_LT(torso.heartCentre().y, 0.0);     // anterior
  EXPECT_GT(torso.vertebraCentre().y, 0.0);  // posterior
  EXPECT_GT(torso.leftLungCentre().x, 0.0);
  EXPECT_LT(torso.rightLungCentre().x, 0.0);
}

TEST(TorsoPhantom, AirwayIsAirInsideTheBody) {
  const T torso(grid());
  const glm::dvec3 p = torso.tracheaPoint();
  EXPECT_EQ(torso.hu(p), T::kAirHU);
  // Beside the trachea (5 radii away) is tissue, so the air there is the airway's, not outside.
  const double r = 0.06 * std::min(torso.halfExtent().x, torso.halfExtent().y);
  EXPECT_NE(torso.material(p + glm::dvec3(0, -5 * r, 0)), Material::Air);
  EXPECT_NE(torso.material(p + glm::dvec3(0, 5 * r, 0)), Material::Air);
}

TEST(TorsoPhantom, ContrastRaisesBloodOnly) {
  const T plain(grid(64, false)), enhanced(grid(64, true));
  EXPECT_EQ(enhanced.hu(enhanced.heartCentre()), T::kContrastBloodHU);
  const glm::dvec3 h = plain.halfExtent();
  const glm::dvec3 aorta(0.12 * h.x, 0.16 * h.y, 0.3 * h.z);
  EXPECT_EQ(plain.hu(aorta), T::kBloodHU);
  EXPECT_EQ(enhanced.hu(aorta), T::kContrastBloodHU);
  EXPECT_EQ(enhanced.hu(plain.leftLungCentre()), plain.hu(plain.leftLungCentre()));
}

TEST(TorsoPhantom, RibsLieBetweenLungsAndSkin) {
  const T torso(grid());
  const Volume labels = torso.sampleMaterials();
  const auto d = labels.dims();
  int lateralBone = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        if (labels.stored(i, j, k) == double(Material::Bone) &&
            std::abs(torso.voxelCentre(i, j, k).x) > 0.6 * torso.halfExtent().x)
          ++lateralBone;
  EXPECT_GT(lateralBone, 20);
}

TEST(TorsoPhantom, SeedOnlyDrivesNoise) {
  PhantomOptions a = grid(24), b = grid(24);
  b.seed = 99;
  const Volume va = T(a).sample(), vb = T(b).sample();
  EXPECT_EQ(std::memcmp(va.data(), vb.data(), va.byteSize()), 0);
}

TEST(TorsoPhantom, ShapeFollowsAnisotropicBox) {
  PhantomOptions o;
  o.dims = {50, 40, 12};
  o.spacing = {0.8, 1.0, 3.0};
  const T torso(o);
  const glm::dvec3 h = torso.halfExtent();
  EXPECT_DOUBLE_EQ(h.x, 20.0);
  EXPECT_DOUBLE_EQ(h.y, 20.0);
  EXPECT_DOUBLE_EQ(h.z, 18.0);
  EXPECT_EQ(torso.material(torso.heartCentre()), Material::Blood);
  EXPECT_EQ(torso.material({0.89 * h.x, 0.0, 0.0}), Material::Fat);
  EXPECT_EQ(torso.material({0.91 * h.x, 0.0, 0.0}), Material::Air);
}

}  // namespace
}  // namespace easel
