#include "app/viewer/file_browser.h"

#include <algorithm>
#include <cctype>
#include <system_error>
#include <utility>

#include "data/error.h"
#include "data/io/load_volume.h"

namespace easel {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Absolute and without "." or ".." parts, so that up() goes to the real parent.
fs::path normalised(const fs::path& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  if (ec) p = dir;
  p = p.lexically_normal();
  if (p.has_relative_path() && !p.has_filename()) p = p.parent_path();  // no trailing separator
  return p;
}

}  // namespace

bool isOpenableFile(const fs::path& path) {
  // What loadVolume reads, and scenes (.nii.gz is matched as a whole).
  static const std::vector<std::string> kExtensions = [] {
    std::vector<std::string> e = volumeFileExtensions();
    e.push_back(".json");
    return e;
  }();
  return hasExtension(path, kExtensions);
}

bool hasExtension(const fs::path& path, const std::vector<std::string>& extensions) {
  const std::string name = lower(path.filename().string());
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const std::string& e) { return endsWith(name, lower(e)); });
}

FileBrowser::FileBrowser(const fs::path& dir, std::vector<std::string> extensions)
    : extensions_(std::move(extensions)) {
  go(dir);
}

std::vector<BrowserEntry> FileBrowser::list(const fs::path& dir) const {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot list the directory: " + ec.message());
  std::vector<BrowserEntry> entries;
  for (const fs::directory_iterator end; it != end; it.increment(ec)) {
    if (ec) throw InputError(dir.string(), "cannot list the directory: " + ec.message());
    BrowserEntry e;
    e.name = it->path().filename().string();
    e.hidden = !e.name.empty() && e.name[0] == '.';
    std::error_code statError;  // a dangling link or an unreadable entry: listed as a file
    e.directory = it->is_directory(statError);
    e.openable = !e.directory &&
                 (extensions_.empty() ? isOpenableFile(e.name) : hasExtension(e.name, extensions_));
    if (e.hidden && !showHidden_) continue;
    if (!e.directory && !e.openable && !allFiles_) continue;
    entries.push_back(std::move(e));
  }
  std::sort(entries.begin(), entries.end(), [](const BrowserEntry& a, const BrowserEntry& b) {
    if (a.directory != b.directory) return a.directory;
    const std::string la = lower(a.name), lb = lower(b.name);
    return la != lb ? la < lb : a.name < b.name;
  });
  return entries;
}

void FileBrowser::go(const fs::path& dir) {
  const fs::path target = normalised(dir.is_absolute() || dir_.empty() ? dir : dir_ / dir);
  entries_ = list(target);  // throws before anything changes
  dir_ = target;
  selected_.reset();
}

void FileBrowser::enter(std::size_t index) {
  if (index >= entries_.size() || !entries_[index].directory)
    throw Error("the browser's entry " + std::to_string(index) + " is not a directory of " +
                dir_.string());
  go(dir_ / entries_[index].name);
}

bool FileBrowser::up() {
  if (dir_ == dir_.root_path() || !dir_.has_parent_path()) return false;
  go(dir_.parent_path());
  return true;
}

void FileBrowser::refresh() { go(dir_); }

void FileBrowser::setShowHidden(bool show) {
  showHidden_ = show;
  refresh();
}

void FileBrowser::setAllFiles(bool all) {
  allFiles_ = all;
  refresh();
}

void FileBrowser::select(std::size_t index) {
  if (index < entries_.size())
    selected_ = index;
  else
    selected_.reset();
}

fs::path FileBrowser::selectedPath() const {
  return selected_ ? dir_ / entries_[*selected_].name : dir_;
}

}  // namespace easel
