#pragma once
// The viewer's recently opened files, newest first, at most 10, kept in recent.json under
// EASEL_CONFIG_DIR (else $XDG_CONFIG_HOME/easel, else ~/.config/easel). A file that cannot be
// read as such a list is left untouched and not written over (a warning says why). An entry is
// a path (a plain string, as every entry was before series were kept) or, for a DICOM folder
// opened at one of its series, {"file": DIR, "series": UID}.
#include <filesystem>
#include <string>
#include <vector>

#include "app/viewer/open_request.h"

namespace easel {

class RecentFiles {
 public:
  // Reads the list; `warning` (may be null) gets why an existing file was not used.
  explicit RecentFiles(std::filesystem::path file, std::string* warning = nullptr);
  static std::filesystem::path defaultFile();

  const std::vector<OpenRequest>& entries() const { return entries_; }
  // Moves `entry` to the front and writes the list (a failure to write is returned, not thrown).
  std::string add(const OpenRequest& entry);

 private:
  std::filesystem::path file_;
  std::vector<OpenRequest> entries_;
  bool writable_ = true;
};

}  // namespace easel
