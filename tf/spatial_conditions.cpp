#include "tf/spatial_conditions.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "data/enum_names.h"
#include "data/error.h"

namespace easel {

const char* conditionAndName(ConditionAnd a) { return a == ConditionAnd::Min ? "min" : "product"; }

bool conditionAndFromName(const std::string& name, ConditionAnd* out) {
  const auto a = enumFromName(name, {ConditionAnd::Min, ConditionAnd::Product}, conditionAndName);
  if (a) *out = *a;
  return a.has_value();
}

std::vector<std::string> SpatialConditions::materials() const {
  std::set<std::string> all;
  for (const SpatialRule& r : rules)
    for (const std::string& m : r.materials()) all.insert(m);
  return {all.begin(), all.end()};
}

void SpatialConditions::validate(const std::string& where) const {
  std::set<std::string> subjects;
  for (const SpatialRule& r : rules)
    if (!subjects.insert(r.subject).second)
      throw Error(where + ": two rules condition '" + r.subject +
                  "'; write them as one rule joined by 'and' or 'or'");
  if (rules.size() > std::size_t(kMaxConditionRules))
    throw Error(where + ": " + std::to_string(rules.size()) + " rules, at most " +
                std::to_string(kMaxConditionRules) + " (one per conditioned label) are supported");
  const std::vector<std::string> m = materials();
  if (m.size() > std::size_t(kMaxConditionMaterials)) {
    std::string list;
    for (const auto& s : m) list += (list.empty() ? "" : ", ") + s;
    throw Error(where + ": the rules reference " + std::to_string(m.size()) + " materials (" +
                list + "); at most " + std::to_string(kMaxConditionMaterials) +
                " fit the neighbourhood meta-data of one frame");
  }
  if (nmd.blockSize < kMinNmdBlock || nmd.blockSize > kMaxNmdBlock || nmd.blockSize % 2 != 0)
    throw Error(where + ": block size " + std::to_string(nmd.blockSize) +
                " must be even and within [" + std::to_string(kMinNmdBlock) + ", " +
                std::to_string(kMaxNmdBlock) + "] voxels");
  if (!(minOpacity >= 0.0 && minOpacity <= 1.0))
    throw Error(where + ": min_opacity must be within [0, 1]");
  if (!(rampWidth >= 0.0 && rampWidth <= 1.0))
    throw Error(where + ": ramp_width must be within [0, 1]");
}

}  // namespace easel
