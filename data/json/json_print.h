#pragma once
// How Easel writes JSON for people to read and diff.
#include <string>

#include <nlohmann/json.hpp>

namespace easel {

// Like dump(2), but an array of scalars stays on one line: a transform reads as 16 numbers,
// not 16 lines. Scalars use nlohmann's dump, whose doubles round-trip exactly. Ends in '\n'.
std::string prettyJson(const nlohmann::json& j);

}  // namespace easel
