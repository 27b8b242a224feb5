#pragma once
// The cache behind Volume::histograms(). It lives inside the Volume rather than in a registry
// keyed by the volume's address: an address can be reused by a later volume, and a registry would
// either dangle or keep dead volumes' histograms alive. As a member, the cache dies with its
// volume, while the shared_ptrs it handed out stay valid on their own (VolumeHistograms keeps no
// reference to the volume).
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "data/histogram_options.h"

namespace easel {

class Volume;
class VolumeHistograms;

class HistogramCache {
 public:
  HistogramCache() = default;
  // A copied volume has the same voxels, revision and rescale, so it shares the histograms.
  HistogramCache(const HistogramCache& other);
  HistogramCache& operator=(const HistogramCache& other);
  // Moving a volume that another thread is reading is a race anyway, so moves take no lock and
  // stay noexcept (std::vector<Volume> then moves volumes instead of copying their voxels).
  HistogramCache(HistogramCache&& other) noexcept : entries_(std::move(other.entries_)) {}
  HistogramCache& operator=(HistogramCache&& other) noexcept;

  // The histograms of `v` for `options`, computed on the first request for this state of the
  // volume (revision and rescale) and shared afterwards. Thread-safe: the lock is held while
  // computing, so concurrent requests for the same options compute once.
  std::shared_ptr<const VolumeHistograms> get(const Volume& v, const HistogramOptions& options);
  void clear();

  // Distinct option sets kept per volume state; the oldest is dropped beyond this.
  static constexpr std::size_t kMaxEntries = 4;

 private:
  struct Entry {
    HistogramOptions options;
    std::uint64_t revision = 0;
    double slope = 1.0, intercept = 0.0;
    std::shared_ptr<const VolumeHistograms> histograms;
  };
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace easel
