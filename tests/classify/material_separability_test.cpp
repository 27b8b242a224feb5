// Material separability: known answers on hand-built volumes, the errors a user can hit, and the
// iodine-versus-bone figures on the dual-energy phantom for the best 1D and 2D functions and the
// transfer functions shipped in scenes/tf.
#include "classify/material_separability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>

#include "data/error.h"
#include "data/phantom/dual_energy_phantom.h"
#include "tests/support/data_root.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

const std::vector<MaterialLabel> kIodineBone = {{Material::Iodine, "contrast"},
                                                {Material::Bone, "bone"}};

// A row of voxels: values per channel (channel-major lists), labels per voxel.
Volume row(const std::vector<std::vector<double>>& channels) {
  const int n = int(channels[0].size());
  Volume v({n, 1, 1}, VoxelType::F32, int(channels.size()));
  for (std::size_t c = 0; c < channels.size(); ++c)
    for (int i = 0; i < n; ++i) v.setStored(i, 0, 0, channels[c][std::size_t(i)], int(c));
  v.invalidateStatistics();
  return v;
}

Volume labels(const std::vector<int>& m) {
  Volume v({int(m.size()), 1, 1}, VoxelType::U8);
  for (std::size_t i = 0; i < m.size(); ++i) v.setStored(int(i), 0, 0, m[i]);
  v.invalidateStatistics();
  return v;
}

constexpr int I = int(Material::Iodine), B = int(Material::Bone), Blood = int(Material::Blood);

Widget box(double lo, double hi, const std::string& label) {
  Widget w;
  w.shape = WidgetShape::Box;
  w.p = {lo, hi, 0.0, 0.0};
  w.label = label;
  return w;
}

Widget ellipse(double cx, double cy, double rx, double ry, const std::string& label) {
  Widget w;
  w.shape = WidgetShape::Ellipse;
  w.axes = WidgetAxes::TwoChannels;
  w.p = {cx, cy, rx, ry};
  w.label = label;
  return w;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ClassifierSeparability, CountsErrorsPerTruthClassOnAKnownRow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Counted: the first four. Skipped: a mixed voxel, blood (not a class), a NaN value.
  const Volume v = row({{100, 200, 300, 400, 150, 120, nan}});
  const Volume truth = labels({I, I, B, B, 255, Blood, I});
  const TransferFunction tf({box(50, 250, "contrast"), box(250.5, 350, "bone")},
                            CombineRule::MaxOpacity, "boxes");
  const SeparabilityReport r = classifierSeparability(v, truth, tf, kIodineBone);
  EXPECT_EQ(r.voxels, 4u);
  EXPECT_EQ(r.errors, 1u);  // 400 HU bone lies beyond both boxes: the null class
  EXPECT_DOUBLE_EQ(r.errorRate(), 0.25);
  EXPECT_EQ(r.confusion, (std::vector<std::vector<std::size_t>>{{2, 0, 0}, {0, 1, 1}}));
  EXPECT_EQ(r.truthCount(1), 2u);
  EXPECT_EQ(r.summary(), "error 25.00% of 4 voxels; contrast 2: all right; bone 2: 1 as other");
  // A label that is no class's counts as other; labels match in canonical form.
  const TransferFunction other({box(50, 150, "Contrast"), box(150, 450, "calcium")},
                               CombineRule::MaxOpacity, "calcium");
  const std::vector<MaterialLabel> calcium = {{Material::Iodine, "contrast"},
                                              {Material::Bone, "calcium"}};
  const SeparabilityReport c = classifierSeparability(v, truth, other, calcium);
  EXPECT_EQ(c.confusion, (std::vector<std::vector<std::size_t>>{{1, 1, 0}, {0, 2, 0}}));
}

TEST(ClassifierSeparability, TwoChannelFunctionReadsBothChannels) {
  // Equal at channel 0, apart at channel 1.
  const Volume v = row({{300, 300, 300, 300}, {150, 160, 240, 250}});
  const Volume truth = labels({I, I, B, B});
  const TransferFunction tf2(
      {ellipse(300, 155, 50, 30, "contrast"), ellipse(300, 245, 50, 30, "bone")},
      CombineRule::MaxOpacity, "2d");
  const SeparabilityReport r = classifierSeparability(v, truth, tf2, kIodineBone);
  EXPECT_EQ(r.voxels, 4u);
  EXPECT_EQ(r.errors, 0u);
  // A 1D function reads channel 0 alone, where the two are the same: one label for all four.
  const TransferFunction tf1({box(250, 350, "contrast"), box(400, 500, "bone")},
                             CombineRule::MaxOpacity, "1d");
  const SeparabilityReport s = classifierSeparability(v, truth, tf1, kIodineBone);
  EXPECT_EQ(s.confusion, (std::vector<std::vector<std::size_t>>{{2, 0, 0}, {2, 0, 0}}));
}

