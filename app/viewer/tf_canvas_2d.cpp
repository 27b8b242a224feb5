#include "app/viewer/tf_canvas_2d.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "app/viewer/tf_panel_drawing.h"
#include "data/error.h"
#include "data/joint_histogram.h"
#include "data/value_gradient_histogram.h"

namespace easel {

namespace {

// The histogram the canvas draws behind: the one derived with the scene, else (a function whose
// axes changed) counted once here and kept.
const TfDensityImage& density(const Volume* v, WidgetAxes axes, const TfDensityImage* derived,
                              TfDensityImage& kept) {
  if (derived && derived->matches(v, axes)) return *derived;
  if (!v) return kept = {};
  if (!kept.matches(v, axes)) kept = tfDensity(*v, axes);
  return kept;
}

// "value (HU)" and "gradient magnitude (HU/mm)" for CT-like values (as
// defaultTransferFunction tells them), the channels' names over two channels.
std::pair<std::string, std::string> axisLabels(const Volume* v, WidgetAxes axes) {
  if (axes == WidgetAxes::TwoChannels && v && v->components() >= 2)
    return {v->channelName(0), v->channelName(1)};
  const bool hu = v && v->valueRange().min <= -500.0;
  return {hu ? "value (HU)" : "value",
          hu ? "gradient magnitude (HU/mm)" : "gradient magnitude (/mm)"};
}

}  // namespace

void drawTfCanvas2D(TfEditor2D& ed, const Volume* volume, const TfDensityImage* derived,
                    TfEditorPanelState& s,
                    TfEditorSectionResult& r) {
  const TfCanvas2D& cv = ed.canvas();
  const double xs = cv.x.y - cv.x.x, ys = cv.y.y - cv.y.x;
  const ImGuiIO& io = ImGui::GetIO();
  const auto [xLabel, yLabel] = axisLabels(volume, cv.axes);
  ImGui::TextDisabled("y: %s, %.4g .. %.4g", yLabel.c_str(), cv.y.x, cv.y.y);
  const ImVec2 size(320.0f, 220.0f);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##tf-canvas-2d", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const bool activated = ImGui::IsItemActivated();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + size.x, origin.y + size.y);
  auto xOf = [&](double x) { return origin.x + float((x - cv.x.x) / xs) * size.x; };
  auto yOf = [&](double y) { return end.y - float((y - cv.y.x) / ys) * size.y; };
  auto at = [&](ImVec2 p) {
    return glm::dvec2(cv.x.x + double(p.x - origin.x) / size.x * xs,
                      cv.y.x + double(end.y - p.y) / size.y * ys);
  };
  dl->PushClipRect(origin, end, true);
  dl->AddRectFilled(origin, end, IM_COL32(20, 20, 24, 255));

  const TfDensityImage& d = density(volume, cv.axes, derived, s.density);
  if (!d.counts.empty()) {
    const std::uint64_t peak = *std::max_element(d.counts.begin(), d.counts.end());
    for (int iy = 0; iy < d.y.count; ++iy)
      for (int ix = 0; ix < d.x.count; ++ix) {
        const std::uint64_t n =
            d.counts[std::size_t(iy) * std::size_t(d.x.count) + std::size_t(ix)];
        if (n == 0 || peak == 0) continue;
        const double t = s.logScale ? std::log1p(double(n)) / std::log1p(double(peak))
                                    : double(n) / double(peak);
        const int g = int(40.0 + 175.0 * t);
        const ValueRange bx = d.x.binRange(ix), by = d.y.binRange(iy);
        dl->AddRectFilled(ImVec2(xOf(bx.min), yOf(by.max)), ImVec2(xOf(bx.max), yOf(by.min)),
                          IM_COL32(g, g, g + 10 > 255 ? 255 : g + 10, 255));
      }
  }

  const auto& widgets = ed.tf().widgets();
  for (std::size_t i = 0; i < widgets.size(); ++i) {
    const Widget& w = widgets[i];
    if (!isShape2D(w.shape)) continue;
    const auto& p = w.p;
    std::vector<ImVec2> outline;
    if (w.shape == WidgetShape::Ellipse) {
      for (int k = 0; k < 48; ++k) {
        const double a = 2.0 * 3.14159265358979323846 * k / 48.0;
        outline.emplace_back(xOf(p[0] + p[2] * std::cos(a)), yOf(p[1] + p[3] * std::sin(a)));
      }
    } else if (w.shape == WidgetShape::Rectangle) {
      outline = {{xOf(p[0]), yOf(p[2])}, {xOf(p[1]), yOf(p[2])}, {xOf(p[1]), yOf(p[3])},
                 {xOf(p[0]), yOf(p[3])}};
    } else {  // the arch between its cut and its top
      const double y0 = std::max(p[2], 0.0), h0 = p[1] * y0 / p[3];
      outline = {{xOf(p[0] - h0), yOf(y0)}, {xOf(p[0] + h0), yOf(y0)},
                 {xOf(p[0] + p[1]), yOf(p[3])}, {xOf(p[0] - p[1]), yOf(p[3])}};
    }
    // Counter-clockwise in canvas y (up) is clockwise on screen, as ImGui's fill expects.
    dl->AddConvexPolyFilled(outline.data(), int(outline.size()), colourOf(w.colour, w.opacity));
    const bool selected = s.drag.widget == int(i);
    dl->AddPolyline(outline.data(), int(outline.size()), colourOf(w.colour, 1.0),
                    ImDrawFlags_Closed, selected ? 2.5f : 1.5f);
    const glm::dvec2 c = ed.centre(int(i));
    const ImU32 handle = selected ? IM_COL32(255, 255, 255, 255) : IM_COL32(200, 200, 200, 160);
    dl->AddCircleFilled(ImVec2(xOf(c.x), yOf(c.y)), 3.5f, handle);
    if (!w.label.empty())
      dl->AddText(ImVec2(xOf(c.x) + 5.0f, yOf(c.y) - 7.0f), handle, w.label.c_str());
  }
  dl->PopClipRect();
  dl->AddRect(origin, end, IM_COL32(140, 140, 150, 255));
  ImGui::TextDisabled("x: %s, %.4g .. %.4g", xLabel.c_str(), cv.x.x, cv.x.y);

  const glm::dvec2 m = at(io.MousePos);
  const double tolX = 5.0 / size.x * xs, tolY = 5.0 / size.y * ys;
  if (activated && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    const TfHit h = ed.hit(m.x, m.y, tolX, tolY);
    if (h.widget >= 0) {
      s.drag = h;
      s.dragValue = m.x;
      s.dragOpacity = m.y;
      ed.beginDrag();
    }
  }
  if (s.drag.widget >= 0) {
    if (active && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      r.active = true;
      const double dx = m.x - s.dragValue, dy = m.y - s.dragOpacity;
      if (dx != 0.0 || dy != 0.0) {
        attempt(
            [&] {
              const TfHandle h = s.drag.handle;
              if (h == TfHandle::Body)
                ed.move(s.drag.widget, dx, dy);
              else
                ed.resize(s.drag.widget, h,
                          h == TfHandle::LeftEdge || h == TfHandle::RightEdge ? dx : dy);
            },
            r);
        s.dragValue = m.x;
        s.dragOpacity = m.y;
      }
    } else {
      ed.endDrag();
      s.drag = {};
    }
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    const TfHit h = ed.hit(m.x, m.y, tolX, tolY);
    s.menuWidget = h.widget;
    s.menuValue = m.x;
    s.menuY = m.y;
    if (h.widget >= 0) {
      s.labelText = widgets[std::size_t(h.widget)].label;
      ImGui::OpenPopup("tf-widget-menu");
    } else {
      ImGui::OpenPopup("tf-canvas-2d-menu");
    }
  }
  if (ImGui::BeginPopup("tf-canvas-2d-menu")) {
    ImGui::TextDisabled("add at (%.4g, %.4g)", s.menuValue, s.menuY);
    for (WidgetShape shape : {WidgetShape::Ellipse, WidgetShape::Rectangle, WidgetShape::Triangle})
      if (ImGui::MenuItem(shapeName(shape)))
        attempt([&] { ed.addWidget(shape, s.menuValue, s.menuY); }, r);
    ImGui::EndPopup();
  }
}

}  // namespace easel
