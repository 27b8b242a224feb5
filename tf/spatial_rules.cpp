#include "tf/spatial_rules.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <set>
#include <string_view>

#include "data/error.h"
#include "data/suggest.h"
#include "tf/labels.h"

namespace easel {

namespace {

// Deeper nesting than any hand-written rule needs; the cap keeps a pasted "((((..." from
// exhausting the stack of the recursive parser.
constexpr int kMaxNesting = 32;

enum class Tok { Word, Quoted, LParen, RParen, Greater, Less, End };

struct Token {
  Tok kind;
  std::string text;  // a word, or a quoted label without its quotes
  int column;        // 1-based
};

using Dnf = std::vector<ConditionClause>;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool isBareChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

bool isKeyword(const std::string& word) {
  const std::string l = lower(word);
  return l == "and" || l == "or" || l == "not" || l == "near" || l == "inside";
}

// A decimal as the grammar allows it: optional sign, digits with at most one '.', no exponent.
bool isDecimal(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  int digits = 0, points = 0;
  for (; i < s.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(s[i])))
      ++digits;
    else if (s[i] == '.' && ++points == 1)
      continue;
    else
      return false;
  }
  return digits > 0;
}

class Parser {
 public:
  Parser(const std::string& text, const std::vector<std::string>& labels, const std::string& where)
      : text_(text), where_(where) {
    for (const auto& l : labels)
      if (std::string c = canonicalLabel(l); !c.empty()) labels_.push_back(c);
    std::sort(labels_.begin(), labels_.end());
    labels_.erase(std::unique(labels_.begin(), labels_.end()), labels_.end());
  }

  SpatialRule parse() {
    tokenize();
    SpatialRule rule;
    rule.text = text_;
    if (peek().kind == Tok::End) fail(1, "the rule is empty; write one like 'air near blood'");
    const Token s = peek();
    if (s.kind != Tok::Quoted && (s.kind != Tok::Word || isKeyword(s.text)))
      fail(s.column, "expected the label the rule conditions first (as in 'air near blood'), got " +
                         describe(s));
    next();
    rule.subject = label(s, "the subject");
    subject_ = rule.subject;
    if (peek().kind == Tok::End)
      fail(peek().column, "no condition after the subject '" + subject_ +
                              "'; add one like '" + subject_ + " near blood'");
    rule.clauses = expr(0, "after the subject '" + subject_ + "'", nullptr);
    const Token& t = peek();
    if (t.kind == Tok::RParen) fail(t.column, "unmatched ')': no '(' before it is open");
    if (t.kind != Tok::End)
      fail(t.column, "unexpected " + describe(t) +
                         " after a complete condition; join conditions with 'and' or 'or'");
    return rule;
  }

 private:
  [[noreturn]] void fail(int column, const std::string& what) const {
    throw Error((where_.empty() ? "" : where_ + ": ") + "spatial rule \"" + text_ +
                "\": column " + std::to_string(column) + ": " + what);
  }

  void tokenize() {
    const int n = int(text_.size());
    for (int i = 0; i < n;) {
      const char c = text_[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
        continue;
      }
      const int column = i + 1;
      if (c == '(' || c == ')' || c == '>' || c == '<') {
        const Tok kind = c == '(' ? Tok::LParen
                         : c == ')' ? Tok::RParen
                         : c == '>' ? Tok::Greater
                                    : Tok::Less;
        tokens_.push_back({kind, std::string(1, c), column});
        ++i;
      } else if (c == '\'' || c == '"') {
        const auto close = text_.find(c, i + 1);
        if (close == std::string::npos)
          fail(column, std::string("unterminated quote: the ") + c + " has no closing " + c);
        tokens_.push_back({Tok::Quoted, text_.substr(i + 1, close - i - 1), column});
        i = int(close) + 1;
      } else {
        // A bare run up to the next separator; whether it is a keyword, a label or a number
        // depends on where it stands, so it is judged by the parser.
        int j = i;
        while (j < n && !std::isspace(static_cast<unsigned char>(text_[j])) &&
               std::string_view("()<>'\"").find(text_[j]) == std::string_view::npos)
          ++j;
        tokens_.push_back({Tok::Word, text_.substr(i, j - i), column});
        i = j;
      }
    }
    tokens_.push_back({Tok::End, "", int(text_.size()) + 1});
  }

  const Token& peek() const { return tokens_[pos_]; }
  Token next() { return tokens_[pos_ < tokens_.size() - 1 ? pos_++ : pos_]; }
  std::string keyword(const Token& t) const {
    return t.kind == Tok::Word && isKeyword(t.text) ? lower(t.text) : "";
  }

  static std::string describe(const Token& t) {
    switch (t.kind) {
      case Tok::Word: return (isKeyword(t.text) ? "keyword '" : "'") + t.text + "'";
      case Tok::Quoted: return "the quoted label '" + t.text + "'";
      case Tok::End: return "the end of the rule";
      default: return "'" + t.text + "'";
    }
  }

