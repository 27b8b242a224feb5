#include "app/viewer/scene_panel.h"

#include <imgui.h>

#include <algorithm>

namespace easel {

namespace {

// Translation (mm, dragged) and rotation (degrees) of one object; true when either changed.
bool placementControls(ObjectPlacement& p, SceneSectionResult& r) {
  float t[3] = {float(p.translate.x), float(p.translate.y), float(p.translate.z)};
  float a[3] = {float(p.rotate.x), float(p.rotate.y), float(p.rotate.z)};
  bool changed = false;
  if (ImGui::DragFloat3("move mm (L, P, S)", t, 0.5f, -1000.0f, 1000.0f, "%.1f")) {
    p.translate = glm::dvec3(t[0], t[1], t[2]);
    changed = true;
  }
  r.active |= ImGui::IsItemActive();
  if (ImGui::DragFloat3("rotate deg (x, y, z)", a, 0.5f, -180.0f, 180.0f, "%.1f")) {
    p.rotate = glm::dvec3(a[0], a[1], a[2]);
    changed = true;
  }
  r.active |= ImGui::IsItemActive();
  if (ImGui::SmallButton("reset placement")) {
    p = {};
    changed = true;
  }
  return changed;
}

}  // namespace

SceneSectionResult drawSceneSection(SceneControls& c) {
  SceneSectionResult r;
  if (!c.edits) return r;
  if (c.open) ImGui::SetNextItemOpen(true);
  if (!ImGui::CollapsingHeader("Scene")) return r;
  SceneEdits& edits = *c.edits;
  for (std::size_t i = 0; i < edits.volumes().size(); ++i) {
    VolumeEdit& v = edits.volumes()[i];
    ImGui::PushID(int(i));
    ImGui::Separator();
    if (ImGui::Checkbox("##visible", &v.visible)) r.changed = true;
    ImGui::SameLine();
    ImGui::TextUnformatted(v.label.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.drawn.name.c_str());
    if (ImGui::RadioButton("edit its function", c.editedVolume == int(i))) r.editVolume = int(i);
    float w = float(v.drawn.weight);
    if (ImGui::SliderFloat("weight", &w, 0.0f, 1.0f, "%.2f")) {
      v.drawn.weight = std::clamp(double(w), 0.0, 1.0);
      r.changed = true;
    }
    r.active |= ImGui::IsItemActive();
    if (placementControls(v.placement, r)) {
      edits.place(v);
      r.changed = true;
    }
    ImGui::PopID();
  }
  for (std::size_t i = 0; i < edits.meshes().size(); ++i) {
    MeshEdit& m = edits.meshes()[i];
    ImGui::PushID(int(1000 + i));
    ImGui::Separator();
    if (ImGui::Checkbox("##visible", &m.visible)) r.changed = true;
    ImGui::SameLine();
    ImGui::TextUnformatted(m.label.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m.name.c_str());
    float rgba[4] = {float(m.colour.r), float(m.colour.g), float(m.colour.b), float(m.opacity)};
    if (ImGui::ColorEdit4("colour, opacity", rgba, ImGuiColorEditFlags_AlphaBar)) {
      m.colour = glm::clamp(glm::dvec3(rgba[0], rgba[1], rgba[2]), 0.0, 1.0);
      m.opacity = std::clamp(double(rgba[3]), 0.0, 1.0);
      r.changed = true;
    }
    r.active |= ImGui::IsItemActive();
    if (placementControls(m.placement, r)) {
      edits.place(m);
      r.changed = true;
    }
    ImGui::PopID();
  }
  return r;
}

}  // namespace easel
