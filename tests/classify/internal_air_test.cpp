// The evaluation on the air-pocket phantom: with "air near blood", the share of air
// opacity that lies in the pockets inside the blood rises from its unconditioned value to at
// least 95%; larger blocks blur the condition's boundary. Measured in object space against the
// phantom's ground truth (classify/condition_measure.h).
#include <gtest/gtest.h>

#include <cmath>

#include "classify/condition_measure.h"
#include "classify/nmd_cache.h"
#include "data/phantom/air_pocket_phantom.h"
#include "tests/classify/conditions_test_util.h"
#include "tf/condition_program.h"

namespace easel {
namespace {

struct Shares {
  double inBlood, inTissue, outside;
};

Shares airShares(const AirPocketPhantom& truth, const Volume& v, const TransferFunction& tf) {
  const Volume kinds = truth.sampleAirKinds();
  NmdCache cache;
  const auto nmd = cache.update(v, tf, 2);
  const std::vector<double> s = subjectOpacityByRegion(v, tf, nmd.get(), "air", kinds, 4);
  const double all = s[1] + s[2] + s[3];
  return {s[std::size_t(AirKind::PocketInBlood)] / all,
          s[std::size_t(AirKind::PocketInTissue)] / all, s[std::size_t(AirKind::Outside)] / all};
}

TEST(InternalAir, AirNearBloodKeepsThePocketsInTheBlood) {
  PhantomOptions o;
  o.dims = {96, 96, 96};
  o.noiseHU = 20.0;  // noise moves voxels across the widgets' edges: the share must survive it
  const AirPocketPhantom truth(o);
  const Volume v = truth.sample();
  const Shares plain = airShares(truth, v, test::airTissueBloodTf());
  TransferFunction tf = test::withRules(test::airTissueBloodTf(), {"air near blood"});
  const Shares conditioned = airShares(truth, v, tf);
  tf.conditions.minOpacity = 0.1;  // context kept visible dilutes the share
  const Shares context = airShares(truth, v, tf);
  std::printf(
      "air opacity in blood pockets: plain %.4f, conditioned %.4f (min_opacity 0), "
      "%.4f (min_opacity 0.1); in tissue pockets %.4f -> %.4f; outside %.4f -> %.4f\n",
      plain.inBlood, conditioned.inBlood, context.inBlood, plain.inTissue, conditioned.inTissue,
      plain.outside, conditioned.outside);
  ::testing::Test::RecordProperty("plain_share", std::to_string(plain.inBlood));
  ::testing::Test::RecordProperty("conditioned_share", std::to_string(conditioned.inBlood));
  EXPECT_LT(plain.inBlood, 0.1);  // the phantom is built so that outer air dominates
  EXPECT_GE(conditioned.inBlood, 0.95);
  EXPECT_GT(context.inBlood, plain.inBlood);
  EXPECT_LT(conditioned.inTissue, 0.01);  // internal air that is not near blood goes too
}

struct Boundary {
  double reach;  // mm beyond the blood surface where the factor falls below 0.5
  double width;  // mm over which it falls from 0.9 to 0.1
};

// Going out of the blood region along 64 directions (a Fibonacci sphere), averaged: a single
// line would depend on where the block centres happen to fall against the surface.
Boundary conditionBoundary(const AirPocketPhantom& truth, const Volume& v, int block) {
  TransferFunction tf = test::withRules(test::airTissueBloodTf(), {"air near blood"});
  tf.conditions.nmd = {block, true};
  NmdCache cache;
  const auto nmd = cache.update(v, tf, 2);
  const ConditionProgram program = ConditionProgram::compile(tf.conditions);
  const glm::dmat4 toIndex = glm::inverse(v.voxelToWorld);
  const glm::dvec3 c = truth.bloodCentre(), semi = truth.bloodSemiAxes();
  const int n = 64;
  Boundary sum{0.0, 0.0};
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z);
    const double phi = 2.399963229728653 * i;  // the golden angle
    const glm::dvec3 u(r * std::cos(phi), r * std::sin(phi), z);
    const double surface = 1.0 / glm::length(u / semi);
    double at90 = NAN, at50 = NAN, at10 = NAN;
    for (double d = 0.5 * surface; d < surface + 3.0 * block; d += 0.05) {
      const glm::dvec3 idx(toIndex * glm::dvec4(c + d * u, 1.0));
      double value = 0.0, factor = 0.0;
      nmd->sample(idx, &value);
      program.factors(&value, &factor);
      if (std::isnan(at90) && factor < 0.9) at90 = d;
      if (std::isnan(at50) && factor < 0.5) at50 = d;
      if (std::isnan(at10) && factor < 0.1) at10 = d;
    }
    sum.reach += (at50 - surface) / n;
    sum.width += (at10 - at90) / n;
  }
  return sum;
}

TEST(InternalAir, LargerBlocksReachFurtherBeyondTheMaterial) {
  PhantomOptions o;
  o.dims = {96, 96, 96};
  const AirPocketPhantom truth(o);
  const Volume v = truth.sample();
  double last = 0.0;
  for (int block : {4, 8, 12, 16}) {
    const Boundary b = conditionBoundary(truth, v, block);
    std::printf(
        "block %2d: 'near blood' reaches %.2f mm beyond the blood, falls 0.9 -> 0.1 "
        "over %.2f mm\n",
        block, b.reach, b.width);
    // "Near" reaches about half a block beyond the material (1 mm voxels), never a whole one.
    EXPECT_GT(b.reach, last) << "block " << block;
    EXPECT_LT(b.reach, double(block)) << "block " << block;
    last = b.reach;
  }
}

}  // namespace
}  // namespace easel