  // The canonical label of a label token, which the transfer function must define.
  std::string label(const Token& t, const std::string& role) const {
    if (t.kind == Tok::Word) {
      const auto bad = std::find_if_not(t.text.begin(), t.text.end(), isBareChar);
      if (bad != t.text.end())
        fail(t.column + int(bad - t.text.begin()),
             "label '" + t.text + "' contains '" + *bad +
                 "'; quote labels with characters other than letters, digits, '_' and '-' (\"" +
                 t.text + "\")");
    }
    const std::string c = canonicalLabel(t.text);
    if (c.empty()) fail(t.column, "empty label as " + role);
    if (std::binary_search(labels_.begin(), labels_.end(), c)) return c;
    std::string hint = suggestion(c, labels_);
    if (hint.empty()) hint = labelSuggestion(c);
    fail(t.column, "unknown label '" + t.text + "' as " + role + hint +
                       (labels_.empty() ? "; the transfer function has no labelled widgets"
                                        : "; the transfer function has labels: " +
                                              joinNames(labels_)));
  }

  // A label token after a relation: anything else is named, keywords with a hint to quote.
  std::string material(const Token& t, const std::string& relation) const {
    if (t.kind != Tok::Quoted && (t.kind != Tok::Word || isKeyword(t.text)))
      fail(t.column, "expected a label after '" + relation + "', got " + describe(t) +
                         (t.kind == Tok::Word ? " (quote a label spelt like a keyword)" : ""));
    return label(t, "the material after '" + relation + "'");
  }

  double threshold(const Token& op) {
    const Token t = next();
    const std::string want = "a threshold in [0, 1] after '" + op.text + "' (such as 0.2)";
    if (t.kind != Tok::Word) fail(t.column, "expected " + want + ", got " + describe(t));
    const std::string l = lower(t.text);
    if (l.find("nan") != std::string::npos || l.find("inf") != std::string::npos)
      fail(t.column, "threshold '" + t.text + "' is not a finite number; expected " + want);
    if (!isDecimal(t.text))
      fail(t.column, "threshold '" + t.text + "' is not a decimal number; expected " + want);
    const bool minus = t.text[0] == '-';
    const std::size_t from = (t.text[0] == '-' || t.text[0] == '+') ? 1 : 0;
    double v = 0.0;
    const auto r = std::from_chars(t.text.data() + from, t.text.data() + t.text.size(), v,
                                   std::chars_format::fixed);
    // Only overflow can fail here, and a number too large for a double is outside [0, 1] too.
    if (r.ec != std::errc() || v > 1.0 || (minus && v > 0.0))
      fail(t.column, "threshold " + t.text +
                         " is outside [0, 1]; it is the fraction of the neighbourhood the "
                         "material fills");
    return v;  // "-0" reads as +0
  }

  // `context` says what precedes the factor, for messages; `before` is the 'and' or 'or' before
  // it (null: none), where a dangling operator is reported.
  Dnf factor(int depth, const std::string& context, const Token* before) {
    const Token t = peek();
    const std::string k = keyword(t);
    if (t.kind == Tok::End && before)
      fail(before->column, "dangling '" + before->text + "': expected a condition after it");
    if (t.kind == Tok::End || t.kind == Tok::RParen || k == "and" || k == "or")
      fail(t.column, "expected a condition ('near LABEL', 'inside LABEL', 'not ...' or '(') " +
                         context + ", got " + describe(t));
    if (t.kind == Tok::LParen) {
      if (depth >= kMaxNesting)
        fail(t.column, "parentheses nested deeper than " + std::to_string(kMaxNesting) + " levels");
      next();
      Dnf d = expr(depth + 1, "after '('", nullptr);
      const Token& c = peek();
      if (c.kind == Tok::End)
        fail(c.column, "missing ')' to close the '(' at column " + std::to_string(t.column));
      if (c.kind != Tok::RParen)
        fail(c.column, "unexpected " + describe(c) + " inside the '(' at column " +
                           std::to_string(t.column) + "; expected 'and', 'or' or ')'");
      next();
      return d;
    }
    ConditionTerm term;
    if (k == "not") {
      term.negated = true;
      next();
      if (peek().kind == Tok::LParen)
        fail(peek().column,
             "'not' negates one relation, not a parenthesised group; use De Morgan's form: "
             "'not (near a or near b)' is 'not near a and not near b'");
    }
    const Token r = next();
    const std::string rel = keyword(r);
    if (rel != "near" && rel != "inside") {
      const std::string hint =
          r.kind == Tok::Word ? suggestion(lower(r.text), {"near", "inside"}) : "";
      fail(r.column, std::string("expected 'near' or 'inside'") +
                         (term.negated ? " after 'not'" : "") + ", got " + describe(r) + hint);
    }
    term.relation = rel == "near" ? Relation::Near : Relation::Inside;
    const Token m = next();
    term.material = material(m, rel);
    if (term.material == subject_)
      fail(m.column, "the rule conditions '" + subject_ +
                         "' on itself; name another material (a widget cannot be near itself)");
    term.threshold = term.relation == Relation::Near ? kDefaultNearThreshold
                                                     : kDefaultInsideThreshold;
    if (peek().kind == Tok::Greater || peek().kind == Tok::Less) {
      const Token op = next();
      if (op.kind == Tok::Less && term.negated)
        fail(op.column, "use either 'not' or '<', not both: together they negate twice");
      term.threshold = threshold(op);
      term.thresholdGiven = true;
      term.negated = term.negated || op.kind == Tok::Less;
    }
    return {ConditionClause{{term}}};
  }

