#include "data/json/json_fields.h"

#include "data/suggest.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace easel {

namespace {
using Json = nlohmann::json;

}  // namespace

std::string formatNumber(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string describeJson(const Json& j) {
  switch (j.type()) {
    case Json::value_t::string: {
      std::string s = j.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "string \"" + s + "\"";
    }
    case Json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case Json::value_t::null: return "null";
    case Json::value_t::array: return "an array of " + std::to_string(j.size());
    case Json::value_t::object: return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "number " + j.dump();
    default: return j.type_name();
  }
}

std::string NumberRange::text() const {
  return std::string(loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
         (hiOpen ? ")" : "]");
}

JsonFields::JsonFields(std::string source, std::shared_ptr<const JsonLocator> locator,
                       std::string prefix)
    : source_(std::move(source)), locator_(std::move(locator)), prefix_(std::move(prefix)) {}

void JsonFields::fail(const std::string& pointer, const std::string& what) const {
  throw JsonError(source_, locator_ ? locator_->line(full(pointer)) : 1, full(pointer), what);
}

std::string JsonFields::where(const std::string& pointer) const {
  const std::string p = full(pointer);
  return source_ + ":" + std::to_string(locator_ ? locator_->line(p) : 1) + " (" +
         (p.empty() ? "/" : p) + ")";
}

void JsonFields::expectObject(const Json& j, const std::string& pointer) const {
  if (!j.is_object()) fail(pointer, "expected an object, got " + describeJson(j));
}

void JsonFields::checkKeys(const Json& j, const std::string& pointer,
                           const std::vector<std::string>& allowed) const {
  expectObject(j, pointer);
  for (const auto& [key, value] : j.items())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      fail(at(pointer, key), "unknown key '" + key + "'" + suggestion(key, allowed) +
                                 " (valid here: " + joinNames(allowed) + ")");
}

const JsonFields::Json* JsonFields::member(const Json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

double JsonFields::number(const Json& j, const std::string& pointer, const NumberRange& range) const {
  if (!j.is_number()) fail(pointer, "expected a number, got " + describeJson(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(pointer, "expected a finite number, got " + j.dump());
  if (!range.contains(v)) fail(pointer, "must be in " + range.text() + ", got " + formatNumber(v));
  return v;
}
long long JsonFields::integer(const Json& j, const std::string& pointer, long long lo, long long hi) const {
  if (!j.is_number()) fail(pointer, "expected an integer, got " + describeJson(j));
  const double v = j.get<double>();
  if (!j.is_number_integer() && !(std::isfinite(v) && v == std::floor(v)))
    fail(pointer, "expected an integer, got " + j.dump());
  if (v < double(lo) || v > double(hi))
    fail(pointer,
         "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + j.dump());
  return j.is_number_integer() ? j.get<long long>() : (long long)v;
}
bool JsonFields::boolean(const Json& j, const std::string& pointer) const {
  if (!j.is_boolean()) fail(pointer, "expected true or false, got " + describeJson(j));
  return j.get<bool>();
}
std::string JsonFields::string(const Json& j, const std::string& pointer) const {
  if (!j.is_string()) fail(pointer, "expected a string, got " + describeJson(j));
  std::string s = j.get<std::string>();
  if (s.empty()) fail(pointer, "must not be empty");
  return s;
}
std::vector<double> JsonFields::numbers(const Json& j, const std::string& pointer, std::size_t n,
                            const NumberRange& range) const {
  if (!j.is_array())
    fail(pointer, "expected an array of " + std::to_string(n) + " numbers, got " + describeJson(j));
  if (j.size() != n)
    fail(pointer, "expected " + std::to_string(n) + " numbers, got " + std::to_string(j.size()));
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i)
    v.push_back(number(j[i], at(pointer, i), range));
  return v;
}
glm::dvec3 JsonFields::vec3(const Json& j, const std::string& pointer,
                             const NumberRange& range) const {
  const auto v = numbers(j, pointer, 3, range);
  return {v[0], v[1], v[2]};
}

}  // namespace easel
