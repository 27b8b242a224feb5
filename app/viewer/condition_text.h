#pragma once
// The spatial conditions as the viewer's panel edits them (issue 9 part 4, docs/spatial-
// conditions.md): one rule per line of text ("air near blood > 0.2"), parsed against the
// function's labels, GL- and ImGui-free.
#include <string>

#include "tf/spatial_conditions.h"

namespace easel {

// The rules of `conditions`, one per line (formatSpatialRule).
std::string conditionLines(const SpatialConditions& conditions);

// `base` with its rules replaced by the text's (blank lines skipped; "" clears them). Throws
// easel::Error naming the line, the column and what is wrong (parseSpatialRule), or what the
// conditions break (SpatialConditions::validate: too many rules or materials, two rules for one
// subject).
SpatialConditions parseConditionLines(const std::string& text,
                                      const std::vector<std::string>& labels,
                                      SpatialConditions base);

}  // namespace easel
