#pragma once
// --rule and its settings: spatial conditions given on the command line, for the volume's
// function (they replace the rules its TF file has; the settings override the file's).
#include <optional>
#include <string>
#include <vector>

#include "renderer/frame_setup.h"

namespace CLI {
class App;
}

namespace easel::app {

struct ConditionOptions {
  std::vector<std::string> rules;
  std::string mode;
  std::optional<double> minOpacity;
  std::optional<int> blockSize;
  bool noOverlap = false;
  bool given() const {
    return !rules.empty() || !mode.empty() || minOpacity || blockSize || noOverlap;
  }
};

void addConditionOptions(CLI::App& cmd, ConditionOptions& o);
// Applies them to the frame's function and recomputes its NMD; easel::Error naming the option.
void applyConditionOptions(const ConditionOptions& o, Frame& frame);

}  // namespace easel::app
