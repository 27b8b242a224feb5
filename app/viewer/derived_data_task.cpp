#include "app/viewer/derived_data_task.h"

#include <chrono>

#include "data/error.h"

namespace easel {

DerivedDataTask::~DerivedDataTask() {
  if (future_.valid()) future_.wait();
}

bool DerivedDataTask::start(const Volume& volume, Request request, NmdCache& cache) {
  if (busy()) return false;
  cancelled_ = false;
  const bool conditions = !request.tf.conditions.empty();
  const bool boundary = request.reconstruction == Reconstruction::BoundaryAware;
  what_ = conditions && boundary ? "spatial-condition meta-data and boundary-aware features"
          : boundary             ? "boundary-aware features"
                                 : "spatial-condition meta-data (NMD)";
  future_ = std::async(std::launch::async, [&volume, request = std::move(request),
                                            cache = std::move(cache)]() mutable {
    Result r;
    r.tag = request.tag;
    r.reconstruction = request.reconstruction;
    try {
      try {
        r.nmd = cache.update(volume, request.tf);
      } catch (const Error& e) {
        throw Error(request.where + ": " + e.what());
      }
      if (request.reconstruction == Reconstruction::BoundaryAware) {
        const std::string name =
            request.tf.name().empty() ? "the transfer function" : "'" + request.tf.name() + "'";
        r.boundary = computeBoundaryAware(volume, request.tf, request.tableSize,
                                          request.where + ": " + name);
      }
    } catch (const std::exception& e) {  // easel::Error, or bad_alloc on a huge volume
      r.error = e.what();
    }
    r.tf = std::move(request.tf);
    r.cache = std::move(cache);
    return r;
  });
  return true;
}

std::optional<DerivedDataTask::Result> DerivedDataTask::take() {
  if (!future_.valid() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return std::nullopt;
  Result r = future_.get();
  r.cancelled = cancelled_;
  return r;
}

}  // namespace easel
