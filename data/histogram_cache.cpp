#include "data/histogram_cache.h"

#include <algorithm>

#include "data/volume.h"
#include "data/volume_histograms.h"

namespace easel {

HistogramCache::HistogramCache(const HistogramCache& other) {
  std::lock_guard lock(other.mutex_);
  entries_ = other.entries_;
}

HistogramCache& HistogramCache::operator=(const HistogramCache& other) {
  if (this == &other) return *this;
  std::scoped_lock lock(mutex_, other.mutex_);
  entries_ = other.entries_;
  return *this;
}

HistogramCache& HistogramCache::operator=(HistogramCache&& other) noexcept {
  entries_ = std::move(other.entries_);
  return *this;
}

std::shared_ptr<const VolumeHistograms> HistogramCache::get(const Volume& v,
                                                            const HistogramOptions& options) {
  std::lock_guard lock(mutex_);
  std::erase_if(entries_, [&](const Entry& e) {
    return e.revision != v.revision() || e.slope != v.rescaleSlope ||
           e.intercept != v.rescaleIntercept;
  });
  for (const Entry& e : entries_)
    if (e.options == options) return e.histograms;
  auto h = std::make_shared<const VolumeHistograms>(v, options);
  if (entries_.size() >= kMaxEntries) entries_.erase(entries_.begin());
  entries_.push_back({options, v.revision(), v.rescaleSlope, v.rescaleIntercept, h});
  return h;
}

void HistogramCache::clear() {
  std::lock_guard lock(mutex_);
  entries_.clear();
}

}  // namespace easel
