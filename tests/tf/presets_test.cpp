// Built-in presets (tf/presets.h, tf/presets/*.json): every one parses, is 1D and labelled as
// the later features expect, air is transparent in the CT presets, unknown names are errors
// listing the valid ones, and presets are anchored in physical values (HU).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "data/error.h"
#include "tf/presets.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

constexpr double kTol = 1e-12;

bool isCt(const std::string& name) { return name.rfind("ct-", 0) == 0; }

bool hasLabel(const TransferFunction& tf, const std::string& label) {
  const auto l = tf.labels();
  return std::find(l.begin(), l.end(), label) != l.end();
}

TEST(Presets, NamesInMenuOrder) {
  EXPECT_EQ(presetNames(), (std::vector<std::string>{"ct-bone", "ct-soft-tissue", "ct-lung",
                                                     "ct-vessels", "ct-skin", "mr-default",
                                                     "ramp"}));
  for (const std::string& name : presetNames()) EXPECT_TRUE(isPresetName(name)) << name;
  EXPECT_FALSE(isPresetName("nope"));
  EXPECT_FALSE(isPresetName(""));
  EXPECT_FALSE(isPresetName("CT-BONE"));
}

TEST(Presets, EveryPresetParsesIsOneDimensionalAndWellBehaved) {
  for (const std::string& name : presetNames()) {
    SCOPED_TRACE(name);
    const TransferFunction tf = presetTransferFunction(name);
    EXPECT_FALSE(tf.is2D());
    EXPECT_EQ(tf.axes(), WidgetAxes::Value);
    EXPECT_EQ(tf.name(), name);
    EXPECT_FALSE(tf.widgets().empty());
    EXPECT_EQ(tf.opacityUnitDistance, 1.0);
    // The shipped document is an Easel TF document that reads to the same function.
    const std::string& doc = presetDocument(name);
    EXPECT_NE(doc.find("\"easel-transfer-function\""), std::string::npos);
    const TransferFunction again = parseTransferFunction(doc, name + ".json");
    ASSERT_EQ(again.widgets().size(), tf.widgets().size());
    // ... and round-trips through the writer.
    const TransferFunction back = parseTransferFunction(transferFunctionToJson(tf), "rt.json");
    ASSERT_EQ(back.widgets().size(), tf.widgets().size());
    // Opacity and colour stay in [0, 1] and finite everywhere (HU -2000..4000).
    for (double x = -2000; x <= 4000; x += 5) {
      const glm::dvec4 c = tf.evaluate(x);
      for (int k = 0; k < 4; ++k) {
        EXPECT_TRUE(std::isfinite(c[k])) << x;
        EXPECT_GE(c[k], 0.0) << x;
        EXPECT_LE(c[k], 1.0) << x;
      }
      EXPECT_EQ(back.evaluate(x), c) << x;
      EXPECT_EQ(again.evaluate(x), c) << x;
    }
  }
}

TEST(Presets, CtPresetsCarryTheirLabels) {
  const auto labels = [](const std::string& name) { return presetTransferFunction(name).labels(); };
  EXPECT_TRUE(hasLabel(presetTransferFunction("ct-bone"), "bone"));
  EXPECT_TRUE(hasLabel(presetTransferFunction("ct-vessels"), "contrast"));
  EXPECT_TRUE(hasLabel(presetTransferFunction("ct-vessels"), "bone"));
  EXPECT_TRUE(hasLabel(presetTransferFunction("ct-lung"), "lung"));
  EXPECT_TRUE(hasLabel(presetTransferFunction("ct-soft-tissue"), "soft-tissue"));
  EXPECT_TRUE(hasLabel(presetTransferFunction("ct-soft-tissue"), "bone"));
  EXPECT_TRUE(hasLabel(presetTransferFunction("ct-skin"), "skin"));
  for (const std::string& name : presetNames()) {
    if (!isCt(name)) continue;
    EXPECT_FALSE(labels(name).empty()) << name;
    // Every CT preset has at least one labelled widget.
    const TransferFunction tf = presetTransferFunction(name);
    const std::vector<Widget>& ws = tf.widgets();
    EXPECT_TRUE(std::any_of(ws.begin(), ws.end(), [](const Widget& w) { return !w.label.empty(); }))
        << name;
  }
}

