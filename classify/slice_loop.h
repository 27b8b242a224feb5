#pragma once
// The threading, cancellation and progress loop of the classify filters: body(k, scratch) for
// every slice k in [0, n), slices interleaved over threads as parallelFor does, each thread with
// its own Scratch (default-constructed once per thread, so per-slice buffers are not reallocated).
//
// Progress::report and the Cancelled exception stay on the calling thread: callbacks written for
// a UI thread need not be thread-safe, and an exception escaping a std::thread would terminate
// the program. Workers poll the cancel flag before each slice and stop; any exception a body
// throws is rethrown here after every thread has joined.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "classify/parallel_for.h"
#include "classify/progress.h"

namespace easel {

// The thread count parallelFor uses for `threads` (0: one per hardware thread), at most n.
inline int resolvedThreads(int threads, int n) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(threads, n));
}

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
  std::exception_ptr failure;
  std::mutex failureMutex;
  progress.checkCancel();
  parallelFor(t, t, [&](int worker) {
    try {
      Scratch scratch;
      for (int k = worker; k < n; k += t) {
        if (stop.load(std::memory_order_relaxed)) return;
        if (progress.cancel && progress.cancel->load(std::memory_order_relaxed)) {
          stop = true;
          return;
        }
        body(k, scratch);
        const int d = done.fetch_add(1, std::memory_order_relaxed) + 1;
        if (worker == 0) progress(span.begin + (span.end - span.begin) * d / n, span.stage);
      }
    } catch (...) {
      stop = true;
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
    }
  });
  if (failure) std::rethrow_exception(failure);
  if (stop) throw Cancelled();
  progress(span.end, span.stage);
}

}  // namespace easel
