#pragma once
// Spatial rules: text that conditions a labelled widget's contribution on the labelled materials
// around a sample ("render air only near blood"). One rule names the label it conditions (the
// subject) and a condition over other labels:
//
//   rule     := label expr
//   expr     := conj ('or' conj)*
//   conj     := factor ('and' factor)*
//   factor   := '(' expr ')' | ['not'] relation label [('>' | '<') number]
//   relation := 'near' | 'inside'
//   label    := word of [A-Za-z0-9_-]+ that is not a keyword, or '...' / "..." (spaces, keywords)
//   number   := decimal in [0, 1]: 0.2, .2, 1, 0 (no exponents, no nan or inf)
//
//   air near blood                     air where at least 5% of the neighbourhood is blood
//   air near blood > 0.2 and not near bone
//   "Soft Tissue" inside contrast or (near vessel and near 'free text label')
//
// Precedence: 'and' binds tighter than 'or'; 'not' negates one relation only (no 'not (...)':
// write De Morgan's form). Keywords are case-insensitive; labels are compared through
// canonicalLabel (tf/labels.h), so "Soft Tissue", soft_tissue and SOFT-TISSUE are one label.
// A threshold is the fraction of the neighbourhood (the NMD value) the term's ramp is centred
// on; without one, 'near' uses kDefaultNearThreshold and 'inside' kDefaultInsideThreshold.
// '< t' is the negated term with threshold t ('air near blood < 0.1' is 'air not near blood >
// 0.1'); 'not ... < t' would negate twice and is refused as a likely mistake.
//
// Rules are kept in disjunctive normal form (an OR of ANDs) because that is what a shader can
// evaluate as flat loops with no expression stack, and it is exact (see SpatialRule::clauses).
// Distribution can grow a rule exponentially, so the DNF is capped at kMaxRuleClauses clauses of
// kMaxClauseTerms terms.
#include <string>
#include <vector>

namespace easel {

enum class Relation { Near, Inside };
const char* relationName(Relation r);  // "near", "inside"

// Defaults for thresholds when a rule gives none:
inline constexpr double kDefaultNearThreshold = 0.05;   // "near": at least 5% of the neighbourhood
inline constexpr double kDefaultInsideThreshold = 0.5;  // "inside": the neighbourhood is mostly it

inline constexpr int kMaxRuleClauses = 64;
inline constexpr int kMaxClauseTerms = 16;

struct ConditionTerm {
  Relation relation = Relation::Near;
  std::string material;  // canonical label (tf/labels.h canonicalLabel) of the conditioning one
  bool negated = false;  // "not near metal", or a '<' threshold
  double threshold = kDefaultNearThreshold;  // in [0, 1]: the NMD fraction the ramp is centred on
  bool thresholdGiven = false;
  friend bool operator==(const ConditionTerm&, const ConditionTerm&) = default;
};
// A conjunction of terms.
struct ConditionClause {
  std::vector<ConditionTerm> terms;
  friend bool operator==(const ConditionClause&, const ConditionClause&) = default;
};
struct SpatialRule {
  std::string text;     // as written
  std::string subject;  // canonical label of the widgets the rule conditions
  // Disjunctive normal form: the rule's factor is the max over clauses of the AND (min or
  // product) over each clause's terms. Exact for both AND forms because factors are in [0,1]:
  // min(a, max(b, c)) = max(min(a, b), min(a, c)) and a*max(b, c) = max(ab, ac).
  std::vector<ConditionClause> clauses;
  // Distinct canonical materials the rule's terms reference, sorted.
  std::vector<std::string> materials() const;
  friend bool operator==(const SpatialRule&, const SpatialRule&) = default;
};

// Parses one rule. `labels`: the labels the transfer function defines (any spelling; compared
// through canonicalLabel). `where` prefixes every error message, e.g. "lung.json:14
// (/spatial_conditions/rules/0)". Throws easel::Error naming `where`, the rule text, the column
// (1-based) and what is wrong.
SpatialRule parseSpatialRule(const std::string& text, const std::vector<std::string>& labels,
                             const std::string& where);
// Writes a rule back as text that parses to the same subject and clauses (canonical spacing and
// labels, DNF without parentheses, thresholds written only when given, negated thresholds as
// '<'). The result is a fixed point: formatting the re-parsed rule gives the same text. Throws
// easel::Error for a label that no rule text can spell (it contains both quote characters).
std::string formatSpatialRule(const SpatialRule& rule);

}  // namespace easel
