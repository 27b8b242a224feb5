#pragma once
// An error in a JSON file (scene, transfer function, ...): valid JSON that is not a valid
// document, or not valid JSON at all. The message reads
// "scene.json:14: /volumes/0/transform: expected 16 numbers, got 9" (syntax errors:
// "scene.json:3:7: invalid JSON: ..."), so editors and terminals can jump to it.
#include <string>

#include "data/error.h"

namespace easel {

class JsonError : public Error {
 public:
  JsonError(std::string file, int line, std::string pointer, const std::string& what,
            int column = 0);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }  // syntax errors only, else 0
  const std::string& pointer() const { return pointer_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string pointer_;
};

}  // namespace easel
