#pragma once
// Where each value of a JSON text starts, by JSON pointer (RFC 6901), so that errors found after
// parsing can name a line. nlohmann-json reports positions for syntax errors only; a parser
// library should really record them for every value (as its 3.12 "diagnostic positions" later
// began to), so this is a small second walk over text the library has already accepted.
// No nlohmann header here: the walk is independent of it.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace easel {

class JsonLocator {
 public:
  // `text` must be valid JSON (parse it first). Values nested deeper than kMaxDepth are
  // skipped without recursion (no scene needs them, and they could exhaust the stack).
  explicit JsonLocator(std::string_view text);

  static constexpr int kMaxDepth = 64;
  // Line of the first value nested kMaxDepth deep, or 0.
  int tooDeepLine() const { return tooDeepLine_; }

  // 1-based line where the value at `pointer` starts; an unknown pointer falls back to its
  // nearest existing ancestor (the root is "").
  int line(const std::string& pointer) const;
  // Object members whose key repeats an earlier key of the same object, in text order, with
  // the line of the repeat. JSON leaves duplicates undefined and the parser keeps one silently.
  struct Duplicate {
    std::string pointer;
    int line;
  };
  const std::vector<Duplicate>& duplicateKeys() const { return duplicates_; }

  // "/a/b" + "x" -> "/a/b/x", escaping '~' and '/' as RFC 6901 requires.
  static std::string child(const std::string& pointer, const std::string& key);
  static std::string child(const std::string& pointer, std::size_t index);

 private:
  void skipSpace();
  void value(const std::string& pointer, int depth);
  void skipValue();
  std::string string();  // decoded, the cursor on the opening quote

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int tooDeepLine_ = 0;
  std::map<std::string, int> lines_;
  std::vector<Duplicate> duplicates_;
};

}  // namespace easel
