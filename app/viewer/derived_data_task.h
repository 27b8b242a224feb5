#pragma once
// What a single-volume frame derives from its function beyond the table (issue 9 part 6): the
// neighbourhood meta-data of its spatial conditions and its boundary-aware features. Both read
// the whole volume (0.3-0.8 s per material on a 512x512x90 CT, docs/benchmarks.md), so the
// viewer computes them off the render thread after an edit and keeps drawing the function it
// had until they are ready. GL-free.
#include <atomic>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "classify/boundary_aware.h"
#include "classify/nmd_cache.h"
#include "data/scene/reconstruction.h"
#include "tf/transfer_function.h"

namespace easel {

class DerivedDataTask {
 public:
  struct Request {
    TransferFunction tf;
    Reconstruction reconstruction = Reconstruction::Standard;
    int tableSize = 1024;
    std::string where;      // names the scene in messages
    std::uint64_t tag = 0;  // the caller's (an editor revision)
  };
  struct Result {
    TransferFunction tf;  // the function they were derived for
    Reconstruction reconstruction = Reconstruction::Standard;
    std::shared_ptr<const NmdVolume> nmd;
    std::shared_ptr<const BoundaryAwareData> boundary;
    NmdCache cache;     // handed back: what the next update reuses
    std::string error;  // the derivation failed: the function cannot be drawn
    bool cancelled = false;
    std::uint64_t tag = 0;  // the caller's (an editor revision)
  };

  DerivedDataTask() = default;
  DerivedDataTask(const DerivedDataTask&) = delete;
  DerivedDataTask& operator=(const DerivedDataTask&) = delete;
  ~DerivedDataTask();  // waits for a running derivation (its volume must outlive it)

  // Starts deriving for the request over `volume` (which must stay alive and unchanged until
  // take() returns the result); `cache` is moved in and comes back with it. False while one
  // runs.
  bool start(const Volume& volume, Request request, NmdCache& cache);
  bool busy() const { return future_.valid(); }
  // The result once the derivation has finished (cancelled ones too), else nothing.
  std::optional<Result> take();
  // The result is marked cancelled (the derivation runs to its end: it has no cancel points).
  void cancel() { cancelled_ = true; }
  // What is being derived, for the panel ("spatial-condition meta-data", ...).
  const std::string& what() const { return what_; }

 private:
  std::future<Result> future_;
  std::atomic<bool> cancelled_{false};
  std::string what_;
};

}  // namespace easel
