#pragma once
// The message of the easel::Error that `f` throws, or "(no error)": tests compare messages whole,
// since the wording is the user interface of a bad input.
#include <functional>
#include <string>

#include "data/error.h"

namespace easel::test {

inline std::string errorMessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// The same for errors about a file, which must be easel::InputError (it carries the path):
// another Error comes back prefixed "(not an InputError) ", so that comparisons fail.
inline std::string inputErrorMessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const Error& e) {
    return std::string("(not an InputError) ") + e.what();
  }
  return "(no error)";
}

}  // namespace easel::test
