#pragma once
// body(i) for i in [0, n), interleaved over `threads` threads (0: one per hardware thread). The
// classify stages split their outermost loop (slices, rows) this way; the interleaving keeps the
// threads' shares even when the cost varies along that loop.
#include <algorithm>
#include <thread>
#include <vector>

namespace easel {

template <class F>
void parallelFor(int n, int threads, const F& body) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, std::min(threads, n));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int i = t; i < n; i += threads) body(i);
    });
  for (int i = 0; i < n; i += threads) body(i);
  for (auto& th : pool) th.join();
}

}  // namespace easel
