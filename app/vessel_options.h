#pragma once
// --vessel-widget and its settings: local vessel shifts (classify/vessel_shift.h) given on the
// command line of `render`, `view` and `tune-vessels`, over the scene's "vessel_shift" block.
#include <optional>
#include <string>

#include "data/scene/scene.h"
#include "renderer/frame_setup.h"

namespace CLI {
class App;
}

namespace easel::app {

struct VesselOptions {
  std::string widget;              // turns shifts on for the drawn volume
  std::optional<double> strength;  // k in [0, 1]
  bool colourByShift = false;
  std::string field;  // a field file from `easel tune-vessels`
  bool noCache = false;
  std::optional<double> maxDiameter;  // mm
  bool given() const {
    return !widget.empty() || strength || colourByShift || !field.empty() || noCache || maxDiameter;
  }
};

void addVesselOptions(CLI::App& cmd, VesselOptions& o);
// Applies them to the scene's first visible volume; easel::Error naming the option when the
// volume has no vessel widget named (neither in the scene nor by --vessel-widget).
void applyVesselOptions(const VesselOptions& o, Scene& scene);
// For --explain: where the frame's shift field came from and what tuning it took.
void printVesselShift(const Frame& frame);
// Progress on stderr for tuning: one line per stage and per tenth.
Progress stderrProgress();

}  // namespace easel::app
