// What every phantom shares: geometry, sampling = analytic function at voxel centres, noise,
// determinism, option validation, the name dispatch.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "data/error.h"
#include "data/phantom/phantom.h"

namespace easel {
namespace {

PhantomOptions small(std::array<int, 3> dims = {24, 20, 16}, glm::dvec3 spacing = {1, 1, 1}) {
  PhantomOptions o;
  o.dims = dims;
  o.spacing = spacing;
  return o;
}

bool sameBytes(const Volume& a, const Volume& b) {
  return a.byteSize() == b.byteSize() && std::memcmp(a.data(), b.data(), a.byteSize()) == 0;
}

class EveryPhantom : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPhantom, VolumeIsI16HuCentredAtTheOriginWithTheGivenSpacing) {
  const PhantomOptions o = small({30, 20, 10}, {0.7, 1.3, 2.5});
  const Volume v = makePhantom(GetParam(), o);
  EXPECT_EQ(v.type(), VoxelType::I16);
  EXPECT_EQ(v.dims(), o.dims);
  EXPECT_EQ(v.rescaleSlope, 1.0);
  EXPECT_EQ(v.rescaleIntercept, 0.0);
  EXPECT_EQ(v.frameNote, "LPS");
  const glm::dvec3 s = v.spacing();
  EXPECT_NEAR(s.x, 0.7, 1e-12);
  EXPECT_NEAR(s.y, 1.3, 1e-12);
  EXPECT_NEAR(s.z, 2.5, 1e-12);
  const Bounds b = v.worldBounds();
  EXPECT_NEAR(glm::length(b.centre()), 0.0, 1e-9);
  EXPECT_NEAR(b.extent().x, 30 * 0.7, 1e-9);
  EXPECT_NEAR(b.extent().y, 20 * 1.3, 1e-9);
  EXPECT_NEAR(b.extent().z, 10 * 2.5, 1e-9);
  EXPECT_NE(v.source.find(GetParam()), std::string::npos) << v.source;
}

TEST_P(EveryPhantom, VoxelsAreTheAnalyticFunctionAtVoxelCentres) {
  const auto truth = makePhantomTruth(GetParam(), small({33, 27, 21}, {1.1, 0.9, 1.7}));
  const Volume v = truth->sample();
  const Volume labels = truth->sampleMaterials();
  EXPECT_EQ(labels.type(), VoxelType::U8);
  const auto d = v.dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const glm::dvec3 p = truth->voxelCentre(i, j, k);
        const glm::dvec3 q = glm::dvec3(v.voxelToWorld * glm::dvec4(i, j, k, 1.0));
        ASSERT_NEAR(glm::length(p - q), 0.0, 1e-9);
        ASSERT_EQ(v.value(i, j, k), std::round(truth->hu(p))) << i << "," << j << "," << k;
        ASSERT_EQ(labels.stored(i, j, k), double(truth->material(p)));
      }
}

TEST_P(EveryPhantom, SameSeedGivesIdenticalBytesWithNoise) {
  PhantomOptions o = small();
  o.seed = 42;
  o.noiseHU = 15.0;
  EXPECT_TRUE(sameBytes(makePhantom(GetParam(), o), makePhantom(GetParam(), o)));
}

TEST_P(EveryPhantom, NoiseIsGaussianWithTheRequestedDeviation) {
  PhantomOptions o = small({40, 40, 20});
  const auto clean = makePhantomTruth(GetParam(), o)->sample();
  o.noiseHU = 20.0;
  const auto noisy = makePhantomTruth(GetParam(), o)->sample();
  double sum = 0.0, sum2 = 0.0;
  const std::size_t n = clean.voxelCount();
  for (std::size_t i = 0; i < n; ++i) {
    const double e = double(noisy.as<std::int16_t>()[i]) - clean.as<std::int16_t>()[i];
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.5);
  // Rounding both to integers adds about 1/12 + 1/12 of variance: negligible at 20 HU.
  EXPECT_NEAR(std::sqrt(sum2 / n), 20.0, 0.5);
}

