#include "data/json/json_print.h"

#include <sstream>

namespace easel {

namespace {
using Json = nlohmann::json;

bool isScalarArray(const Json& j) {
  for (const auto& e : j)
    if (e.is_structured()) return false;
  return true;
}

void print(std::ostringstream& out, const Json& j, int indent) {
  const std::string pad(std::size_t(indent), ' ');
  if (j.is_object() && !j.empty()) {
    out << "{\n";
    bool first = true;
    for (const auto& [key, value] : j.items()) {
      out << (first ? "" : ",\n") << pad << "  " << Json(key).dump() << ": ";
      print(out, value, indent + 2);
      first = false;
    }
    out << "\n" << pad << "}";
  } else if (j.is_array() && !j.empty() && !isScalarArray(j)) {
    out << "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out << (i ? ",\n" : "") << pad << "  ";
      print(out, j[i], indent + 2);
    }
    out << "\n" << pad << "]";
  } else if (j.is_array()) {
    out << "[";
    for (std::size_t i = 0; i < j.size(); ++i) out << (i ? ", " : "") << j[i].dump();
    out << "]";
  } else {
    out << j.dump();
  }
}

}  // namespace

std::string prettyJson(const nlohmann::json& j) {
  std::ostringstream out;
  print(out, j, 0);
  out << "\n";
  return out.str();
}

}  // namespace easel
