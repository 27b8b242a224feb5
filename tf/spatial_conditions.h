#pragma once
// The spatial conditions of a transfer function (docs/spatial-conditions.md): rules such as
// "air near blood" (tf/spatial_rules.h) that condition the widgets of one label on the presence
// of other labelled materials around the sample, read from Neighbourhood Meta-Data (NMD,
// classify/nmd.h), and how a condition de-emphasises what it does not select. Part of the
// function, so a TF file carries its rules and the NMD parameters they were tuned with.
#include <string>
#include <vector>

#include "data/deemphasis.h"
#include "tf/spatial_rules.h"

namespace easel {

// A widget's sample is de-emphasised where its condition c in [0, 1] is not met, by
// data/deemphasis.h's forms: the opacity scaled by mix(minOpacity, 1, c) (context stays visible
// at minOpacity), and/or the colour moved towards its grey.

// How `and` combines its terms' factors: the minimum (default: a clause is as satisfied as its
// least satisfied term) or the product (partial satisfaction of several terms compounds).
enum class ConditionAnd { Min, Product };
const char* conditionAndName(ConditionAnd a);  // "min", "product"
bool conditionAndFromName(const std::string& name, ConditionAnd* out);

// One RGBA8 texture holds the NMD of every material a frame's rules reference, and a sample
// evaluates every rule before the widget loop; past these the shaders would need more of both.
inline constexpr int kMaxConditionMaterials = 4;
inline constexpr int kMaxConditionRules = 4;
inline constexpr int kMinNmdBlock = 4;
inline constexpr int kMaxNmdBlock = 16;

// The neighbourhoods NMD averages over: cubes of blockSize^3 voxels, centred every blockSize
// voxels, or every blockSize / 2 with `overlap` (half-overlapping blocks, twice as many per
// axis). blockSize is even so that half overlap has an integer stride.
struct NmdOptions {
  int blockSize = 8;
  bool overlap = true;
  int stride() const { return overlap ? blockSize / 2 : blockSize; }
  friend bool operator==(const NmdOptions&, const NmdOptions&) = default;
};

struct SpatialConditions {
  std::vector<SpatialRule> rules;  // at most one per subject label
  DeEmphasis mode = DeEmphasis::Opacity;
  // [0, 1]. 0 by default: a condition selects; raise it to keep the context faintly visible
  // (0.1 of a large context, such as the air around a body, already outweighs what is selected).
  double minOpacity = 0.0;
  ConditionAnd conjunction = ConditionAnd::Min;
  // Width (in NMD fraction) of the smooth ramp each term rises over, centred on its threshold.
  double rampWidth = 0.1;
  NmdOptions nmd;

  bool empty() const { return rules.empty(); }
  // Distinct materials the rules reference, sorted: the NMD channels, in this order.
  std::vector<std::string> materials() const;
  // Throws easel::Error naming `where`: more materials or rules than the limits, two rules for
  // one subject, a block size outside [4, 16] or odd, minOpacity or rampWidth outside [0, 1].
  void validate(const std::string& where) const;

  friend bool operator==(const SpatialConditions&, const SpatialConditions&) = default;
};

}  // namespace easel
