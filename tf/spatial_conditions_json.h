#pragma once
// The "spatial_conditions" block of a TF document (docs/spatial-conditions.md):
//   "spatial_conditions": {"rules": ["air near blood > 0.2"], "mode": "opacity",
//                          "min_opacity": 0.1, "and": "min", "ramp_width": 0.1,
//                          "block_size": 8, "overlap": true}
// Every key but "rules" is optional; faults are JsonErrors naming the file, line and key.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "data/json/json_fields.h"
#include "tf/spatial_conditions.h"

namespace easel {

// `labels`: the function's labels, which the rules' subjects and materials must be among.
SpatialConditions readSpatialConditions(const nlohmann::json& j, const JsonFields& fields,
                                        const std::string& pointer,
                                        const std::vector<std::string>& labels);
nlohmann::json spatialConditionsJson(const SpatialConditions& c);

}  // namespace easel
