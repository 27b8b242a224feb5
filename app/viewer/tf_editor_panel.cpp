#include "app/viewer/tf_editor_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/viewer/tf_canvas_2d.h"
#include "app/viewer/tf_editor.h"
#include "app/viewer/tf_panel_drawing.h"
#include "data/error.h"
#include "data/volume_histograms.h"
#include "tf/labels.h"
#include "tf/presets.h"

namespace easel {

namespace {

// The 1D canvas: value along x, opacity up.
void drawCanvas1D(TfEditor& ed, const Volume* volume, TfEditorPanelState& s,
                  TfEditorSectionResult& r) {
  const glm::dvec2 range = ed.valueRange();
  const double span = range.y - range.x;
  const ImGuiIO& io = ImGui::GetIO();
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
    if (volume) histograms = volume->histograms();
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
  // Widgets reach past the value range (a points widget's end points often do); what is drawn
  // outside could not be grabbed. The margin keeps handles at the border whole.
  dl->PushClipRect(ImVec2(origin.x - 4.0f, origin.y - 4.0f), ImVec2(end.x + 4.0f, end.y + 4.0f),
                   true);
  for (std::size_t i = 0; i < widgets.size(); ++i) {
    const Widget& w = widgets[i];
    std::vector<ImVec2> line;
    for (int x = 0; x <= int(size.x); x += 2) {
      const double v = valueAt(origin.x + float(x));
      const double o = ed.curveAt(int(i), v);
      const ImVec2 top(origin.x + float(x), yOf(o));
      if (o > 0.0)
        dl->AddLine(ImVec2(top.x, end.y), top, colourOf(w.colourAt(v), 0.25 + 0.4 * o), 2.0f);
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
    if (w.shape == WidgetShape::Points) {
      for (std::size_t k = 0; k < w.opacityPoints.size(); ++k) {
        const glm::dvec2 q = ed.pointAt(int(i), int(k));
        const ImVec2 c(xOf(q.x), yOf(q.y));
        const bool held = selected && s.drag.handle == TfHandle::Point && s.drag.point == int(k);
        dl->AddRectFilled(ImVec2(c.x - 3.0f, c.y - 3.0f), ImVec2(c.x + 3.0f, c.y + 3.0f),
                          colourOf(w.colourAt(q.x), 1.0));
        dl->AddRect(ImVec2(c.x - 3.5f, c.y - 3.5f), ImVec2(c.x + 3.5f, c.y + 3.5f),
                    held ? IM_COL32(255, 255, 255, 255) : IM_COL32(20, 20, 24, 255));
      }
    }
  }
  dl->PopClipRect();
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
      if (h.handle == TfHandle::Point) {
        const glm::dvec2 q = ed.pointAt(h.widget, h.point);
        s.grabValue = q.x - mv;
        s.grabOpacity = q.y - mo;
      }
      ed.beginDrag();
    }
  }
  if (s.drag.widget >= 0) {
    if (active && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      r.active = true;
      const double dv = mv - s.dragValue, dop = mo - s.dragOpacity;
      if ((dv != 0.0 || dop != 0.0) && s.drag.handle == TfHandle::Point) {
        attempt(
            [&] {
              const glm::dvec2 q = ed.pointAt(s.drag.widget, s.drag.point);
              // The canvas shows the point scaled by the widget's opacity; the point's own
              // opacity is what moves (a widget of opacity 0 keeps its points' heights).
              const double scale = widgets[std::size_t(s.drag.widget)].opacity;
              ed.movePoint(s.drag.widget, s.drag.point, mv + s.grabValue - q.x,
                           scale > 0.0 ? (mo + s.grabOpacity - q.y) / scale : 0.0);
            },
            r);
        s.dragValue = mv;
        s.dragOpacity = mo;
      } else if (dv != 0.0 || dop != 0.0) {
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
    s.menuPoint = h.handle == TfHandle::Point ? h.point : -1;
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
}

// A points widget's items in its right-click menu: on a control point its colour and delete,
// elsewhere on the curve a new point where it was opened.
void drawPointItems(TfEditor& ed, int i, TfEditorPanelState& s, TfEditorSectionResult& r) {
  const std::size_t count = ed.tf().widgets()[std::size_t(i)].opacityPoints.size();
  ImGui::Separator();
  const int k = s.menuPoint;
  if (k < 0 || std::size_t(k) >= count) {
    if (ImGui::MenuItem("add point here")) {
      attempt([&] { s.menuPoint = ed.addPoint(i, s.menuValue); }, r);
      ImGui::CloseCurrentPopup();
    }
    return;
  }
  const glm::dvec2 q = ed.pointAt(i, k);
  ImGui::TextDisabled("point %d at %.0f, opacity %.2f", k, q.x, q.y);
  const glm::dvec3 c = ed.pointColour(i, k);
  float rgb[3] = {float(c.r), float(c.g), float(c.b)};
  if (ImGui::ColorEdit3("point colour", rgb))
    attempt([&] { ed.setPointColour(i, k, {rgb[0], rgb[1], rgb[2]}); }, r);
  if (ImGui::IsItemActivated()) ed.beginDrag();
  if (ImGui::IsItemDeactivated()) ed.endDrag();
  if (ImGui::MenuItem("delete point", nullptr, false, count > 2)) {
    attempt([&] { ed.removePoint(i, k); }, r);
    s.menuPoint = -1;
    ImGui::CloseCurrentPopup();
  }
  if (count <= 2 && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("a points widget keeps at least 2 points");
}

// The right-click menu of a widget (either canvas opens it).
void drawWidgetMenu(TfEditorBase& ed, TfEditorPanelState& s, TfEditorSectionResult& r) {
  if (ImGui::BeginPopup("tf-widget-menu")) {
    const int i = s.menuWidget;
    if (i < 0 || std::size_t(i) >= ed.tf().widgets().size()) {
      ImGui::CloseCurrentPopup();
    } else {
      // A copy: an edit below replaces the function's widgets, which a reference would outlive.
      const Widget w = ed.tf().widgets()[std::size_t(i)];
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
      bool deleted = false;
      if (ImGui::MenuItem("delete")) {
        attempt([&] { ed.remove(i); }, r);
        deleted = true;
        ImGui::CloseCurrentPopup();
      }
      // A TfEditor2D's functions have no points widgets: a points widget is on a 1D canvas.
      auto* ed1 = dynamic_cast<TfEditor*>(&ed);
      if (ed1 && !deleted && w.shape == WidgetShape::Points) drawPointItems(*ed1, i, s, r);
    }
    ImGui::EndPopup();
  }
}

}  // namespace

TfEditorSectionResult drawTfEditorSection(TfEditorControls& c, TfEditorPanelState& s) {
  TfEditorSectionResult r;
  ImGui::Separator();
  if (s.openRequested) {
    ImGui::SetNextItemOpen(true);
    s.openRequested = false;
  }
  if (!ImGui::CollapsingHeader("Transfer function")) {
    if (c.editor && s.drag.widget >= 0) c.editor->endDrag();
    s.drag = {};
    return r;
  }
  if (!c.editor) {
    ImGui::TextWrapped("%s", c.unavailable.c_str());
    return r;
  }
  TfEditorBase& ed = *c.editor;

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
    int shown = 0;
    for (const std::string& name : presetNames()) {
      if (!ed.canEdit(presetTransferFunction(name))) continue;  // 1D presets on a 2D canvas
      ++shown;
      if (ImGui::MenuItem(name.c_str())) attempt([&] { ed.applyPreset(name); }, r);
    }
    if (shown == 0) ImGui::TextDisabled("no presets for this canvas");
    ImGui::EndPopup();
  }
  ImGui::SameLine();
  ImGui::Checkbox("log histogram", &s.logScale);
  const CombineRule rule = ed.tf().combineRule();
  ImGui::SetNextItemWidth(120.0f);
  if (ImGui::BeginCombo("combine", combineRuleName(rule))) {
    for (CombineRule option : {CombineRule::MaxOpacity, CombineRule::Additive})
      if (ImGui::Selectable(combineRuleName(option), option == rule) && option != rule)
        attempt([&] { ed.setCombineRule(option); }, r);
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("where widgets overlap: max-opacity takes the most opaque one's opacity, "
                      "additive their sum (at most 1); colours mix by opacity either way");
  if (c.canSwitchCanvas) {
    const bool twoD = ed.tf().axes() == WidgetAxes::ValueGradient;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(150.0f);
    if (ImGui::BeginCombo("canvas", twoD ? "value x gradient" : "value (1D)")) {
      if (ImGui::Selectable("value (1D)", !twoD) && twoD) r.canvas = WidgetAxes::Value;
      if (ImGui::Selectable("value x gradient", twoD) && !twoD)
        r.canvas = WidgetAxes::ValueGradient;
      ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("edit the function over value alone or over value and gradient "
                        "magnitude: the widgets are converted (a rectangle over every gradient "
                        "per 1D widget), and switching back returns to the other editor");
  }
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows) && io.KeyCtrl &&
      !io.WantTextInput) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) ed.undo();
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y))) ed.redo();
  }

  // A TfEditor2D is a TfEditor too: ask for it first.
  if (auto* ed2 = dynamic_cast<TfEditor2D*>(&ed))
    drawTfCanvas2D(*ed2, c.volume, c.density, s, r);
  else if (auto* ed1 = dynamic_cast<TfEditor*>(&ed))
    drawCanvas1D(*ed1, c.volume, s, r);
  drawWidgetMenu(ed, s, r);

  ImGui::Text("%zu widgets%s", ed.tf().widgets().size(), ed.dirty() ? " (unsaved changes)" : "");
  // The field is where the dialogs open (typed, or the last file saved or loaded).
  ImGui::SetNextItemWidth(200.0f);
  ImGui::InputText("##tf-file", &s.path);
  ImGui::SameLine();
  if (ImGui::Button("Save TF...")) s.saveDialog.open(s.path);
  ImGui::SameLine();
  if (ImGui::Button("Load TF...")) s.loadDialog.open(s.path);
  if (auto chosen = s.saveDialog.drawFile()) {
    s.path = chosen->string();
    attempt([&] { ed.save(s.path); }, r);
  }
  if (auto chosen = s.loadDialog.drawFile()) {
    s.path = chosen->string();
    attempt([&] { ed.load(s.path); }, r);
  }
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
    ImGui::SameLine();
    // Nested in the prompt, so that the prompt stays modal while the file is chosen; choosing
    // one is the answer (the dialog has asked before replacing a file).
    if (ImGui::Button("Browse...")) s.promptDialog.open(s.promptPath);
    if (auto chosen = s.promptDialog.drawFile()) {
      s.promptPath = chosen->string();
      answer = "save";
      *savePath = s.promptPath;
    }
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