TEST_P(EveryPhantom, DifferentNoiseSeedsGiveDifferentNoise) {
  PhantomOptions o = small();
  o.noiseHU = 10.0;
  const Volume a = makePhantom(GetParam(), o);
  o.seed = 2;
  EXPECT_FALSE(sameBytes(a, makePhantom(GetParam(), o)));
}

TEST_P(EveryPhantom, SingleVoxelSamplesTheOrigin) {
  const auto truth = makePhantomTruth(GetParam(), small({1, 1, 1}, {2.0, 2.0, 2.0}));
  const Volume v = truth->sample();
  ASSERT_EQ(v.voxelCount(), 1u);
  EXPECT_EQ(v.value(0, 0, 0), std::round(truth->hu({0, 0, 0})));
  EXPECT_NEAR(glm::length(glm::dvec3(v.voxelToWorld[3])), 0.0, 1e-12);
}

TEST_P(EveryPhantom, TinyAndFlatGridsWork) {
  for (std::array<int, 3> dims : {std::array<int, 3>{2, 2, 2}, {1, 1, 7}, {9, 1, 1}, {5, 4, 1}}) {
    const auto truth = makePhantomTruth(GetParam(), small(dims));
    const Volume v = truth->sample();
    EXPECT_EQ(v.dims(), dims);
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i)
          ASSERT_EQ(v.value(i, j, k), std::round(truth->hu(truth->voxelCentre(i, j, k))));
  }
}

TEST_P(EveryPhantom, RejectsBadOptions) {
  auto expectError = [&](PhantomOptions o, const char* fragment) {
    try {
      makePhantom(GetParam(), o);
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  PhantomOptions o = small();
  o.dims = {0, 4, 4};
  expectError(o, "dims must be positive");
  o = small();
  o.dims = {4, -1, 4};
  expectError(o, "dims must be positive");
  o = small();
  o.spacing = {1.0, 0.0, 1.0};
  expectError(o, "spacing");
  o = small();
  o.spacing = {1.0, 1.0, std::nan("")};
  expectError(o, "spacing");
  o = small();
  o.noiseHU = -1.0;
  expectError(o, "noise");
  o = small();
  o.psfSigma = -0.5;
  expectError(o, "PSF");
}

INSTANTIATE_TEST_SUITE_P(Phantoms, EveryPhantom,
                         ::testing::Values("torso", "vessels", "partial-volume", "air-pockets",
                                           "sinus", "dual-energy"),
                         [](const auto& param) {
                           std::string n = param.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(PhantomDispatch, NamesAndFactoriesAgree) {
  const PhantomOptions o = small();
  EXPECT_TRUE(sameBytes(makePhantom("torso", o), makeTorsoPhantom(o)));
  EXPECT_TRUE(sameBytes(makePhantom("vessels", o), makeVesselPhantom(o)));
  EXPECT_TRUE(sameBytes(makePhantom("partial-volume", o), makePartialVolumePhantom(o)));
  EXPECT_TRUE(sameBytes(makePhantom("air-pockets", o), makeAirPocketPhantom(o)));
  EXPECT_TRUE(sameBytes(makePhantom("sinus", o), makeSinusPhantom(o)));
  EXPECT_TRUE(sameBytes(makePhantom("dual-energy", o), makeDualEnergyPhantom(o)));
  for (const auto& name : phantomNames()) EXPECT_EQ(makePhantomTruth(name, o)->name(), name);
}

TEST(PhantomDispatch, UnknownNameListsTheKnownOnes) {
  try {
    makePhantom("torsoo", small());
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'torsoo'"), std::string::npos) << m;
    for (const auto& name : phantomNames()) EXPECT_NE(m.find(name), std::string::npos) << m;
  }
}

TEST(PhantomMaterials, NamesAreDistinct) {
  EXPECT_STREQ(materialName(Material::Air), "air");
  EXPECT_STREQ(materialName(Material::Vessel), "vessel");
  EXPECT_STRNE(materialName(Material::Blood), materialName(Material::SoftTissue));
}

}  // namespace
}  // namespace easel
