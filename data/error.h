#pragma once
// Errors at Easel's boundaries. Every message names the input (file, JSON path, GL limit) and
// what is wrong with it, so that a user can act on it without a debugger.
#include <stdexcept>
#include <string>

namespace easel {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file that cannot be read as what it claims to be.
class InputError : public Error {
 public:
  InputError(const std::string& path, const std::string& what)
      : Error(path + ": " + what), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A resource limit (texture size, memory budget, buffer size) would be exceeded.
class LimitError : public Error {
 public:
  using Error::Error;
};

}  // namespace easel