TEST(BestSeparability, MajorityPerBinGivesTheKnownErrors) {
  const Volume v = row({{100, 150, 120, 400, 110, 130}, {10, 10, 90, 90, 10, 90}});
  const Volume truth = labels({I, I, B, B, 255, Blood});
  // 100-wide bins on channel 0: [100, 200) holds iodine, iodine, bone -> iodine; bone at 400.
  const SeparabilityReport one = bestThresholdSeparability(v, 0, truth, kIodineBone, 100.0);
  EXPECT_EQ(one.voxels, 4u);
  EXPECT_EQ(one.errors, 1u);
  EXPECT_EQ(one.confusion, (std::vector<std::vector<std::size_t>>{{2, 0, 0}, {1, 1, 0}}));
  // 10-wide bins: every voxel alone in its bin.
  EXPECT_EQ(bestThresholdSeparability(v, 0, truth, kIodineBone, 10.0).errors, 0u);
  // Channel 1 separates them; so do the joint bins at the coarse width.
  EXPECT_EQ(bestThresholdSeparability(v, 1, truth, kIodineBone, 50.0).errors, 0u);
  EXPECT_EQ(bestJointSeparability(v, {0, 1}, truth, kIodineBone, {100.0, 50.0}).errors, 0u);
  EXPECT_EQ(bestJointSeparability(v, {0, 1}, truth, kIodineBone, {100.0, 100.0}).errors, 1u);
  // A tie goes to the earlier class.
  const Volume tie = row({{100, 110}});
  const SeparabilityReport t = bestThresholdSeparability(tie, 0, labels({B, I}), kIodineBone, 50.0);
  EXPECT_EQ(t.confusion, (std::vector<std::vector<std::size_t>>{{1, 0, 0}, {1, 0, 0}}));
}

TEST(Separability, FaultsAreErrorsAUserCanActOn) {
  const Volume one = row({{100, 200}});
  const Volume two = row({{100, 200}, {50, 60}});
  const Volume truth = labels({I, B});
  const TransferFunction tf2(
      {ellipse(100, 50, 20, 20, "contrast"), ellipse(200, 60, 20, 20, "bone")},
      CombineRule::MaxOpacity, "pair");
  const TransferFunction tf1({box(50, 150, "contrast")}, CombineRule::MaxOpacity, "iodine only");
  auto has = [](const std::string& m, const std::string& part) {
    return m.find(part) != std::string::npos;
  };
  std::string m = errorOf([&] { classifierSeparability(one, truth, tf2, kIodineBone); });
  EXPECT_TRUE(has(m, "'pair' is over two channels but the volume has 1 channel")) << m;
  m = errorOf([&] { classifierSeparability(two, truth, tf1, kIodineBone); });
  EXPECT_TRUE(has(m, "no widget labelled 'bone'") && has(m, "its labels: contrast")) << m;
  m = errorOf([&] { classifierSeparability(two, labels({I, B, B}), tf2, kIodineBone); });
  EXPECT_TRUE(has(m, "not on the values' grid") && has(m, "3x1x1")) << m;
  Volume moved = labels({I, B});
  moved.voxelToWorld[3][0] = 5.0;
  m = errorOf([&] { bestThresholdSeparability(two, 0, moved, kIodineBone, 10.0); });
  EXPECT_TRUE(has(m, "not on the values' grid")) << m;
  m = errorOf([&] { bestThresholdSeparability(two, 0, two, kIodineBone, 10.0); });
  EXPECT_TRUE(has(m, "one-channel U8 label volume")) << m;
  m = errorOf([&] { bestThresholdSeparability(two, 2, truth, kIodineBone, 10.0); });
  EXPECT_TRUE(has(m, "channel 2 does not exist")) << m;
  m = errorOf([&] { bestJointSeparability(two, {0, 1}, truth, kIodineBone, {10.0, 0.0}); });
  EXPECT_TRUE(has(m, "bin width along y must be positive")) << m;
  m = errorOf([&] { bestThresholdSeparability(two, 0, truth, {}, 10.0); });
  EXPECT_TRUE(has(m, "at least one material")) << m;
  m = errorOf([&] {
    bestThresholdSeparability(two, 0, truth,
                              {{Material::Bone, "bone"}, {Material::Bone, "calcium"}}, 10.0);
  });
  EXPECT_TRUE(has(m, "bone is given twice")) << m;
  Widget gradient = ellipse(100, 50, 20, 20, "contrast");
  gradient.axes = WidgetAxes::ValueGradient;
  const TransferFunction vg({gradient}, CombineRule::MaxOpacity, "vg");
  m = errorOf([&] { classifierSeparability(two, truth, vg, {{Material::Iodine, "contrast"}}); });
  EXPECT_TRUE(has(m, "value and gradient magnitude")) << m;
}

