// Scene JSON (data/scene/scene_parse.cpp): parse, and what parses must write back and re-parse
// to the same scene (sceneToJson / sceneDifference), as saveScene relies on.
#include "data/scene/scene.h"
#include "tests/fuzz/fuzz_input.h"
#include "tf/presets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace easel;
  static const std::vector<std::string> presets = presetNames();
  Scene scene;
  try {
    scene = parseScene(fuzz::text(data, size), "/fuzz/scene.json", presets);
  } catch (const Error&) {
    return 0;
  }
  const Scene back = parseScene(sceneToJson(scene, "/fuzz"), "/fuzz/scene.json", presets);
  fuzz::require(sceneDifference(scene, back).empty(), "a parsed scene round-trips");
  return 0;
}
