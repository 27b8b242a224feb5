#include "app/condition_options.h"

#include <CLI/CLI.hpp>

#include "data/error.h"
#include "fusion/render/fused_frame.h"

namespace easel::app {

void addConditionOptions(CLI::App& cmd, ConditionOptions& o) {
  cmd.add_option("--rule", o.rules,
                 "Spatial condition on a labelled widget, e.g. \"air near blood > 0.2\" "
                 "(repeatable; replaces the TF's rules; docs/spatial-conditions.md)");
  cmd.add_option("--rule-mode", o.mode,
                 "How unmet conditions de-emphasise: opacity, saturation, both")
      ->check(CLI::IsMember({"opacity", "saturation", "both"}));
  cmd.add_option("--min-opacity", o.minOpacity,
                 "Opacity kept where a condition is unmet (0..1; default 0)");
  cmd.add_option("--nmd-block", o.blockSize,
                 "Neighbourhood meta-data block edge in voxels (even, 4..16; default 8)");
  cmd.add_flag("--no-overlap", o.noOverlap, "NMD blocks without half overlap");
}

void refuseConditionOptionsForFusion(const ConditionOptions& o, const Scene& scene) {
  if (o.given() && needsFusion(scene))
    throw Error("--rule conditions the single-volume renderer's function; this scene is drawn by "
                "the fused renderer, which does not take spatial conditions");
}

void applyConditionOptions(const ConditionOptions& o, TransferFunction& tf) {
  if (!o.given()) return;
  SpatialConditions c = tf.conditions;
  if (!o.rules.empty()) {
    c.rules.clear();
    for (const std::string& text : o.rules)
      c.rules.push_back(parseSpatialRule(text, tf.labels(), "--rule"));
  }
  if (c.rules.empty())
    throw Error(
        "--rule-mode, --min-opacity, --nmd-block and --no-overlap set spatial "
        "conditions, but the transfer function has no rules (give --rule)");
  if (!o.mode.empty()) deEmphasisFromName(o.mode, &c.mode);
  if (o.minOpacity) c.minOpacity = *o.minOpacity;
  if (o.blockSize) c.nmd.blockSize = *o.blockSize;
  if (o.noOverlap) c.nmd.overlap = false;
  c.validate("the command line's spatial conditions");
  tf.conditions = std::move(c);
}

}  // namespace easel::app