  Dnf conj(int depth, const std::string& context, const Token* before) {
    Dnf acc = factor(depth, context, before);
    while (keyword(peek()) == "and") {
      const Token andOp = next();
      const int column = andOp.column;
      const Dnf f = factor(depth, "after '" + andOp.text + "'", &andOp);
      if (acc.size() * f.size() > std::size_t(kMaxRuleClauses))
        fail(column, "the rule expands to " + std::to_string(acc.size() * f.size()) +
                         " clauses when 'and' is distributed over 'or', more than the " +
                         std::to_string(kMaxRuleClauses) +
                         " a rule may have; simplify it or split it into several rules");
      Dnf product;
      for (const auto& a : acc)
        for (const auto& b : f) {
          ConditionClause c = a;
          c.terms.insert(c.terms.end(), b.terms.begin(), b.terms.end());
          if (c.terms.size() > std::size_t(kMaxClauseTerms))
            fail(column, "a clause of the rule has " + std::to_string(c.terms.size()) +
                             " terms joined by 'and', more than the " +
                             std::to_string(kMaxClauseTerms) +
                             " a clause may have; simplify it or split it into several rules");
          product.push_back(std::move(c));
        }
      acc = std::move(product);
    }
    return acc;
  }

  Dnf expr(int depth, const std::string& context, const Token* before) {
    Dnf acc = conj(depth, context, before);
    while (keyword(peek()) == "or") {
      const Token orOp = next();
      const int column = orOp.column;
      Dnf d = conj(depth, "after '" + orOp.text + "'", &orOp);
      if (acc.size() + d.size() > std::size_t(kMaxRuleClauses))
        fail(column, "the rule has more than " + std::to_string(kMaxRuleClauses) +
                         " clauses joined by 'or' (once 'and' is distributed over 'or'); "
                         "simplify it or split it into several rules");
      acc.insert(acc.end(), d.begin(), d.end());
    }
    return acc;
  }

  const std::string& text_;
  const std::string& where_;
  std::vector<std::string> labels_;  // canonical, sorted, distinct
  std::string subject_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

std::string formatLabel(const std::string& l) {
  if (!l.empty() && std::all_of(l.begin(), l.end(), isBareChar) && !isKeyword(l)) return l;
  if (l.find('"') == std::string::npos) return "\"" + l + "\"";
  if (l.find('\'') == std::string::npos) return "'" + l + "'";
  throw Error("label " + l + " contains both quote characters, so no spatial rule can name it");
}

std::string formatNumber(double v) {
  char buf[512];  // fixed notation of the smallest subnormal needs 326 characters
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  return std::string(buf, r.ptr);
}

}  // namespace

const char* relationName(Relation r) {
  switch (r) {
    case Relation::Near: return "near";
    case Relation::Inside: return "inside";
  }
  return "?";
}

std::vector<std::string> SpatialRule::materials() const {
  std::set<std::string> s;
  for (const auto& c : clauses)
    for (const auto& t : c.terms) s.insert(t.material);
  return {s.begin(), s.end()};
}

SpatialRule parseSpatialRule(const std::string& text, const std::vector<std::string>& labels,
                             const std::string& where) {
  return Parser(text, labels, where).parse();
}

std::string formatSpatialRule(const SpatialRule& rule) {
  if (rule.subject.empty() || rule.clauses.empty())
    throw Error("spatial rule \"" + rule.text + "\" has no subject or no condition to write");
  std::string s = formatLabel(rule.subject);
  // DNF needs no parentheses: 'and' binds tighter than 'or'.
  for (std::size_t c = 0; c < rule.clauses.size(); ++c) {
    s += c == 0 ? " " : " or ";
    const auto& terms = rule.clauses[c].terms;
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const ConditionTerm& t = terms[i];
      if (i > 0) s += " and ";
      if (t.negated && !t.thresholdGiven) s += "not ";
      s += std::string(relationName(t.relation)) + " " + formatLabel(t.material);
      if (t.thresholdGiven) s += (t.negated ? " < " : " > ") + formatNumber(t.threshold);
    }
  }
  return s;
}

}  // namespace easel
