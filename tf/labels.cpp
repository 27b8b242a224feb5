#include "tf/labels.h"

#include <algorithm>
#include <cctype>

#include "data/suggest.h"

namespace easel {

const std::vector<std::string>& labelVocabulary() {
  static const std::vector<std::string> v = {
      "air",   "lung",    "fat",  "soft-tissue", "muscle", "blood",        "contrast",
      "vessel", "bone",   "calcium", "metal",    "skin",   "brain",        "csf",
      "white-matter", "grey-matter"};
  return v;
}

std::string canonicalLabel(const std::string& label) {
  std::string s;
  for (char c : label) {
    const char l = char(std::tolower(static_cast<unsigned char>(c)));
    s += (l == '_' || l == ' ') ? '-' : l;
  }
  const auto b = s.find_first_not_of('-');
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of('-') - b + 1);
}

bool isVocabularyLabel(const std::string& label) {
  const auto& v = labelVocabulary();
  return std::find(v.begin(), v.end(), canonicalLabel(label)) != v.end();
}

std::string labelSuggestion(const std::string& label) {
  const std::string c = canonicalLabel(label);
  if (c.size() < 3 || isVocabularyLabel(c)) return {};
  return suggestion(c, labelVocabulary());
}

}  // namespace easel
