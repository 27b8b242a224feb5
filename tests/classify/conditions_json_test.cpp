// The "spatial_conditions" block of TF documents: reading, defaults, round trip, and errors
// that name the file, line and key.
#include <gtest/gtest.h>

#include "tests/classify/conditions_test_util.h"
#include "tf/tf_file.h"

namespace easel {
namespace {

std::string document(const std::string& conditions) {
  return R"({"format": "easel-transfer-function", "version": 1, "widgets": [
  {"shape": "trapezoid", "values": [-1100, -1050, -950, -900], "color": [0.4, 0.7, 1], "opacity": 0.05, "label": "air"},
  {"shape": "trapezoid", "values": [150, 200, 400, 450], "color": [0.9, 0.2, 0.2], "opacity": 0.3, "label": "blood"}
 ],
 "spatial_conditions": )" +
         conditions + "}";
}

TEST(ConditionsJson, ReadsRulesAndSettings) {
  const TransferFunction tf = parseTransferFunction(
      document(R"({"rules": ["Air near Blood > 0.2"], "mode": "both", "min_opacity": 0.05,
                   "and": "product", "ramp_width": 0.04, "block_size": 12, "overlap": false})"),
      "lung.json");
  const SpatialConditions& c = tf.conditions;
  ASSERT_EQ(c.rules.size(), 1u);
  EXPECT_EQ(c.rules[0].subject, "air");
  EXPECT_EQ(c.materials(), (std::vector<std::string>{"blood"}));
  EXPECT_EQ(c.mode, DeEmphasis::Both);
  EXPECT_EQ(c.minOpacity, 0.05);
  EXPECT_EQ(c.conjunction, ConditionAnd::Product);
  EXPECT_EQ(c.rampWidth, 0.04);
  EXPECT_EQ(c.nmd, (NmdOptions{12, false}));
  // Written and read back: equal.
  EXPECT_EQ(parseTransferFunction(transferFunctionToJson(tf), "again.json"), tf);
}

TEST(ConditionsJson, DefaultsAreDocumented) {
  const TransferFunction tf =
      parseTransferFunction(document(R"({"rules": ["air near blood"]})"), "lung.json");
  EXPECT_EQ(tf.conditions.mode, DeEmphasis::Opacity);
  EXPECT_EQ(tf.conditions.minOpacity, 0.0);
  EXPECT_EQ(tf.conditions.conjunction, ConditionAnd::Min);
  EXPECT_EQ(tf.conditions.rampWidth, 0.1);
  EXPECT_EQ(tf.conditions.nmd, (NmdOptions{8, true}));
  // A function without the block writes none.
  EXPECT_EQ(transferFunctionToJson(test::airBloodBoneTf()).find("spatial_conditions"),
            std::string::npos);
}

TEST(ConditionsJson, FaultsNameTheFileLineAndKey) {
  auto fault = [](const std::string& block) {
    return test::errorOf([&] { parseTransferFunction(document(block), "lung.json"); });
  };
  EXPECT_HAS(fault(R"({"rules": ["air near bloood"]})"), "lung.json:5");
  EXPECT_HAS(fault(R"({"rules": ["air near bloood"]})"), "blood");  // the suggestion
  EXPECT_HAS(fault(R"({"rules": ["air near blood"], "mode": "opacty"})"), "did you mean 'opacity'");
  EXPECT_HAS(fault(R"({"rules": ["air near blood"], "block_size": 5})"), "must be even");
  EXPECT_HAS(fault(R"({"rules": ["air near blood"], "block_size": 64})"), "block_size");
  EXPECT_HAS(fault(R"({"rules": ["air near blood"], "and": "xor"})"), "known: min, product");
  EXPECT_HAS(fault(R"({"rules": ["air near blood"], "ramp_width": 2})"), "ramp_width");
  EXPECT_HAS(fault(R"({"rules": []})"), "non-empty array");
  EXPECT_HAS(fault(R"({"mode": "opacity"})"), "missing 'rules'");
  EXPECT_HAS(fault(R"({"rules": ["air near blood"], "blocksize": 8})"), "blocksize");
  EXPECT_HAS(fault(R"({"rules": ["air near blood", "air not near blood"]})"),
             "two rules condition 'air'");
  EXPECT_HAS(fault(R"(["air near blood"])"), "spatial_conditions");
}

}  // namespace
}  // namespace easel
