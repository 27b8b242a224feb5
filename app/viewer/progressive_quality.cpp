#include "app/viewer/progressive_quality.h"

#include <algorithm>

namespace easel {

std::string QualityRung::name() const {
  if (stepFactor == 1.0 && resolutionDivisor == 1) return "full";
  std::string n;
  if (stepFactor != 1.0) n = "step x" + std::to_string(int(stepFactor));
  if (resolutionDivisor != 1)
    n += (n.empty() ? "" : ", ") + std::string("1/") + std::to_string(resolutionDivisor) + " res";
  return n;
}

// The ladder: the step first (cheap in error: the sample lattice coarsens), then the
// resolution (each halving quarters the rays).
ProgressiveQuality::ProgressiveQuality(double targetMs)
    : rungs_{{1.0, 1}, {2.0, 1}, {4.0, 1}, {4.0, 2}, {8.0, 2}, {8.0, 4}}, targetMs_(targetMs) {
  setTargetMs(targetMs);
}

void ProgressiveQuality::setTargetMs(double ms) { targetMs_ = std::clamp(ms, 5.0, 2000.0); }

void ProgressiveQuality::interacting(double lastMs) {
  const int last = int(rungs_.size()) - 1;
  if (lastMs > targetMs_)
    rung_ = std::min(last, rung_ + 1);
  else if (lastMs < 0.5 * targetMs_)
    rung_ = std::max(0, rung_ - 1);
}

bool ProgressiveQuality::refine() {
  if (rung_ == 0) return false;
  --rung_;
  return true;
}

RenderSettings ProgressiveQuality::apply(const RenderSettings& full) const {
  RenderSettings s = full;
  const QualityRung& r = current();
  s.step = full.step * r.stepFactor;
  s.width = std::max(1, full.width / r.resolutionDivisor);
  s.height = std::max(1, full.height / r.resolutionDivisor);
  return s;
}

}  // namespace easel
