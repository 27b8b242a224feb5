#include "renderer/quality/quality_ladder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "data/error.h"
#include "data/statistics.h"
#include "renderer/reference/reference_raycaster.h"

namespace easel {

namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

struct Setting {
  std::string knob, name;
  std::function<void(RenderJob&)> apply;
};

std::vector<Setting> settings(const RenderJob& base, bool quick) {
  std::vector<Setting> s;
  const std::vector<double> steps =
      quick ? std::vector<double>{0.25, 1.0} : std::vector<double>{0.0625, 0.125, 0.25, 0.5, 1, 2, 4};
  for (double step : steps)
    s.push_back({"step", number(step), [step](RenderJob& j) { j.settings.step = step; }});
  for (Kernel k : {Kernel::Nearest, Kernel::Trilinear, Kernel::TricubicBSpline})
    s.push_back({"kernel", kernelName(k), [k](RenderJob& j) { j.settings.kernel = k; }});
  for (Classification c : {Classification::Post, Classification::Pre, Classification::PreIntegrated}) {
    if (c == Classification::Pre && base.settings.kernel == Kernel::TricubicBSpline) continue;
    if (c != Classification::Post && (base.tf.is2D() || base.conditioned())) continue;
    s.push_back({"classification", classificationName(c),
                 [c](RenderJob& j) { j.settings.classification = c; }});
  }
  const std::vector<int> blocks = quick ? std::vector<int>{8} : std::vector<int>{4, 8, 16, 32};
  s.push_back({"skip_block", "off", [](RenderJob& j) { j.settings.emptySpaceSkipping = false; }});
  for (int b : blocks)
    s.push_back({"skip_block", std::to_string(b), [b](RenderJob& j) {
                   j.settings.emptySpaceSkipping = true;
                   j.settings.skipBlock = b;
                 }});
  for (int div : quick ? std::vector<int>{2, 1} : std::vector<int>{4, 2, 1})
    s.push_back({"resolution", "1/" + std::to_string(div), [div](RenderJob& j) {
                   j.settings.width = std::max(1, j.settings.width / div);
                   j.settings.height = std::max(1, j.settings.height / div);
                 }});
  if (!base.tf.widgets().empty()) {
    for (int n : quick ? std::vector<int>{256} : std::vector<int>{256, 1024, 4096})
      s.push_back({"tf", "table " + std::to_string(n), [n](RenderJob& j) {
                     j.settings.tfEvaluation = TfEvaluation::Table;
                     j.settings.tfTableSize = n;
                     setTransferFunction(j, j.tf);
                   }});
    s.push_back({"tf", "analytic",
                 [](RenderJob& j) { j.settings.tfEvaluation = TfEvaluation::Analytic; }});
  }
  return s;
}

}  // namespace

TimedFrame timeFrames(GpuRaycaster& gpu, const RenderJob& job, int frames) {
  RaycastStats stats;
  gpu.render(job, &stats);  // warm-up: compile, upload
  std::vector<double> ms;
  TimedFrame t;
  for (int i = 0; i < frames; ++i) {
    t.image = gpu.render(job, &stats);
    ms.push_back(stats.dispatchMilliseconds);
  }
  t.milliseconds = median(ms);
  t.variant = stats.key.name();
  return t;
}

Image resampleBilinear(const Image& in, int w, int h) {
  if (in.width == w && in.height == h) return in;
  Image out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double fx = std::clamp((x + 0.5) * in.width / w - 0.5, 0.0, in.width - 1.0);
      const double fy = std::clamp((y + 0.5) * in.height / h - 0.5, 0.0, in.height - 1.0);
      const int x0 = std::min(int(fx), in.width - 1), y0 = std::min(int(fy), in.height - 1);
      const int x1 = std::min(x0 + 1, in.width - 1), y1 = std::min(y0 + 1, in.height - 1);
      const float tx = float(fx - x0), ty = float(fy - y0);
      const glm::vec4 a = in.at(x0, y0) * (1 - tx) + in.at(x1, y0) * tx;
      const glm::vec4 b = in.at(x0, y1) * (1 - tx) + in.at(x1, y1) * tx;
      out.at(x, y) = a * (1 - ty) + b * ty;
    }
  return out;
}

std::vector<QualityRow> runQualityLadder(GpuRaycaster& gpu, const RenderJob& base,
                                         const QualityOptions& o,
                                         const std::function<void(const std::string&)>& progress) {
  if (o.frames < 1) throw Error("the quality ladder needs at least one timed frame per setting");
  RenderJob finest = base;
  finest.settings.step = o.referenceStep;
  finest.settings.classification = Classification::Post;
  if (!base.tf.widgets().empty()) finest.settings.tfEvaluation = TfEvaluation::Analytic;
  if (progress) progress("reference (CPU, step " + number(o.referenceStep) + ")");
  const Image reference = renderReference(finest);

  std::vector<QualityRow> rows;
  for (const Setting& s : settings(base, o.quick)) {
    if (progress) progress(s.knob + " " + s.name);
    RenderJob job = base;
    s.apply(job);
    const TimedFrame t = timeFrames(gpu, job, o.frames);
    QualityRow row;
    row.knob = s.knob;
    row.setting = s.name;
    row.milliseconds = t.milliseconds;
    row.variant = t.variant;
    row.error =
        compareImages(resampleBilinear(t.image, reference.width, reference.height), reference);
    rows.push_back(row);
  }
  markParetoFront(rows);
  return rows;
}

void markParetoFront(std::vector<QualityRow>& rows) {
  for (QualityRow& r : rows) {
    r.pareto = true;
    for (const QualityRow& q : rows) {
      const bool noWorse = q.milliseconds <= r.milliseconds && q.error.rmse <= r.error.rmse;
      const bool better = q.milliseconds < r.milliseconds || q.error.rmse < r.error.rmse;
      if (noWorse && better) {
        r.pareto = false;
        break;
      }
    }
  }
}

std::string qualityCsv(const std::vector<QualityRow>& rows) {
  std::ostringstream s;
  s << "knob,setting,ms,rmse,max_error,fraction_over_1_255,pareto,variant\n";
  s.precision(6);
  for (const QualityRow& r : rows)
    s << r.knob << "," << r.setting << "," << r.milliseconds << "," << r.error.rmse << ","
      << r.error.maxError << "," << r.error.fractionOver1of255 << "," << (r.pareto ? 1 : 0) << ","
      << r.variant << "\n";
  return s.str();
}

}  // namespace easel
