#include "app/viewer/series_scan.h"

#include <algorithm>
#include <chrono>

#include "app/viewer/dicom_access.h"

namespace easel {

namespace {

bool ready(const std::future<dicom::DirectoryScan>& f) {
  return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

}  // namespace

SeriesScan::~SeriesScan() = default;  // the futures' destructors wait

void SeriesScan::dropFinished() {
  abandoned_.erase(std::remove_if(abandoned_.begin(), abandoned_.end(),
                                  [](const auto& f) { return ready(f); }),
                   abandoned_.end());
}

void SeriesScan::reset() {
  if (future_.valid()) abandoned_.push_back(std::move(future_));
  dropFinished();
  state_ = State::Idle;
  series_.clear();
  unreadable_ = 0;
  error_.clear();
}

void SeriesScan::start(const std::filesystem::path& dir) {
  reset();
  dir_ = dir;
  state_ = State::Scanning;
  future_ = std::async(std::launch::async, [dir] {
    std::lock_guard<std::timed_mutex> lock(dicomAccess());
    return dicom::scanDicomDirectory(dir);
  });
}

SeriesScan::State SeriesScan::poll() {
  dropFinished();
  if (state_ != State::Scanning || !ready(future_)) return state_;
  try {
    const dicom::DirectoryScan scan = future_.get();
    for (const dicom::ScannedSeries& s : scan.series) series_.push_back(s.info);
    unreadable_ = scan.unreadable.size();
    state_ = State::Done;
  } catch (const std::exception& e) {
    error_ = e.what();
    state_ = State::Failed;
  }
  return state_;
}

std::string SeriesScan::noneMessage() const {
  std::string m = "no DICOM series in " + dir_.string();
  if (unreadable_ > 0)
    m += " (" + std::to_string(unreadable_) + (unreadable_ == 1 ? " file" : " files") +
         " looked like DICOM but could not be read)";
  return m;
}

std::optional<OpenRequest> SeriesScan::only() const {
  if (state_ != State::Done || series_.size() != 1) return std::nullopt;
  return request(0);
}

OpenRequest SeriesScan::request(std::size_t index) const {
  return {dir_.string(), series_.at(index).seriesUid};
}

}  // namespace easel
