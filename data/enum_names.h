#pragma once
// Enumerations that files name in words ("trilinear", "pre-integrated"): the reverse lookup of
// a name function over the enum's values, written once.
#include <initializer_list>
#include <optional>
#include <string>

namespace easel {

template <class E>
std::optional<E> enumFromName(const std::string& name, std::initializer_list<E> values,
                              const char* (*nameOf)(E)) {
  for (E v : values)
    if (name == nameOf(v)) return v;
  return std::nullopt;
}

}  // namespace easel
