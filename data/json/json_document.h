#pragma once
// A parsed JSON text with the line of every value, for documents whose errors must name a line.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "data/json/json_error.h"
#include "data/json/json_locator.h"

namespace easel {

struct JsonDocument {
  nlohmann::json root;
  std::shared_ptr<const JsonLocator> locator;
  std::string source;  // the file name used in messages
};

// Parses `text`; a syntax error, a number out of range for a double, nesting deeper than
// JsonLocator::kMaxDepth or a duplicate key throw JsonError with the line (and column).
JsonDocument parseJsonDocument(const std::string& text, const std::string& sourceName);

// Reads a whole text file of at most `maxBytes` (InputError naming the file when it is missing,
// a directory, unreadable or too large; `what` names the kind of file: "scene").
std::string readTextFile(const std::string& path, std::uintmax_t maxBytes, const std::string& what);

}  // namespace easel
