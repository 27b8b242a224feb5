// Spatial rule expressions (tf/spatial_rules.cpp): parse; a parsed rule formats to text that
// parses to the same rule, and formatting that again gives the same text (the documented fixed
// point).
#include "tests/fuzz/fuzz_input.h"
#include "tf/spatial_rules.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace easel;
  static const std::vector<std::string> labels = {"air",      "blood", "bone",    "soft-tissue",
                                                  "contrast", "lung",  "My Label"};
  SpatialRule rule;
  try {
    rule = parseSpatialRule(fuzz::text(data, size), labels, "fuzz");
  } catch (const Error&) {
    return 0;
  }
  std::string once;
  try {
    once = formatSpatialRule(rule);
  } catch (const Error&) {
    return 0;  // a label no rule text can spell: refused with a message
  }
  const std::string twice = formatSpatialRule(parseSpatialRule(once, labels, "formatted"));
  fuzz::require(once == twice, "formatSpatialRule is a fixed point");
  return 0;
}