// The dual-energy phantom at 64x64x32, noise 10 HU at 80 kV (6 HU at 140 kV), scored on the
// interior voxels of its iodine and bone inserts.
class DualEnergySeparability : public ::testing::Test {
 protected:
  static PhantomOptions options(double noise) {
    PhantomOptions o;
    o.dims = {64, 64, 32};
    o.noiseHU = noise;
    o.seed = 3;
    return o;
  }
  static TransferFunction shipped(const std::string& name) {
    return loadTransferFunction(test::sourceRoot() / "scenes/tf" / name);
  }
  static void report(const std::string& what, const SeparabilityReport& r) {
    std::cout << what << ": " << r.summary() << "\n";
    ::testing::Test::RecordProperty(what, std::to_string(r.errorRate()));
  }
};

TEST_F(DualEnergySeparability, BothEnergiesTogetherSeparateWhatNeitherDoesAlone) {
  const DualEnergyPhantom phantom(options(10.0));
  const Volume values = phantom.sampleDualEnergy();
  const Volume truth = phantom.sampleInteriorMaterials();
  const auto at80 = bestThresholdSeparability(values, 0, truth, kIodineBone, 5.0);
  const auto at140 = bestThresholdSeparability(values, 1, truth, kIodineBone, 5.0);
  const auto joint = bestJointSeparability(values, {0, 1}, truth, kIodineBone, {10.0, 10.0});
  const TransferFunction tf2 = shipped("dect-iodine-bone-2d.json");
  const TransferFunction tf1 = shipped("dect-iodine-bone-80kv.json");
  ASSERT_EQ(tf2.axes(), WidgetAxes::TwoChannels);
  ASSERT_EQ(tf1.axes(), WidgetAxes::Value);
  const auto designed2 = classifierSeparability(values, truth, tf2, kIodineBone);
  const auto designed1 = classifierSeparability(values, truth, tf1, kIodineBone);
  std::cout << "dual-energy phantom 64x64x32, noise 10 HU (80 kV) / 6 HU (140 kV), seed 3, "
               "interior iodine and bone voxels\n";
  report("best 1D, 80 kV, 5 HU bins", at80);
  report("best 1D, 140 kV, 5 HU bins", at140);
  report("best 2D, 10x10 HU bins", joint);
  report("scenes/tf/dect-iodine-bone-2d.json", designed2);
  report("scenes/tf/dect-iodine-bone-80kv.json", designed1);

  ASSERT_GT(at80.voxels, 12000u);
  EXPECT_EQ(at80.voxels, designed2.voxels);
  // One energy: iodine 12 mg/ml and bone 200 mg/ml coincide at 80 kV (an eighth of the voxels,
  // half of them lost), iodine 8 and bone 100 nearly so at 140 kV.
  EXPECT_GT(at80.errorRate(), 0.08);
  EXPECT_GT(at140.errorRate(), 0.08);
  // Both: the clusters are at least 41 HU apart at 140 kV or 45 HU at 80 kV.
  EXPECT_LT(joint.errorRate(), 0.02);
  EXPECT_LT(joint.errorRate(), 0.2 * std::min(at80.errorRate(), at140.errorRate()));
  // The shipped 2D function comes close to the best 2D figure, far below either energy alone.
  EXPECT_LT(designed2.errorRate(), 0.03);
  EXPECT_LT(designed2.errorRate(), 0.3 * std::min(at80.errorRate(), at140.errorRate()));
  // The shipped 1D function is about as good as any 1D function at 80 kV, and no better.
  EXPECT_GT(designed1.errorRate(), 0.8 * at80.errorRate());
  EXPECT_LT(designed1.errorRate(), at80.errorRate() + 0.03);
  EXPECT_GT(designed1.errorRate(), 3.0 * designed2.errorRate());
}

TEST_F(DualEnergySeparability, ShippedTwoChannelFunctionIsExactWithoutNoise) {
  const DualEnergyPhantom phantom(options(0.0));
  const Volume values = phantom.sampleDualEnergy();
  const Volume truth = phantom.sampleInteriorMaterials();
  const auto r =
      classifierSeparability(values, truth, shipped("dect-iodine-bone-2d.json"), kIodineBone);
  report("scenes/tf/dect-iodine-bone-2d.json, noise free", r);
  EXPECT_GT(r.voxels, 12000u);
  EXPECT_EQ(r.errors, 0u);
  // Each insert is at its widget's centre: classified with likelihood 1, soft tissue not at all.
  const auto soft = classifierSeparability(values, truth, shipped("dect-iodine-bone-2d.json"),
                                           {{Material::Iodine, "contrast"},
                                            {Material::Bone, "bone"},
                                            {Material::SoftTissue, "soft-tissue"}});
  EXPECT_EQ(soft.errors, 0u);
}

}  // namespace
}  // namespace easel
