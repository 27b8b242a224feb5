#include "app/viewer/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <system_error>

#include "data/error.h"
#include "data/json/json_document.h"
#include "data/json/json_file_write.h"

namespace easel {

namespace fs = std::filesystem;
constexpr std::size_t kMaxRecent = 10;

fs::path RecentFiles::defaultFile() {
  if (const char* d = std::getenv("EASEL_CONFIG_DIR"); d && *d) return fs::path(d) / "recent.json";
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x)
    return fs::path(x) / "easel" / "recent.json";
  if (const char* h = std::getenv("HOME"); h && *h)
    return fs::path(h) / ".config" / "easel" / "recent.json";
  return fs::temp_directory_path() / "easel-config" / "recent.json";
}

RecentFiles::RecentFiles(fs::path file, std::string* warning) : file_(std::move(file)) {
  std::error_code ec;
  if (!fs::exists(file_, ec)) return;
  try {
    const JsonDocument doc =
        parseJsonDocument(readTextFile(file_.string(), 1u << 20, "recent files"), file_.string());
    const nlohmann::json* list =
        doc.root.is_object() && doc.root.contains("recent") ? &doc.root["recent"] : nullptr;
    if (!list || !list->is_array())
      throw Error(file_.string() + ": expected {\"recent\": [paths]}");
    for (const auto& e : *list) {
      OpenRequest r;
      if (e.is_string()) {
        r.input = e.get<std::string>();
      } else if (e.is_object() && e.contains("file") && e["file"].is_string() &&
                 (!e.contains("series") || e["series"].is_string())) {
        r.input = e["file"].get<std::string>();
        r.series = e.value("series", std::string());
      } else {
        throw Error(file_.string() +
                    ": a recent entry is neither a path nor {\"file\": path, \"series\": uid}");
      }
      if (entries_.size() < kMaxRecent) entries_.push_back(r);
    }
  } catch (const Error& e) {
    entries_.clear();
    writable_ = false;  // not ours to overwrite
    if (warning) *warning = std::string(e.what()) + "; recent files are not kept this session";
  }
}

std::string RecentFiles::add(const OpenRequest& entry) {
  entries_.erase(std::remove(entries_.begin(), entries_.end(), entry), entries_.end());
  entries_.insert(entries_.begin(), entry);
  if (entries_.size() > kMaxRecent) entries_.resize(kMaxRecent);
  if (!writable_) return "";
  try {
    std::error_code ec;
    fs::create_directories(file_.parent_path(), ec);
    replaceJsonFile(file_, "recent files", [&] {
      // Entries without a series stay plain strings, so older builds still read the list.
      nlohmann::json list = nlohmann::json::array();
      for (const OpenRequest& r : entries_)
        list.push_back(r.series.empty() ? nlohmann::json(r.input)
                                        : nlohmann::json{{"file", r.input}, {"series", r.series}});
      return nlohmann::json{{"version", 1}, {"recent", list}}.dump(2) + "\n";
    });
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace easel
