#include "data/json/json_locator.h"

#include <cstdint>
#include <set>

namespace easel {

namespace {
void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += char(0xE0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xF0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3F));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  }
}

std::uint32_t hex4(std::string_view s) {
  std::uint32_t v = 0;
  for (char c : s) {
    v <<= 4;
    if (c >= '0' && c <= '9')
      v |= std::uint32_t(c - '0');
    else if (c >= 'a' && c <= 'f')
      v |= std::uint32_t(c - 'a' + 10);
    else if (c >= 'A' && c <= 'F')
      v |= std::uint32_t(c - 'A' + 10);
  }
  return v;
}
}  // namespace

JsonLocator::JsonLocator(std::string_view text) : text_(text) {
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // the parser skips a UTF-8 BOM too
  skipSpace();
  value("", 0);
}

std::string JsonLocator::child(const std::string& pointer, const std::string& key) {
  std::string out = pointer + "/";
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string JsonLocator::child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

int JsonLocator::line(const std::string& pointer) const {
  std::string p = pointer;
  for (;;) {
    if (auto it = lines_.find(p); it != lines_.end()) return it->second;
    if (p.empty()) return 1;
    p.erase(p.rfind('/'));
  }
}

void JsonLocator::skipSpace() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n')
      ++line_;
    else if (c != ' ' && c != '\t' && c != '\r')
      return;
    ++pos_;
  }
}

std::string JsonLocator::string() {
  std::string out;
  ++pos_;  // opening quote
  while (pos_ < text_.size() && text_[pos_] != '"') {
    const char c = text_[pos_++];
    if (c != '\\') {
      out += c;
      continue;
    }
    const char e = pos_ < text_.size() ? text_[pos_++] : '\0';
    switch (e) {
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 't': out += '\t'; break;
      case 'u': {
        std::uint32_t cp = hex4(text_.substr(pos_, 4));
        pos_ += 4;
        // A high surrogate followed by \uDC00-DFFF encodes one code point beyond the BMP.
        if (cp >= 0xD800 && cp <= 0xDBFF && text_.substr(pos_, 2) == "\\u") {
          const std::uint32_t lo = hex4(text_.substr(pos_ + 2, 4));
          if (lo >= 0xDC00 && lo <= 0xDFFF) {
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            pos_ += 6;
          }
        }
        appendUtf8(out, cp);
        break;
      }
      default: out += e;  // \" \\ \/
    }
  }
  ++pos_;  // closing quote
  return out;
}

void JsonLocator::skipValue() {
  int open = 0;
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '"') {
      string();
      if (open == 0) return;
      continue;
    }
    if (open == 0 && (c == ',' || c == ']' || c == '}')) return;  // end of a scalar
    if (c == '\n') ++line_;
    if (c == '[' || c == '{') ++open;
    if ((c == ']' || c == '}') && --open == 0) {
      ++pos_;
      return;
    }
    ++pos_;
  }
}

void JsonLocator::value(const std::string& pointer, int depth) {
  lines_.emplace(pointer, line_);
  if (depth >= kMaxDepth) {
    if (tooDeepLine_ == 0) tooDeepLine_ = line_;
    skipValue();
    return;
  }
  if (pos_ >= text_.size()) return;
  const char c = text_[pos_];
  if (c == '{') {
    ++pos_;
    std::set<std::string> seen;
    for (;;) {
      skipSpace();
      if (pos_ >= text_.size() || text_[pos_] == '}') break;
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      const int keyLine = line_;
      const std::string key = string();
      const std::string member = child(pointer, key);
      skipSpace();
      ++pos_;  // ':'
      skipSpace();
      if (!seen.insert(key).second) duplicates_.push_back({member, keyLine});
      value(member, depth + 1);
    }
    ++pos_;
  } else if (c == '[') {
    ++pos_;
    std::size_t index = 0;
    for (;;) {
      skipSpace();
      if (pos_ >= text_.size() || text_[pos_] == ']') break;
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      value(child(pointer, index++), depth + 1);
    }
    ++pos_;
  } else if (c == '"') {
    string();
  } else {
    // number, true, false, null
    while (pos_ < text_.size()) {
      const char d = text_[pos_];
      if (d == ',' || d == ']' || d == '}' || d == ' ' || d == '\t' || d == '\r' || d == '\n')
        break;
      ++pos_;
    }
  }
}

}  // namespace easel
