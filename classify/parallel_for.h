#pragma once
// body(i) for i in [0, n), interleaved over `threads` threads (0: one per hardware thread). The
// classify stages split their outermost loop (slices, rows) this way; the interleaving keeps the
// threads' shares even when the cost varies along that loop.
//
// An exception escaping a std::thread would end the process: the first one any body throws is
// rethrown on the calling thread once every thread has joined, and the bodies not yet started
// are skipped.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace easel {

// The thread count parallelFor uses for `threads` (0: one per hardware thread), at most n.
inline int resolvedThreads(int threads, int n) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(threads, n));
}

template <class F>
void parallelFor(int n, int threads, const F& body) {
  threads = resolvedThreads(threads, n);
  std::exception_ptr failure;
  std::mutex failureMutex;
  std::atomic<bool> failed{false};
  auto run = [&](int t) {
    for (int i = t; i < n && !failed.load(std::memory_order_relaxed); i += threads) {
      try {
        body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(run, t);
  run(0);
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace easel
