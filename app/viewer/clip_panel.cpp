#include "app/viewer/clip_panel.h"

#include <imgui.h>

#include <algorithm>
#include <string>

#include "app/viewer/crop_gizmo.h"

namespace easel {

namespace {

bool boxControls(Clipping& c, const Bounds& bounds, ClipSectionResult& r) {
  bool on = c.cropBox.has_value();
  bool changed = false;
  if (ImGui::Checkbox("crop box", &on)) {
    if (on)
      c.cropBox = CropBox{bounds.min, bounds.max};
    else
      c.cropBox.reset();
    changed = true;
  }
  if (!c.cropBox) return changed;
  CropBox& box = *c.cropBox;
  const char* names[3] = {"x (R-L) mm", "y (A-P) mm", "z (I-S) mm"};
  const double span = std::max(
      {bounds.max.x - bounds.min.x, bounds.max.y - bounds.min.y, bounds.max.z - bounds.min.z, 1.0});
  for (int a = 0; a < 3; ++a) {
    float lo = float(box.min[a]), hi = float(box.max[a]);
    if (ImGui::DragFloatRange2(names[a], &lo, &hi, float(span / 400.0), float(bounds.min[a]),
                               float(bounds.max[a]), "%.1f", "%.1f",
                               ImGuiSliderFlags_AlwaysClamp)) {
      box.min[a] = lo;
      box.max[a] = std::max(double(hi), double(lo));
      changed = true;
    }
    r.active |= ImGui::IsItemActive();
  }
  return changed;
}

bool planeControls(Clipping& c, const Bounds& bounds, ClipSectionResult& r) {
  bool changed = false;
  for (std::size_t i = 0; i < c.planes.size(); ++i) {
    ClipPlane& p = c.planes[i];
    ImGui::PushID(int(i));
    ImGui::Text("plane %zu", i + 1);
    float point[3] = {float(p.point.x), float(p.point.y), float(p.point.z)};
    float normal[3] = {float(p.normal.x), float(p.normal.y), float(p.normal.z)};
    if (ImGui::DragFloat3("point mm", point, 0.5f)) {
      p.point = glm::dvec3(point[0], point[1], point[2]);
      changed = true;
    }
    r.active |= ImGui::IsItemActive();
    if (ImGui::DragFloat3("normal (kept side)", normal, 0.01f, -1.0f, 1.0f)) {
      const glm::dvec3 n(normal[0], normal[1], normal[2]);
      if (n != glm::dvec3(0.0)) p.normal = n;  // a zero normal keeps nothing: not offered
      changed = true;
    }
    r.active |= ImGui::IsItemActive();
    if (ImGui::SmallButton("flip")) {
      p.normal = -p.normal;
      changed = true;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) {
      c.planes.erase(c.planes.begin() + std::ptrdiff_t(i));
      ImGui::PopID();
      return true;
    }
    ImGui::PopID();
  }
  if (int(c.planes.size()) < kMaxClipPlanes && ImGui::Button("add clip plane")) {
    c.planes.push_back({0.5 * (bounds.min + bounds.max), glm::dvec3(1.0, 0.0, 0.0)});
    changed = true;
  }
  return changed;
}

}  // namespace

ClipSectionResult drawClipSection(ClipControls& c) {
  ClipSectionResult r;
  if (!c.clipping) return r;
  if (c.open) ImGui::SetNextItemOpen(true);
  if (!ImGui::CollapsingHeader("Clipping")) return r;
  r.changed |= boxControls(*c.clipping, c.bounds, r);
  if (c.clipping->cropBox && c.showHandles)
    ImGui::Checkbox("drag the box's faces in the view", c.showHandles);
  ImGui::Separator();
  r.changed |= planeControls(*c.clipping, c.bounds, r);
  return r;
}

void drawCropBoxOverlay(const Camera& camera, int width, int height, const CropBox& box,
                        int grabbed) {
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const ImU32 edge = IM_COL32(255, 210, 60, 200);
  for (const ScreenSegment& s : cropEdges(camera, width, height, box))
    draw->AddLine(ImVec2(float(s.a.x), float(s.a.y)), ImVec2(float(s.b.x), float(s.b.y)), edge,
                  1.5f);
  for (const CropHandle& h : cropHandles(camera, width, height, box)) {
    if (!h.screen) continue;
    const bool on = int(h.face) == grabbed;
    draw->AddCircleFilled(ImVec2(float(h.screen->x), float(h.screen->y)), on ? 7.0f : 5.0f,
                          on ? IM_COL32(255, 255, 255, 255) : IM_COL32(255, 210, 60, 230));
  }
}

}  // namespace easel
