#include "tf/spatial_conditions_json.h"

#include "data/error.h"

namespace easel {

using Json = nlohmann::json;

SpatialConditions readSpatialConditions(const Json& j, const JsonFields& f,
                                        const std::string& pointer,
                                        const std::vector<std::string>& labels) {
  f.expectObject(j, pointer);
  f.checkKeys(j, pointer,
              {"rules", "mode", "min_opacity", "and", "ramp_width", "block_size", "overlap"});
  SpatialConditions c;
  const Json* rules = JsonFields::member(j, "rules");
  const std::string rp = f.at(pointer, "rules");
  if (!rules || !rules->is_array() || rules->empty())
    f.fail(rules ? rp : pointer,
           rules ? "expected a non-empty array of rule strings, got " + describeJson(*rules)
                 : "missing 'rules' (e.g. [\"air near blood\"])");
  for (std::size_t i = 0; i < rules->size(); ++i) {
    const std::string p = f.at(rp, i);
    const std::string text = f.string((*rules)[i], p);
    try {
      c.rules.push_back(parseSpatialRule(text, labels, "rule"));
    } catch (const Error& e) {
      f.fail(p, e.what());
    }
  }
  if (const Json* m = JsonFields::member(j, "mode")) {
    const std::string p = f.at(pointer, "mode");
    const std::string s = f.string(*m, p);
    if (!deEmphasisFromName(s, &c.mode))
      f.fail(p, "unknown mode '" + s + "'" + suggestion(s, {"opacity", "saturation", "both"}) +
                    " (known: opacity, saturation, both)");
  }
  if (const Json* v = JsonFields::member(j, "min_opacity"))
    c.minOpacity = f.number(*v, f.at(pointer, "min_opacity"), {0.0, 1.0});
  if (const Json* a = JsonFields::member(j, "and")) {
    const std::string p = f.at(pointer, "and");
    const std::string s = f.string(*a, p);
    if (!conditionAndFromName(s, &c.conjunction))
      f.fail(p, "unknown combination '" + s + "' for 'and' (known: min, product)");
  }
  if (const Json* v = JsonFields::member(j, "ramp_width"))
    c.rampWidth = f.number(*v, f.at(pointer, "ramp_width"), {0.0, 1.0});
  if (const Json* v = JsonFields::member(j, "block_size")) {
    const std::string p = f.at(pointer, "block_size");
    c.nmd.blockSize = int(f.integer(*v, p, kMinNmdBlock, kMaxNmdBlock));
    if (c.nmd.blockSize % 2 != 0)
      f.fail(p,
             "block size must be even (half-overlapping blocks are centred every "
             "block_size / 2 voxels), got " +
                 std::to_string(c.nmd.blockSize));
  }
  if (const Json* v = JsonFields::member(j, "overlap"))
    c.nmd.overlap = f.boolean(*v, f.at(pointer, "overlap"));
  try {
    c.validate("spatial conditions");
  } catch (const Error& e) {
    f.fail(pointer, e.what());
  }
  return c;
}

Json spatialConditionsJson(const SpatialConditions& c) {
  Json j;
  Json rules = Json::array();
  for (const SpatialRule& r : c.rules) rules.push_back(r.text);  // as the user wrote it
  j["rules"] = rules;
  j["mode"] = deEmphasisName(c.mode);
  j["min_opacity"] = c.minOpacity;
  j["and"] = conditionAndName(c.conjunction);
  j["ramp_width"] = c.rampWidth;
  j["block_size"] = c.nmd.blockSize;
  j["overlap"] = c.nmd.overlap;
  return j;
}

}  // namespace easel
