#pragma once
// Small text helpers shared by the hand-written header parsers (NRRD, MetaImage, legacy VTK).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace easel::io {

std::string trim(const std::string& s);
std::string lower(std::string s);
std::vector<std::string> words(const std::string& s);
// The whole (trimmed) string as one number; false for empty or trailing garbage.
bool parseDouble(const std::string& s, double& out);
// A count written as decimal digits only (no sign, space or exponent), at most 18 of them so
// that it fits any signed 64-bit field; nullopt otherwise.
std::optional<std::uint64_t> parseCount(const std::string& s);
// Whitespace-separated numbers; false if any word is not entirely a number.
bool parseNumbers(const std::string& s, std::vector<double>& out);
// Whether a line holds a control character other than a tab (a NUL, a vertical tab, DEL): text
// formats whose readers split at spaces and tabs only cannot hold one.
bool holdsControlCharacter(const std::string& line);

}  // namespace easel::io