TEST(Presets, AirIsTransparentInCtPresetsAndLungIsVisibleAboveIt) {
  for (const std::string& name : presetNames()) {
    if (!isCt(name)) continue;
    const TransferFunction tf = presetTransferFunction(name);
    EXPECT_EQ(tf.evaluate(-1000).a, 0.0) << name << " at -1000 HU (air)";
    EXPECT_EQ(tf.evaluate(-1024).a, 0.0) << name << " at -1024 HU (padding)";
  }
  const TransferFunction lung = presetTransferFunction("ct-lung");
  EXPECT_EQ(lung.evaluate(-1000).a, 0.0);
  EXPECT_GT(lung.evaluate(-800).a, 0.0);
  EXPECT_NEAR(lung.evaluate(-800).a, 0.05, kTol);  // on the plateau -900..-600
  EXPECT_NEAR(lung.evaluate(-950).a, 0.025, kTol);  // half-way up
  EXPECT_EQ(lung.evaluate(0).a, 0.0);               // soft tissue transparent
}

TEST(Presets, UnknownNameThrowsNamingTheValidOnes) {
  try {
    (void)presetTransferFunction("nope");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown transfer-function preset 'nope'"), std::string::npos) << m;
    for (const std::string& name : presetNames())
      EXPECT_NE(m.find(name), std::string::npos) << m << "\nmissing " << name;
  }
  try {
    (void)presetDocument("ct-boen");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("(did you mean 'ct-bone'?)"), std::string::npos)
        << e.what();
  }
}

TEST(Presets, AnchoredInHounsfieldUnits) {
  // A stored value v with rescale slope 1 and intercept -1024 is v - 1024 HU: the preset read at
  // the physical value is the preset at v - 1024, whatever the storage.
  const double slope = 1.0, intercept = -1024.0;
  const TransferFunction bone = presetTransferFunction("ct-bone");
  for (double stored : {0.0, 24.0, 1024.0, 1174.0, 1599.0, 2024.0, 4095.0}) {
    const double hu = slope * stored + intercept;
    EXPECT_EQ(bone.evaluate(hu), bone.evaluate(stored - 1024)) << stored;
  }
  // Known answers at HU values: ct-bone's ramp 150..1000 at opacity 0.7.
  EXPECT_NEAR(bone.evaluate(slope * 1599 + intercept).a, 0.35, kTol);  // 575 HU: half-way
  EXPECT_EQ(bone.evaluate(slope * 1174 + intercept).a, 0.0);           // 150 HU: the foot
  EXPECT_NEAR(bone.evaluate(slope * 2024 + intercept).a, 0.7, kTol);   // 1000 HU: the top
  EXPECT_NEAR(bone.evaluate(slope * 4095 + intercept).a, 0.7, kTol);   // held above
  const glm::dvec4 c = bone.evaluate(575);
  EXPECT_NEAR(c.r, 0.98, kTol);
  EXPECT_NEAR(c.g, 0.94, kTol);
  EXPECT_NEAR(c.b, 0.86, kTol);
  // ct-vessels: contrast-filled blood at 300 HU is red, bone at 1500 HU white.
  const TransferFunction vessels = presetTransferFunction("ct-vessels");
  const glm::dvec4 blood = vessels.evaluate(300);
  EXPECT_NEAR(blood.a, 0.4, kTol);
  EXPECT_NEAR(blood.r, 0.9, kTol);
  EXPECT_NEAR(blood.g, 0.2, kTol);
  EXPECT_NEAR(blood.b, 0.15, kTol);
  const glm::dvec4 cortical = vessels.evaluate(1500);
  EXPECT_NEAR(cortical.a, 0.8, kTol);
  EXPECT_NEAR(cortical.r, 1.0, kTol);
  EXPECT_NEAR(cortical.b, 0.95, kTol);
  // The same stored value under a different intercept is a different tissue.
  EXPECT_NE(vessels.evaluate(1324 - 1024).a, vessels.evaluate(1324 - 0).a);
}

}  // namespace
}  // namespace easel
