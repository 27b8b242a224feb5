#include "renderer/raycast/shader_key.h"

#include <cctype>

#include "renderer/render_job.h"

namespace easel {

std::map<std::string, std::string> ShaderKey::defines() const {
  std::map<std::string, std::string> d;
  switch (kernel) {
    case Kernel::Nearest: d["KERNEL_NEAREST"] = "1"; break;
    case Kernel::Trilinear: d["KERNEL_TRILINEAR"] = "1"; break;
    case Kernel::TricubicBSpline: d["KERNEL_TRICUBIC"] = "1"; break;
  }
  switch (tfSource) {
    case TfSource::Table1D: d["TF_TABLE_1D"] = "1"; break;
    case TfSource::Table2D: d["TF_TABLE_2D"] = "1"; break;
    case TfSource::Analytic:
      d["TF_ANALYTIC"] = "1";
      for (int s = 0; s < 8; ++s)
        if (widgetShapes & (1u << s)) {
          std::string n = shapeName(WidgetShape(s));
          for (char& c : n) c = char(std::toupper(static_cast<unsigned char>(c)));
          d["WIDGET_" + n] = "1";
        }
      break;
    case TfSource::GroupTables: d["TF_GROUP_TABLES"] = "1"; break;
    case TfSource::FeatureTables:
      d["BOUNDARY_AWARE"] = "1";
      d["BA_FEATURES"] = std::to_string(boundaryFeatures);
      if (wideTent) d["BA_WIDE_TENT"] = "1";
      if (wideFootprint4) d["BA_FOOTPRINT_4"] = "1";
      break;
    case TfSource::ShiftTables:
      d["TF_SHIFT_TABLES"] = "1";
      if (shiftColour) d["SHIFT_COLOUR"] = "1";
      break;
  }
  if (additive) d["TF_COMBINE_ADDITIVE"] = "1";
  if (conditionRules > 0) {
    d["SPATIAL_CONDITIONS"] = "1";
    d["CONDITION_RULES"] = std::to_string(conditionRules);
    d["NMD_CHANNELS"] = std::to_string(nmdChannels);
    if (deEmphasis != DeEmphasis::Saturation) d["DEEMPHASIS_OPACITY"] = "1";
    if (deEmphasis != DeEmphasis::Opacity) d["DEEMPHASIS_SATURATION"] = "1";
    if (conditionProduct) d["CONDITION_AND_PRODUCT"] = "1";
  }
  if (roi) {
    d["ROI_DISTANCE"] = "1";
    if (roiDeEmphasis != DeEmphasis::Saturation) d["ROI_OPACITY"] = "1";
    if (roiDeEmphasis != DeEmphasis::Opacity) d["ROI_SATURATION"] = "1";
  }
  if (classification == Classification::Pre) d["CLASSIFY_PRE"] = "1";
  if (classification == Classification::PreIntegrated) d["CLASSIFY_PREINTEGRATED"] = "1";
  if (tfUsesGradient) d["TF_USES_GRADIENT"] = "1";
  if (twoChannels) d["TF_TWO_CHANNELS"] = "1";
  if (twoChannels && separateChannels) d["CHANNELS_SEPARATE"] = "1";
  if (shading) d["SHADING"] = "1";
  if (emptySpaceSkipping) d["EMPTY_SPACE_SKIPPING"] = "1";
  if (opacityPerSample) d["OPACITY_PER_SAMPLE"] = "1";
  clip.addDefines(d);
  return d;
}

std::string ShaderKey::name() const {
  std::string n = std::string("raycast-") + kernelName(kernel);
  if (tfSource == TfSource::Table2D) n += "-table2d";
  if (tfSource == TfSource::Analytic) {
    n += "-analytic";
    for (int s = 0; s < 8; ++s)
      if (widgetShapes & (1u << s)) n += std::string("-") + shapeName(WidgetShape(s));
  }
  if (tfSource == TfSource::GroupTables) n += "-grouptables";
  if (tfSource == TfSource::FeatureTables)
    n += "-boundary" + std::to_string(boundaryFeatures) + (wideTent ? "-tent" : "") +
         (wideFootprint4 ? "-wide4" : "");
  if (tfSource == TfSource::ShiftTables) n += shiftColour ? "-shifted-colour" : "-shifted";
  if (additive) n += "-additive";
  if (conditionRules > 0)
    n += "-rules" + std::to_string(conditionRules) + "-nmd" + std::to_string(nmdChannels) + "-" +
         deEmphasisName(deEmphasis) + (conditionProduct ? "-product" : "");
  if (roi) n += std::string("-roi-") + deEmphasisName(roiDeEmphasis);
  if (classification != Classification::Post) n += std::string("-") + classificationName(classification);
  if (tfUsesGradient) n += "-gradient";
  if (twoChannels) n += separateChannels ? "-channels2-separate" : "-channels2";
  if (shading) n += "-shaded";
  if (emptySpaceSkipping) n += "-skip";
  if (opacityPerSample) n += "-persample";
  n += clip.name();
  return n;
}

ShaderKey shaderKeyFor(const RenderSettings& s) {
  ShaderKey k;
  k.kernel = s.kernel;
  k.shading = s.shading;
  k.emptySpaceSkipping = s.emptySpaceSkipping;
  k.opacityPerSample = s.opacityCorrection == OpacityCorrection::PerSample;
  k.classification = s.classification;
  k.clip = ClipKey::of(s.clipping);
  return k;
}

ShaderKey shaderKeyFor(const RenderJob& job) {
  job.checkSupported();
  const RenderSettings& s = job.settings;
  ShaderKey k = shaderKeyFor(s);
  const TransferFunction& tf = job.tf;
  k.tfUsesGradient = tf.axes() == WidgetAxes::ValueGradient;
  k.twoChannels = tf.axes() == WidgetAxes::TwoChannels;
  k.separateChannels = k.twoChannels && s.channelLayout == ChannelLayout::Separate;
  if (job.conditioned()) {
    k.conditionRules = int(tf.conditions.rules.size());
    k.nmdChannels = int(tf.conditions.materials().size());
    k.deEmphasis = tf.conditions.mode;
    k.conditionProduct = tf.conditions.conjunction == ConditionAnd::Product;
  }
  if (job.boundaryAware()) {
    k.tfSource = TfSource::FeatureTables;
    k.boundaryFeatures = job.boundary->features.count();
    k.wideTent = s.boundaryAware.wideKernel == WideKernel::Tent;
    k.wideFootprint4 = s.boundaryAware.footprint == 4;
  } else if (job.shifted()) {
    k.tfSource = TfSource::ShiftTables;
    k.shiftColour = job.vesselShift.colourByShift;
  } else if (job.groupTables()) {
    k.tfSource = TfSource::GroupTables;
  } else if (job.analyticEvaluation()) {
    k.tfSource = TfSource::Analytic;
    for (const Widget& w : tf.widgets())
      if (w.enabled && w.role == WidgetRole::Visual) k.widgetShapes |= std::uint8_t(1u << int(w.shape));
  } else {
    k.tfSource = tf.is2D() ? TfSource::Table2D : TfSource::Table1D;
  }
  k.roi = job.roiDeEmphasis();
  if (k.roi) k.roiDeEmphasis = job.roi.deEmphasis.mode;
  // Paths that combine contributions in the shader (no baked table) combine by the TF's rule.
  const bool table = k.tfSource == TfSource::Table1D || k.tfSource == TfSource::Table2D;
  k.additive = !table && tf.combineRule() == CombineRule::Additive;
  k.opacityPerSample = job.correctsPerSample();  // the same decision as the CPU reference
  if (s.classification == Classification::PreIntegrated) {
    k.opacityPerSample = false;  // the segment table integrates over the step itself
    // A skipped brick's last sample would start the next segment: see docs/architecture.md.
    k.emptySpaceSkipping = false;
  }
  return k;
}

}  // namespace easel
