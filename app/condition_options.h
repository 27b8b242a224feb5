#pragma once
// --rule and its settings: spatial conditions given on the command line, for the volume's
// function (they replace the rules its TF file has; the settings override the file's).
#include <optional>
#include <string>
#include <vector>

#include "data/scene/scene.h"
#include "tf/transfer_function.h"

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
// The options condition the single-volume renderer's function: refused (easel::Error) for a
// scene the fused renderer draws, before anything is loaded.
void refuseConditionOptionsForFusion(const ConditionOptions& o, const Scene& scene);
// Applies them to the function (a FunctionAdjustment for prepareFrame, so the NMD is computed
// for the final rules only); easel::Error naming the option.
void applyConditionOptions(const ConditionOptions& o, TransferFunction& tf);

}  // namespace easel::app
