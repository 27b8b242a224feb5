#pragma once
// Speed against accuracy in the viewer (issue 9, part 5): while the user drags the camera or a
// control, frames are drawn on a coarser ladder rung (a larger step, then a lower resolution)
// chosen to hold a target frame time; once input stops, each frame refines one rung until the
// scene's own settings are reached. GL-free: it only picks settings from measured times.
#include <string>
#include <vector>

#include "data/scene/scene.h"

namespace easel {

struct QualityRung {
  double stepFactor = 1.0;    // the scene's step times this
  int resolutionDivisor = 1;  // the image's width and height divided by this
  std::string name() const;   // "full", "step x2", "step x4, 1/2 res", ...
};

class ProgressiveQuality {
 public:
  // targetMs > 0: the frame time to hold while interacting.
  explicit ProgressiveQuality(double targetMs = 50.0);

  // A frame is about to be drawn while the user interacts: after a frame of lastMs at the
  // current rung, go coarser when it missed the target, finer when it took under half of it.
  void interacting(double lastMs);
  // Input has stopped: one rung finer. False when already at full quality (nothing to redraw).
  bool refine();
  bool full() const { return rung_ == 0; }
  int rung() const { return rung_; }
  const QualityRung& current() const { return rungs_[std::size_t(rung_)]; }
  double targetMs() const { return targetMs_; }
  void setTargetMs(double ms);  // clamped to [5, 2000]
  // The scene's settings at the current rung (full: unchanged).
  RenderSettings apply(const RenderSettings& full) const;

 private:
  std::vector<QualityRung> rungs_;
  int rung_ = 0;
  double targetMs_;
};

}  // namespace easel
