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

}  // namespace easel::test
