// The spatial rule grammar (tf/spatial_rules.h): terms, thresholds and negation, precedence and
// parentheses checked on the DNF, canonical labels, round trips through formatSpatialRule, every
// error a user can make (each naming where, the rule and the column) and the DNF caps.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tf/spatial_rules.h"
#include "tests/tf/tf_test_util.h"

namespace easel {
namespace {

const std::vector<std::string> kLabels = {"air",    "Blood",  "bone",   "Soft Tissue", "metal",
                                          "contrast", "vessel", "fat", "Left Kidney",  "near"};
const std::string kWhere = "lung.json:14 (/spatial_conditions/rules/0)";

SpatialRule parse(const std::string& text) { return parseSpatialRule(text, kLabels, kWhere); }

ConditionTerm term(Relation r, const std::string& material, bool negated = false,
                   double threshold = -1.0) {
  ConditionTerm t;
  t.relation = r;
  t.material = material;
  t.negated = negated;
  t.thresholdGiven = threshold >= 0.0;
  t.threshold = t.thresholdGiven ? threshold
                : r == Relation::Near ? kDefaultNearThreshold
                                      : kDefaultInsideThreshold;
  return t;
}
ConditionTerm near(const std::string& m) { return term(Relation::Near, m); }
ConditionTerm inside(const std::string& m) { return term(Relation::Inside, m); }

std::vector<ConditionClause> dnf(std::vector<std::vector<ConditionTerm>> clauses) {
  std::vector<ConditionClause> out;
  for (auto& c : clauses) out.push_back({c});
  return out;
}

// ---------------------------------------------------------------------------------------------
// Terms

TEST(SpatialRuleParse, SimpleRule) {
  const SpatialRule r = parse("air near blood");
  EXPECT_EQ(r.text, "air near blood");
  EXPECT_EQ(r.subject, "air");
  EXPECT_EQ(r.clauses, dnf({{near("blood")}}));
  EXPECT_EQ(r.clauses[0].terms[0].threshold, kDefaultNearThreshold);
  EXPECT_FALSE(r.clauses[0].terms[0].thresholdGiven);
  EXPECT_FALSE(r.clauses[0].terms[0].negated);
  EXPECT_EQ(r.materials(), std::vector<std::string>{"blood"});
}

TEST(SpatialRuleParse, InsideUsesItsOwnDefault) {
  const SpatialRule r = parse("vessel inside contrast");
  EXPECT_EQ(r.clauses, dnf({{inside("contrast")}}));
  EXPECT_EQ(r.clauses[0].terms[0].threshold, kDefaultInsideThreshold);
}

TEST(SpatialRuleParse, RelationNames) {
  EXPECT_STREQ(relationName(Relation::Near), "near");
  EXPECT_STREQ(relationName(Relation::Inside), "inside");
}

TEST(SpatialRuleParse, Thresholds) {
  for (const auto& [text, value] : std::vector<std::pair<std::string, double>>{
           {"air near blood > 0.2", 0.2},
           {"air near blood > .2", 0.2},
           {"air near blood>0.25", 0.25},
           {"air near blood > 1", 1.0},
           {"air near blood > 0", 0.0},
           {"air near blood > 1.0", 1.0},
           {"air near blood > -0", 0.0},
           {"air near blood > +0.5", 0.5}}) {
    const SpatialRule r = parse(text);
    EXPECT_EQ(r.clauses, dnf({{term(Relation::Near, "blood", false, value)}})) << text;
  }
}

TEST(SpatialRuleParse, LessThanIsTheNegatedTerm) {
  const SpatialRule lt = parse("air near blood < 0.1");
  EXPECT_EQ(lt.clauses, dnf({{term(Relation::Near, "blood", true, 0.1)}}));
  EXPECT_EQ(lt.clauses, parse("air not near blood > 0.1").clauses);
}

TEST(SpatialRuleParse, Not) {
  const SpatialRule r = parse("air not near metal");
  EXPECT_EQ(r.clauses, dnf({{term(Relation::Near, "metal", true)}}));
  EXPECT_EQ(r.clauses[0].terms[0].threshold, kDefaultNearThreshold);
  EXPECT_EQ(parse("air not inside bone").clauses, dnf({{term(Relation::Inside, "bone", true)}}));
}

// ---------------------------------------------------------------------------------------------
// Precedence, parentheses, DNF

TEST(SpatialRuleParse, AndBindsTighterThanOr) {
  const auto expected = dnf({{near("blood")}, {near("bone"), near("metal")}});
  EXPECT_EQ(parse("air near blood or near bone and near metal").clauses, expected);
  EXPECT_EQ(parse("air near blood or (near bone and near metal)").clauses, expected);
  EXPECT_EQ(parse("air near bone and near metal or near blood").clauses,
            dnf({{near("bone"), near("metal")}, {near("blood")}}));
}

TEST(SpatialRuleParse, ParenthesesDistributeAndOverOr) {
  EXPECT_EQ(parse("air (near blood or near bone) and near metal").clauses,
            dnf({{near("blood"), near("metal")}, {near("bone"), near("metal")}}));
  EXPECT_EQ(parse("air near metal and (near blood or near bone)").clauses,
            dnf({{near("metal"), near("blood")}, {near("metal"), near("bone")}}));
  // (a or b) and (c or d): four clauses in order.
  EXPECT_EQ(parse("air (near blood or near bone) and (near metal or inside fat)").clauses,
            dnf({{near("blood"), near("metal")},
                 {near("blood"), inside("fat")},
                 {near("bone"), near("metal")},
                 {near("bone"), inside("fat")}}));
  EXPECT_EQ(parse("air ((near blood))").clauses, dnf({{near("blood")}}));
}

TEST(SpatialRuleParse, MaterialsAreDistinctAndSorted) {
  const SpatialRule r = parse("air (near metal or near blood) and not near metal or inside bone");
  EXPECT_EQ(r.materials(), (std::vector<std::string>{"blood", "bone", "metal"}));
}

// ---------------------------------------------------------------------------------------------
// Spelling

TEST(SpatialRuleParse, KeywordsAreCaseInsensitiveAndLabelsCanonical) {
  const SpatialRule r = parse("AIR Near BLOOD AND NOT Inside soft_tissue Or NEAR Soft-Tissue");
  EXPECT_EQ(r.subject, "air");
  EXPECT_EQ(r.clauses, dnf({{near("blood"), term(Relation::Inside, "soft-tissue", true)},
                           {near("soft-tissue")}}));
}

TEST(SpatialRuleParse, QuotedLabels) {
  const SpatialRule r = parse("\"Soft Tissue\" near 'left kidney' or near \"near\"");
  EXPECT_EQ(r.subject, "soft-tissue");
  EXPECT_EQ(r.clauses, dnf({{near("left-kidney")}, {near("near")}}));
  EXPECT_EQ(parse("'air' near 'blood'").clauses, dnf({{near("blood")}}));
}

TEST(SpatialRuleParse, WhitespaceIsFree) {
  EXPECT_EQ(parse("  air\tnear\n blood>0.3  ").clauses,
            dnf({{term(Relation::Near, "blood", false, 0.3)}}));
  EXPECT_EQ(parse("air(near blood)or(near bone)").clauses, dnf({{near("blood")}, {near("bone")}}));
}

TEST(SpatialRuleParse, LabelsOfTheFunctionMayComeInAnySpelling) {
  const SpatialRule r = parseSpatialRule("soft-tissue near blood", {"SOFT_TISSUE", "blood"}, "x");
  EXPECT_EQ(r.subject, "soft-tissue");
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(SpatialRuleFormat, RoundTrips) {
  const std::vector<std::string> rules = {
      "air near blood",
      "air NEAR blood > 0.2",
      "air near blood < 0.1",
      "air not near metal",
      "air not near metal > 0.3",
      "vessel inside contrast > .75",
      "air near blood or near bone and near metal",
      "air (near blood or near bone) and (near metal or inside fat)",
      "\"Soft Tissue\" near 'Left Kidney' and not inside bone",
      "air near \"near\"",
      "air near blood > 0 or near bone > 1",
      "air near blood > 0.123456789 and not inside vessel > 0.5",
      "bone (not near metal or inside fat) and (near blood or near air > 0.05)"};
  for (const auto& text : rules) {
    const SpatialRule r = parse(text);
    const std::string written = formatSpatialRule(r);
    const SpatialRule back = parse(written);
    EXPECT_EQ(back.subject, r.subject) << text << " -> " << written;
    EXPECT_EQ(back.clauses, r.clauses) << text << " -> " << written;
    // Canonical text is a fixed point: equal as a whole, text included.
    EXPECT_EQ(parse(formatSpatialRule(back)), back) << written;
    EXPECT_EQ(formatSpatialRule(back), written);
  }
}

TEST(SpatialRuleFormat, CanonicalText) {
  EXPECT_EQ(formatSpatialRule(parse("AIR  (near  BLOOD)")), "air near blood");
  EXPECT_EQ(formatSpatialRule(parse("air not near blood > 0.1")), "air near blood < 0.1");
  EXPECT_EQ(formatSpatialRule(parse("air (near blood or near bone) and near metal")),
            "air near blood and near metal or near bone and near metal");
  EXPECT_EQ(formatSpatialRule(parse("'Soft Tissue' near \"near\"")), "soft-tissue near \"near\"");
  EXPECT_EQ(formatSpatialRule(parse("air near blood > .50")), "air near blood > 0.5");
}

TEST(SpatialRuleFormat, LabelsWithOtherCharactersAreQuoted) {
  const std::vector<std::string> labels = {"air", "o'neil", "a.b"};
  const SpatialRule r = parseSpatialRule("air near \"o'neil\" or near 'a.b'", labels, "x");
  const std::string written = formatSpatialRule(r);
  EXPECT_EQ(written, "air near \"o'neil\" or near \"a.b\"");
  EXPECT_EQ(parseSpatialRule(written, labels, "x").clauses, r.clauses);
}

TEST(SpatialRuleFormat, RefusesRulesNoTextCanSpell) {
  SpatialRule r;
  EXPECT_NE(test::errorOf([&] { formatSpatialRule(r); }).find("no subject"), std::string::npos);
  r.subject = "a'b\"c";
  r.clauses = dnf({{near("blood")}});
  EXPECT_NE(test::errorOf([&] { formatSpatialRule(r); }).find("both quote"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Errors

struct ErrorCase {
  const char* name;
  std::string text;
  int column;
  std::vector<std::string> fragments;
};

class SpatialRuleErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(SpatialRuleErrors, NameWhereTheRuleTheColumnAndTheProblem) {
  const ErrorCase& c = GetParam();
  const std::string m = test::errorOf([&] { parse(c.text); });
  EXPECT_EQ(m.rfind(kWhere + ": ", 0), 0u) << m;
  EXPECT_NE(m.find("\"" + c.text + "\""), std::string::npos) << m;
  EXPECT_NE(m.find("column " + std::to_string(c.column) + ":"), std::string::npos) << m;
  for (const auto& f : c.fragments) EXPECT_NE(m.find(f), std::string::npos) << f << "\n" << m;
}

const std::string kKnown =
    "the transfer function has labels: air, blood, bone, contrast, fat, left-kidney, metal, "
    "near, soft-tissue, vessel";

INSTANTIATE_TEST_SUITE_P(
    SpatialRule, SpatialRuleErrors,
    ::testing::Values(
        ErrorCase{"Empty", "", 1, {"empty"}},
        ErrorCase{"Blank", "   ", 1, {"empty"}},
        ErrorCase{"MissingSubject", "near blood", 1, {"expected the label the rule conditions",
                                                      "keyword 'near'"}},
        ErrorCase{"SubjectParenthesis", "(air near blood)", 1, {"expected the label"}},
        ErrorCase{"NoCondition", "air", 4, {"no condition after the subject 'air'"}},
        ErrorCase{"UnknownSubject", "ari near blood", 1,
                  {"unknown label 'ari'", "(did you mean 'air'?)", kKnown}},
        ErrorCase{"UnknownMaterial", "air near blod", 10,
                  {"unknown label 'blod'", "(did you mean 'blood'?)", kKnown}},
        // Not a label of this function, but a vocabulary word: still suggested.
        ErrorCase{"VocabularySuggestion", "air near lugn", 10,
                  {"unknown label 'lugn'", "(did you mean 'lung'?)"}},
        ErrorCase{"UnknownWithoutSuggestion", "air near xyzzy", 10, {"unknown label 'xyzzy'"}},
        ErrorCase{"SelfCondition", "air near blood or near air", 24, {"'air' on itself"}},
        ErrorCase{"SelfConditionSpelling", "Soft_Tissue near 'soft tissue'", 18, {"on itself"}},
        ErrorCase{"MisspeltRelation", "air nera blood", 5,
                  {"expected 'near' or 'inside'", "got 'nera'", "(did you mean 'near'?)"}},
        ErrorCase{"RelationAfterNot", "air not blood", 9, {"'near' or 'inside' after 'not'"}},
        ErrorCase{"DoubleNot", "air not not near blood", 9, {"expected 'near' or 'inside'"}},
        ErrorCase{"NotGroup", "air not (near blood or near bone)", 9,
                  {"'not' negates one relation", "not near a and not near b"}},
        ErrorCase{"NotAndLess", "air not near blood < 0.1", 20,
                  {"use either 'not' or '<', not both"}},
        ErrorCase{"ThresholdWord", "air near blood > lots", 18, {"'lots' is not a decimal"}},
        ErrorCase{"ThresholdExponent", "air near blood > 1e-1", 18, {"not a decimal"}},
        ErrorCase{"ThresholdTwoPoints", "air near blood > 0.1.2", 18, {"not a decimal"}},
        ErrorCase{"ThresholdAbove", "air near blood > 1.5", 18, {"1.5 is outside [0, 1]"}},
        ErrorCase{"ThresholdNegative", "air near blood > -0.1", 18, {"outside [0, 1]"}},
        ErrorCase{"ThresholdHuge", "air near blood > 1" + std::string(400, '0'), 18,
                  {"outside [0, 1]"}},
        ErrorCase{"ThresholdNan", "air near blood > nan", 18, {"'nan' is not a finite number"}},
        ErrorCase{"ThresholdInf", "air near blood < -INF", 18, {"not a finite number"}},
        ErrorCase{"ThresholdMissing", "air near blood >", 17, {"expected a threshold"}},
        ErrorCase{"ThresholdQuoted", "air near blood > '0.5'", 18, {"expected a threshold"}},
        ErrorCase{"DanglingAnd", "air near blood and", 16, {"dangling 'and'"}},
        ErrorCase{"DanglingOr", "air near blood OR", 16, {"dangling 'OR'"}},
        ErrorCase{"AndOr", "air near blood and or near bone", 20,
                  {"expected a condition", "after 'and'", "keyword 'or'"}},
        ErrorCase{"LeadingAnd", "air and near blood", 5,
                  {"expected a condition", "after the subject 'air'"}},
        ErrorCase{"MissingClose", "air (near blood or near bone", 29,
                  {"missing ')' to close the '(' at column 5"}},
        ErrorCase{"ExtraClose", "air near blood) or near bone", 15, {"unmatched ')'"}},
        ErrorCase{"EmptyGroup", "air () near blood", 6, {"expected a condition", "got ')'"}},
        ErrorCase{"GarbageInGroup", "air (near blood bone)", 17,
                  {"unexpected 'bone' inside the '(' at column 5"}},
        ErrorCase{"TrailingGarbage", "air near blood bone", 16,
                  {"unexpected 'bone' after a complete condition", "'and' or 'or'"}},
        ErrorCase{"TrailingNumber", "air near blood > 0.1 0.2", 22, {"unexpected '0.2'"}},
        ErrorCase{"UnterminatedQuote", "air near \"soft tissue", 10,
                  {"unterminated quote", "no closing \""}},
        ErrorCase{"UnterminatedSingleQuote", "'air near blood", 1, {"unterminated quote"}},
        ErrorCase{"KeywordAsLabel", "air near and", 10,
                  {"expected a label after 'near'", "quote a label spelt like a keyword"}},
        ErrorCase{"MissingLabel", "air inside", 11, {"expected a label after 'inside'",
                                                     "the end of the rule"}},
        ErrorCase{"BadCharacter", "air near blo.od", 13, {"contains '.'", "quote labels"}},
        ErrorCase{"EmptyQuotedLabel", "air near ''", 10, {"empty label"}},
        ErrorCase{"NestedTooDeep", "air " + std::string(40, '(') + "near blood" +
                                       std::string(40, ')'),
                  37, {"nested deeper than 32"}}),
    [](const auto& param) { return std::string(param.param.name); });

TEST(SpatialRuleParse, ErrorWithoutLabels) {
  const std::string m = test::errorOf([] { parseSpatialRule("air near blood", {}, "f.json"); });
  EXPECT_NE(m.find("no labelled widgets"), std::string::npos) << m;
  EXPECT_EQ(m.rfind("f.json: ", 0), 0u) << m;
}

// ---------------------------------------------------------------------------------------------
// DNF caps

// "(near m or inside m) and ..." n times: 2^n clauses of n terms.
std::string product(int n) {
  std::string s = "air";
  for (int i = 0; i < n; ++i) s += std::string(i ? " and" : "") + " (near blood or inside bone)";
  return s;
}

TEST(SpatialRuleCaps, SixtyFourClausesAreAllowed) {
  const SpatialRule r = parse(product(6));
  ASSERT_EQ(r.clauses.size(), 64u);
  for (const auto& c : r.clauses) EXPECT_EQ(c.terms.size(), 6u);
  EXPECT_EQ(r.clauses.front().terms, std::vector<ConditionTerm>(6, near("blood")));
  EXPECT_EQ(r.clauses.back().terms, std::vector<ConditionTerm>(6, inside("bone")));
}

TEST(SpatialRuleCaps, DistributionPastSixtyFourClausesIsRefused) {
  const std::string text = product(7);
  const std::string m = test::errorOf([&] { parse(text); });
  EXPECT_NE(m.find("128 clauses"), std::string::npos) << m;
  EXPECT_NE(m.find("more than the 64"), std::string::npos) << m;
  // Reported at the 'and' that crosses the cap.
  EXPECT_NE(m.find("column " + std::to_string(text.rfind(" and") + 2) + ":"), std::string::npos)
      << m;
}

TEST(SpatialRuleCaps, SixtyFiveAlternativesAreRefused) {
  std::string s = "air near blood";
  for (int i = 1; i < 64; ++i) s += " or near bone";
  EXPECT_EQ(parse(s).clauses.size(), 64u);
  const std::string m = test::errorOf([&] { parse(s + " or near metal"); });
  EXPECT_NE(m.find("more than 64 clauses"), std::string::npos) << m;
}

TEST(SpatialRuleCaps, SixteenTermsPerClause) {
  std::string s = "air near blood";
  for (int i = 1; i < 16; ++i) s += " and near bone";
  EXPECT_EQ(parse(s).clauses[0].terms.size(), 16u);
  const std::string m = test::errorOf([&] { parse(s + " and near metal"); });
  EXPECT_NE(m.find("17 terms"), std::string::npos) << m;
  EXPECT_NE(m.find("more than the 16"), std::string::npos) << m;
}

}  // namespace
}  // namespace easel
