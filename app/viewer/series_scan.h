#pragma once
// The DICOM series picker's model (GL- and ImGui-free): which series a folder holds, scanned off
// the render thread (a study folder of hundreds of files takes seconds), and what to open once
// the scan is done: the only series directly, or the one the user picks among several.
#include <filesystem>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/open_request.h"
#include "data/io/dicom_scan.h"

namespace easel {

class SeriesScan {
 public:
  enum class State { Idle, Scanning, Done, Failed };

  SeriesScan() = default;
  ~SeriesScan();  // waits for a scan still running (the scanner cannot be interrupted)
  SeriesScan(const SeriesScan&) = delete;
  SeriesScan& operator=(const SeriesScan&) = delete;

  // Starts scanning `dir` (a scan still running is abandoned: its result is dropped).
  void start(const std::filesystem::path& dir);
  // Picks up a finished scan; call once a frame. Returns the state after that.
  State poll();
  State state() const { return state_; }
  void reset();  // back to Idle, abandoning a running scan

  const std::filesystem::path& directory() const { return dir_; }
  const std::vector<DicomSeriesInfo>& series() const { return series_; }
  std::size_t unreadableCount() const { return unreadable_; }
  // Failed: the scanner's error (it names the folder).
  const std::string& error() const { return error_; }
  // Done without series: "no DICOM series in DIR" (with the unreadable files' count, if any).
  std::string noneMessage() const;
  // Done with exactly one series: what to open without asking.
  std::optional<OpenRequest> only() const;
  // The request for series `index` of series().
  OpenRequest request(std::size_t index) const;

 private:
  void dropFinished();

  State state_ = State::Idle;
  std::filesystem::path dir_;
  std::future<dicom::DirectoryScan> future_;
  // Abandoned scans: a std::async future blocks in its destructor, so they are kept until done.
  std::vector<std::future<dicom::DirectoryScan>> abandoned_;
  std::vector<DicomSeriesInfo> series_;
  std::size_t unreadable_ = 0;
  std::string error_;
};

}  // namespace easel
