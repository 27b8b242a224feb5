#pragma once
// Typed, range-checked access to the values of a JsonDocument, every failure a JsonError naming
// the file, line and JSON pointer. Shared by all of Easel's JSON formats so that they word their
// errors alike. A document embedded in another (a transfer function inside a scene) is read
// with `prefix` set to its pointer there, so lines and pointers refer to the outer file.
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "data/json/json_error.h"
#include "data/json/json_locator.h"
#include "data/suggest.h"

namespace easel {

struct NumberRange {
  double lo, hi;
  bool loOpen = false, hiOpen = false;
  bool contains(double v) const {
    return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
  }
  std::string text() const;  // "[0, 1]", "(0, 10000]"
};

class JsonFields {
 public:
  using Json = nlohmann::json;
  JsonFields(std::string source, std::shared_ptr<const JsonLocator> locator,
             std::string prefix = {});

  const std::string& source() const { return source_; }
  const std::shared_ptr<const JsonLocator>& locator() const { return locator_; }
  const std::string& prefix() const { return prefix_; }

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const;
  // "scene.json:12 (/transfer_functions/bone)", for messages raised later (at render time).
  std::string where(const std::string& pointer) const;
  static std::string at(const std::string& pointer, const std::string& key) {
    return JsonLocator::child(pointer, key);
  }
  static std::string at(const std::string& pointer, std::size_t index) {
    return JsonLocator::child(pointer, index);
  }

  void expectObject(const Json& j, const std::string& pointer) const;
  // Unknown keys are errors: a typo silently ignored is a setting silently not applied.
  void checkKeys(const Json& j, const std::string& pointer,
                 const std::vector<std::string>& allowed) const;
  static const Json* member(const Json& j, const char* key);

  double number(const Json& j, const std::string& pointer, const NumberRange& range) const;
  long long integer(const Json& j, const std::string& pointer, long long lo, long long hi) const;
  bool boolean(const Json& j, const std::string& pointer) const;
  std::string string(const Json& j, const std::string& pointer) const;  // non-empty
  std::vector<double> numbers(const Json& j, const std::string& pointer, std::size_t n,
                              const NumberRange& range) const;
  glm::dvec3 vec3(const Json& j, const std::string& pointer, const NumberRange& range) const;

 private:
  std::string full(const std::string& pointer) const { return prefix_ + pointer; }

  std::string source_;
  std::shared_ptr<const JsonLocator> locator_;
  std::string prefix_;
};

// "string \"abc\"", "number 5", "an array of 9", ... for "expected X, got Y".
std::string describeJson(const nlohmann::json& j);
// Shortest round-tripping text of a number, for messages.
std::string formatNumber(double v);

}  // namespace easel
