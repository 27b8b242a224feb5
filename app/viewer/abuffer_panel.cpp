#include "app/viewer/abuffer_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace easel {

bool drawABufferSection(ABufferControls& c) {
  if (!c.options || !c.stats) return false;
  ABufferOptions& o = *c.options;
  const ABufferStats& st = *c.stats;
  bool changed = false;
  ImGui::Separator();
  ImGui::Text("A-buffer (translucent meshes)");
  int method = int(o.method);
  if (ImGui::Combo("method", &method,
                   "static (64, drops deeper)\0ppAO buckets\0ppDP peeling\0"
                   "ppAO + ppDP\0")) {
    o.method = ABufferMethod(method);
    changed = true;
  }
  if (o.method == ABufferMethod::PpDP) {
    int m = o.peelArray;
    if (ImGui::SliderInt("peel array", &m, 1, 256, "%d", ImGuiSliderFlags_Logarithmic)) {
      o.peelArray = std::clamp(m, 1, kMaxArraySize);
      changed = true;
    }
  }
  ImGui::Text("%llu fragments, %llu dropped; pool %zu%s", (unsigned long long)st.fragments,
              (unsigned long long)st.dropped, st.poolCapacity,
              st.poolGrowths > 0 ? " (grown this frame)" : "");
  ImGui::Text("build %.1f ms, classify %.1f ms, resolve %.1f ms", st.buildMilliseconds,
              st.classifyMilliseconds, st.resolveMilliseconds);
  for (const BucketReport& b : st.buckets)
    ImGui::BulletText("%s %d: %u pixels (%s)", b.bucket.peel ? "peel" : "array", b.bucket.arraySize,
                      b.population, b.program.c_str());
  if (st.maxPasses > 1) ImGui::Text("deepest pixel: %u passes", st.maxPasses);
  // The DCH over complexity 0..max, log(1 + pixels) so that the deep tail stays visible.
  if (st.dch.size() > 1) {
    const std::size_t deepest = st.dch.size() - 1;
    std::vector<float> bins;
    for (std::uint64_t pixels : st.dch) bins.push_back(float(std::log1p(double(pixels))));
    ImGui::PlotHistogram("##dch", bins.data(), int(bins.size()), 0, nullptr, 0.0f, FLT_MAX,
                         ImVec2(260.0f, 60.0f));
    ImGui::Text("depth complexity 0..%zu (log scale)", deepest);
  }
  return changed;
}

}  // namespace easel
