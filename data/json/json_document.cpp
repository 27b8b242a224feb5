#include "data/json/json_document.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace easel {

namespace {
using Json = nlohmann::json;

// nlohmann reports the byte of a syntax error; editors want line:column.
std::pair<int, int> lineColumn(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  int line = 1;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < end; ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return {line, int(end - lineStart + 1)};
}

// Line of the first occurrence of `token` outside strings (for errors nlohmann gives no
// position for, such as a number too large for a double).
int lineOfToken(const std::string& text, const std::string& token) {
  int line = 1;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (text.compare(i, token.size(), token) == 0) {
      return line;
    }
  }
  return 1;
}

// What follows "[json.exception.parse_error.101] parse error at line 3, column 5: ".
std::string syntaxDetail(const std::string& what) {
  const std::size_t column = what.find("column ");
  const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}
}  // namespace

JsonDocument parseJsonDocument(const std::string& text, const std::string& sourceName) {
  JsonDocument doc;
  doc.source = sourceName;
  try {
    doc.root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    const auto [line, column] = lineColumn(text, e.byte);
    throw JsonError(sourceName, line, "", "invalid JSON: " + syntaxDetail(e.what()), column);
  } catch (const Json::out_of_range& e) {
    // "number overflow parsing '1e400'": find the literal to name a line.
    const std::string what = e.what();
    const std::size_t q = what.find('\'');
    const std::string token =
        q == std::string::npos ? std::string() : what.substr(q + 1, what.rfind('\'') - q - 1);
    throw JsonError(sourceName, token.empty() ? 1 : lineOfToken(text, token), "",
                    "number " + token + " is out of range for a double");
  }
  auto locator = std::make_shared<JsonLocator>(text);
  if (locator->tooDeepLine() != 0)
    throw JsonError(sourceName, locator->tooDeepLine(), "",
                    "JSON nests deeper than " + std::to_string(JsonLocator::kMaxDepth) +
                        " levels; no document here needs that");
  if (!locator->duplicateKeys().empty()) {
    const auto& d = locator->duplicateKeys().front();
    throw JsonError(sourceName, d.line, d.pointer,
                    "duplicate key (an earlier value would be silently dropped)");
  }
  doc.locator = std::move(locator);
  return doc;
}

std::string readTextFile(const std::string& path, std::uintmax_t maxBytes,
                         const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "is a directory, not a " + what + " file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "cannot read " + what + " file: " + ec.message());
  if (size > maxBytes)
    throw InputError(path, "is " + std::to_string(size) + " bytes; a " + what +
                               " file is small JSON (limit " + std::to_string(maxBytes >> 20) +
                               " MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open " + what + " file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "read error");
  return text.str();
}

namespace {
std::string composeMessage(const std::string& file, int line, int column,
                           const std::string& pointer, const std::string& what) {
  std::string m = file + ":" + std::to_string(line);
  if (column > 0) m += ":" + std::to_string(column);
  m += ": ";
  if (!pointer.empty()) m += pointer + ": ";
  return m + what;
}
}  // namespace

JsonError::JsonError(std::string file, int line, std::string pointer, const std::string& what,
                     int column)
    : Error(composeMessage(file, line, column, pointer, what)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      pointer_(std::move(pointer)) {}

}  // namespace easel
