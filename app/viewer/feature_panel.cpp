#include "app/viewer/feature_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "app/viewer/condition_text.h"
#include "data/error.h"

namespace easel {

namespace {

// A [low, high] band edited as two sliders that keep low < high.
bool bandSliders(const char* label, double& low, double& high, FeatureSectionResult& r) {
  float band[2] = {float(low), float(high)};
  if (!ImGui::SliderFloat2(label, band, 0.0f, 1.0f, "%.2f")) {
    r.active |= ImGui::IsItemActive();
    return false;
  }
  r.active |= ImGui::IsItemActive();
  band[1] = std::max(band[1], band[0] + 0.01f);
  low = band[0];
  high = std::min(1.0, double(band[1]));
  return low < high;
}

void reconstructionControls(RenderSettings& s, FeatureSectionResult& r) {
  bool aware = s.reconstruction == Reconstruction::BoundaryAware;
  if (ImGui::Checkbox("boundary-aware reconstruction", &aware)) {
    s.reconstruction = aware ? Reconstruction::BoundaryAware : Reconstruction::Standard;
    r.changed = r.reconstructionChanged = true;
  }
  if (!aware) return;
  BoundaryAwareSettings& b = s.boundaryAware;
  const BoundaryAwareSettings kept = b;
  int kernel = int(b.wideKernel);
  if (ImGui::Combo("wide kernel", &kernel, "gaussian\0tent\0")) b.wideKernel = WideKernel(kernel);
  if (b.wideKernel == WideKernel::Gaussian) {
    float sigma = float(b.sigma);
    if (ImGui::SliderFloat("sigma (voxels)", &sigma, 0.25f, 4.0f, "%.2f")) b.sigma = sigma;
    r.active |= ImGui::IsItemActive();
  }
  int footprint = b.footprint == 4 ? 1 : 0;
  if (ImGui::Combo("footprint", &footprint, "3^3 nearest\0004^3 cell\0"))
    b.footprint = footprint == 1 ? 4 : 3;
  bandSliders("solid band", b.solidLow, b.solidHigh, r);
  if (bandSliders("validity band", b.validityLow, b.validityHigh, r))
    b.validityLow = std::max(b.validityLow, kMinValidityLow);
  if (!b.problem().empty()) b = kept;  // the sliders cannot make a setting the renderer refuses
  if (!(b == kept)) r.changed = true;
}

void conditionControls(const TransferFunction& tf, FeaturePanelState& st, FeatureSectionResult& r) {
  // The draft follows the function whenever the function changes (an undo, a load, a preset).
  if (!(tf.conditions == st.from)) {
    st.from = st.draft = tf.conditions;
    st.rules = conditionLines(tf.conditions);
  }
  SpatialConditions& d = st.draft;
  ImGui::Text("spatial conditions (one rule per line, e.g. \"air near blood > 0.2\")");
  ImGui::InputTextMultiline("##rules", &st.rules,
                            ImVec2(360.0f, 3 * ImGui::GetTextLineHeight() + 8));
  bool apply = ImGui::Button("Apply rules");
  int mode = int(d.mode);
  if (ImGui::Combo("condition de-emphasis", &mode, "opacity\0saturation\0both\0")) {
    d.mode = DeEmphasis(mode);
    apply = true;
  }
  // Sliders apply when released: each release is one undoable edit of the function.
  float floor = float(d.minOpacity), ramp = float(d.rampWidth);
  if (ImGui::SliderFloat("context opacity", &floor, 0.0f, 1.0f, "%.2f")) d.minOpacity = floor;
  apply |= ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::SliderFloat("ramp width", &ramp, 0.0f, 1.0f, "%.2f")) d.rampWidth = ramp;
  apply |= ImGui::IsItemDeactivatedAfterEdit();
  int conjunction = int(d.conjunction);
  if (ImGui::Combo("and", &conjunction, "min\0product\0")) {
    d.conjunction = ConditionAnd(conjunction);
    apply = true;
  }
  if (!apply) return;
  try {
    r.conditions = parseConditionLines(st.rules, tf.labels(), d);
  } catch (const Error& e) {
    r.error = e.what();
  }
}

}  // namespace

FeatureSectionResult drawFeatureSection(FeatureControls& c, FeaturePanelState& st) {
  FeatureSectionResult r;
  if (!c.settings || !c.function) return r;
  if (c.open) ImGui::SetNextItemOpen(true);
  if (!ImGui::CollapsingHeader("Reconstruction and conditions")) return r;
  reconstructionControls(*c.settings, r);
  ImGui::Separator();
  if (c.function->labels().empty())
    ImGui::TextWrapped(
        "spatial conditions: the function has no labelled widgets (label one in "
        "the transfer-function editor)");
  else
    conditionControls(*c.function, st, r);
  return r;
}

}  // namespace easel
