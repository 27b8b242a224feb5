#pragma once
// The threading, cancellation and progress loop of the classify filters: body(k, scratch) for
// every slice k in [0, n), slices interleaved over threads as parallelFor does, each thread with
// its own Scratch (default-constructed once per thread, so per-slice buffers are not reallocated).
//
// Progress::report and the Cancelled exception stay on the calling thread: callbacks written for
// a UI thread need not be thread-safe, and an exception escaping a std::thread would terminate
// the program. Workers poll the cancel flag before each slice and stop; the first exception a
// body throws is rethrown here after every thread has joined (parallelFor).
#include <algorithm>
#include <atomic>
#include <string>

#include "classify/parallel_for.h"
#include "classify/progress.h"

namespace easel {

// Reports fractions begin + (end - begin) * done / n under `stage`.
struct ProgressSpan {
  double begin = 0.0, end = 1.0;
  std::string stage;
};

template <class Scratch, class F>
void forEachSlice(int n, int threads, const Progress& progress, const ProgressSpan& span,
                  const F& body) {
  const int t = resolvedThreads(threads, n);
  std::atomic<int> done{0};
  std::atomic<bool> stop{false};
  progress.checkCancel();
  // parallelFor passes a body's exception on; `stop` makes the other workers end their slices
  // early too, on failure as on cancellation.
  parallelFor(t, t, [&](int worker) {
    Scratch scratch;
    for (int k = worker; k < n; k += t) {
      if (stop.load(std::memory_order_relaxed)) return;
      if (progress.cancel && progress.cancel->load(std::memory_order_relaxed)) {
        stop = true;
        return;
      }
      try {
        body(k, scratch);
      } catch (...) {
        stop = true;
        throw;
      }
      const int d = done.fetch_add(1, std::memory_order_relaxed) + 1;
      if (worker == 0) progress(span.begin + (span.end - span.begin) * d / n, span.stage);
    }
  });
  if (stop) throw Cancelled();
  progress(span.end, span.stage);
}

}  // namespace easel
