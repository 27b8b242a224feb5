#include "app/viewer/condition_text.h"

#include <sstream>

#include "tf/spatial_rules.h"

namespace easel {

std::string conditionLines(const SpatialConditions& conditions) {
  std::string text;
  for (const SpatialRule& r : conditions.rules) text += formatSpatialRule(r) + "\n";
  return text;
}

SpatialConditions parseConditionLines(const std::string& text,
                                      const std::vector<std::string>& labels,
                                      SpatialConditions base) {
  base.rules.clear();
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    base.rules.push_back(parseSpatialRule(line, labels, "spatial rule, line " + std::to_string(n)));
  }
  base.validate("spatial conditions");
  return base;
}

}  // namespace easel
