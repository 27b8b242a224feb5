#pragma once
// Wording helpers for messages that list valid names.
#include <string>
#include <vector>

namespace easel {

// " (did you mean 'x'?)" for a near miss (at most two edits), else "".
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates);
std::string joinNames(const std::vector<std::string>& names);  // "a, b, c"

}  // namespace easel
