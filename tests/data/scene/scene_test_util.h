#pragma once
#include <string>

namespace easel::test {

// 1-based line of the first occurrence of `needle` in `text` (0 if absent): tests name the
// expected error line by the text it is on, not by a number that breaks when the text changes.
inline int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

}  // namespace easel::test
