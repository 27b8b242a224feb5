#pragma once
// Progress and cancellation for long preprocessing (vesselness, vessel shifts), so a viewer can
// show a bar and a cancel button while the work runs off its render thread.
#include <atomic>
#include <functional>
#include <string>

#include "data/error.h"

namespace easel {

// Thrown when a Progress's cancel flag stops a stage.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

// Reports progress in [0, 1] and may ask to stop. `cancel` (may be null) is polled between
// slices; when set, the stage throws Cancelled. Both may be empty/null.
struct Progress {
  std::function<void(double fraction, const std::string& stage)> report;
  const std::atomic<bool>* cancel = nullptr;
  void operator()(double fraction, const std::string& stage) const {
    if (report) report(fraction, stage);
  }
  void checkCancel() const {
    if (cancel && cancel->load(std::memory_order_relaxed)) throw Cancelled();
  }
};

}  // namespace easel
