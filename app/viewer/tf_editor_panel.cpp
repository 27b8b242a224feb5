#include "app/viewer/tf_editor_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "data/error.h"
#include "data/volume_histograms.h"
#include "tf/labels.h"
#include "tf/presets.h"

namespace easel {

namespace {

ImU32 colourOf(const glm::dvec3& c, double alpha) {
  return IM_COL32(int(std::clamp(c.r, 0.0, 1.0) * 255.0), int(std::clamp(c.g, 0.0, 1.0) * 255.0),
                  int(std::clamp(c.b, 0.0, 1.0) * 255.0), int(std::clamp(alpha, 0.0, 1.0) * 255.0));
}

// Runs an edit; an Error (a function that would not validate) leaves the function as it was.
template <class F>
void attempt(F&& edit, TfEditorSectionResult& r) {
  try {
    edit();
  } catch (const Error& e) {
    r.error = e.what();
  }
}

}  // namespace

TfEditorSectionResult drawTfEditorSection(TfEditorControls& c, TfEditorPanelState& s) {
  TfEditorSectionResult r;
  ImGui::Separator();
  if (!ImGui::CollapsingHeader("Transfer function")) {
    if (c.editor && s.drag.widget >= 0) c.editor->endDrag();
    s.drag = {};
    return r;
  }
  if (!c.editor) {
    ImGui::TextWrapped("%s", c.unavailable.c_str());
    return r;
  }
  TfEditor& ed = *c.editor;
  const glm::dvec2 range = ed.valueRange();
  const double span = range.y - range.x;

  // Undo / redo, presets, file.
  ImGui::BeginDisabled(!ed.canUndo());
  if (ImGui::Button("Undo")) ed.undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!ed.canRedo());
  if (ImGui::Button("Redo")) ed.redo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Presets")) ImGui::OpenPopup("tf-presets");
  if (ImGui::BeginPopup("tf-presets")) {
    for (const std::string& name : presetNames())
      if (ImGui::MenuItem(name.c_str())) attempt([&] { ed.applyPreset(name); }, r);
    ImGui::EndPopup();
  }
  ImGui::SameLine();
  ImGui::Checkbox("log histogram", &s.logScale);
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows) && io.KeyCtrl &&
      !io.WantTextInput) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) ed.undo();
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y))) ed.redo();
  }

  // The canvas: value along x, opacity up.
  const ImVec2 size(320.0f, 140.0f);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##tf-canvas", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const bool activated = ImGui::IsItemActivated();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + size.x, origin.y + size.y);
  dl->AddRectFilled(origin, end, IM_COL32(20, 20, 24, 255));
  auto valueAt = [&](float px) { return range.x + double(px - origin.x) / size.x * span; };
  auto xOf = [&](double v) { return origin.x + float((v - range.x) / span) * size.x; };
  auto yOf = [&](double o) { return end.y - float(o) * size.y; };
  std::shared_ptr<const VolumeHistograms> histograms;
  try {
    if (c.volume) histograms = c.volume->histograms();
  } catch (const Error&) {
    // Too large to count: the canvas goes without it.
  }
  if (histograms) {
    const Histogram& h = histograms->global();
    const std::vector<double> heights =
        h.heights(s.logScale ? HistogramScale::Log : HistogramScale::Linear);
    for (int x = 0; x < int(size.x); ++x) {
      const int bin = h.bins.binOf(valueAt(origin.x + float(x) + 0.5f));
      if (bin < 0 || std::size_t(bin) >= heights.size()) continue;
      dl->AddLine(ImVec2(origin.x + float(x) + 0.5f, end.y),
                  ImVec2(origin.x + float(x) + 0.5f, yOf(heights[std::size_t(bin)])),
                  IM_COL32(90, 90, 100, 255));
    }
  }
  const auto& widgets = ed.tf().widgets();
  for (std::size_t i = 0; i < widgets.size(); ++i) {
    const Widget& w = widgets[i];
    std::vector<ImVec2> line;
    for (int x = 0; x <= int(size.x); x += 2) {
      const double v = valueAt(origin.x + float(x));
      const double o = w.opacity * w.shapeAt(v);
      const ImVec2 top(origin.x + float(x), yOf(o));
      if (o > 0.0) dl->AddLine(ImVec2(top.x, end.y), top, colourOf(w.colour, 0.25 + 0.4 * o), 2.0f);
      line.push_back(top);
    }
    dl->AddPolyline(line.data(), int(line.size()), colourOf(w.colour, 1.0), 0, 1.5f);
    const glm::dvec2 e = ed.edges(int(i));
    const bool selected = s.drag.widget == int(i);
    const ImU32 handle = selected ? IM_COL32(255, 255, 255, 255) : IM_COL32(200, 200, 200, 160);
    for (double x : {e.x, e.y})
      dl->AddLine(ImVec2(xOf(x), end.y), ImVec2(xOf(x), yOf(w.opacity)), handle);
    dl->AddCircleFilled(ImVec2(xOf(ed.centre(int(i))), yOf(w.opacity)), 4.0f, handle);
    if (!w.label.empty())
      dl->AddText(ImVec2(xOf(ed.centre(int(i))) + 5.0f, yOf(w.opacity) - 2.0f), handle,
                  w.label.c_str());
  }
  dl->AddRect(origin, end, IM_COL32(140, 140, 150, 255));

  const ImVec2 mouse = io.MousePos;
  const double mv = valueAt(mouse.x), mo = double(end.y - mouse.y) / size.y;
  const double tolV = 5.0 / size.x * span, tolO = 5.0 / size.y;
  if (activated && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    const TfHit h = ed.hit(mv, mo, tolV, tolO);
    if (h.widget >= 0) {
      s.drag = h;
      s.dragValue = mv;
      s.dragOpacity = mo;
      ed.beginDrag();
    }
  }
  if (s.drag.widget >= 0) {
    if (active && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      r.active = true;
      const double dv = mv - s.dragValue, dop = mo - s.dragOpacity;
      if (dv != 0.0 || dop != 0.0) {
        attempt(
            [&] {
              if (s.drag.handle == TfHandle::Body)
                ed.move(s.drag.widget, dv, dop);
              else
                ed.resize(s.drag.widget, s.drag.handle, dv);
            },
            r);
        s.dragValue = mv;
        s.dragOpacity = mo;
      }
    } else {
      ed.endDrag();
      s.drag = {};
    }
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    const TfHit h = ed.hit(mv, mo, tolV, tolO);
    s.menuWidget = h.widget;
    s.menuValue = mv;
    if (h.widget >= 0) {
      s.labelText = widgets[std::size_t(h.widget)].label;
      ImGui::OpenPopup("tf-widget-menu");
    } else {
      ImGui::OpenPopup("tf-canvas-menu");
    }
  }
  if (ImGui::BeginPopup("tf-canvas-menu")) {
    ImGui::TextDisabled("add at %.0f", s.menuValue);
    for (WidgetShape shape :
         {WidgetShape::Trapezoid, WidgetShape::Gaussian, WidgetShape::Ramp, WidgetShape::Box})
      if (ImGui::MenuItem(shapeName(shape))) attempt([&] { ed.addWidget(shape, s.menuValue); }, r);
    ImGui::EndPopup();
  }
  if (ImGui::BeginPopup("tf-widget-menu")) {
    const int i = s.menuWidget;
    if (i < 0 || std::size_t(i) >= ed.tf().widgets().size()) {
      ImGui::CloseCurrentPopup();
    } else {
      const Widget& w = ed.tf().widgets()[std::size_t(i)];
      ImGui::TextDisabled("%s %d%s%s", shapeName(w.shape), i, w.label.empty() ? "" : ": ",
                          w.label.c_str());
      if (ImGui::BeginMenu("label")) {
        for (const std::string& l : labelVocabulary())
          if (ImGui::MenuItem(l.c_str(), nullptr, w.label == l))
            attempt([&] { ed.setLabel(i, l); }, r);
        if (ImGui::MenuItem("(none)", nullptr, w.label.empty()))
          attempt([&] { ed.setLabel(i, ""); }, r);
        ImGui::SetNextItemWidth(160.0f);
        if (ImGui::InputText("typed", &s.labelText, ImGuiInputTextFlags_EnterReturnsTrue))
          attempt([&] { ed.setLabel(i, s.labelText); }, r);
        ImGui::EndMenu();
      }
      float rgb[3] = {float(w.colour.r), float(w.colour.g), float(w.colour.b)};
      if (ImGui::ColorEdit3("colour", rgb))
        attempt([&] { ed.setColour(i, {rgb[0], rgb[1], rgb[2]}); }, r);
      // A colour or opacity control held is one undo step, like a drag on the canvas.
      if (ImGui::IsItemActivated()) ed.beginDrag();
      if (ImGui::IsItemDeactivated()) ed.endDrag();
      float opacity = float(ed.tf().widgets()[std::size_t(i)].opacity);
      if (ImGui::SliderFloat("opacity", &opacity, 0.0f, 1.0f, "%.2f"))
        attempt([&] { ed.setOpacity(i, opacity); }, r);
      if (ImGui::IsItemActivated()) ed.beginDrag();
      if (ImGui::IsItemDeactivated()) ed.endDrag();
      r.active |= ImGui::IsItemActive();
      if (ImGui::MenuItem("delete")) {
        attempt([&] { ed.remove(i); }, r);
        ImGui::CloseCurrentPopup();
      }
    }
    ImGui::EndPopup();
  }

  ImGui::Text("%zu widgets%s", ed.tf().widgets().size(), ed.dirty() ? " (unsaved changes)" : "");
  ImGui::SetNextItemWidth(200.0f);
  ImGui::InputText("##tf-file", &s.path);
  ImGui::SameLine();
  if (ImGui::Button("Save TF") && !s.path.empty()) attempt([&] { ed.save(s.path); }, r);
  ImGui::SameLine();
  if (ImGui::Button("Load TF") && !s.path.empty()) attempt([&] { ed.load(s.path); }, r);
  return r;
}

std::optional<std::string> drawUnsavedPrompt(const std::string& what, TfEditorPanelState& s,
                                             std::string* savePath) {
  const char* title = "Unsaved transfer-function changes";
  if (what.empty()) {  // answered elsewhere (a script): close it
    if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
    }
    return std::nullopt;
  }
  if (!ImGui::IsPopupOpen(title)) {
    ImGui::OpenPopup(title);
    if (s.promptPath.empty()) s.promptPath = s.path;
  }
  std::optional<std::string> answer;
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The transfer function has changes that are not saved; %s discards them.",
                what.c_str());
    ImGui::SetNextItemWidth(320.0f);
    ImGui::InputText("file", &s.promptPath);
    if (ImGui::Button("Save TF...") && !s.promptPath.empty()) {
      answer = "save";
      *savePath = s.promptPath;
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) answer = "discard";
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) answer = "cancel";
    if (answer) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  return answer;
}

}  // namespace easel
