#include "app/viewer/save_target.h"

#include <system_error>

#include "app/viewer/file_browser.h"

namespace easel {

namespace fs = std::filesystem;

std::string withExtension(const std::string& name, const std::string& extension) {
  if (extension.empty() || hasExtension(name, {extension})) return name;
  return name + extension;
}

SaveTarget checkSaveTarget(const fs::path& dir, const std::string& name,
                           const std::string& extension) {
  SaveTarget t;
  if (name.empty()) {
    t.error = "no file name";
    return t;
  }
  // A '/' would write somewhere other than the directory shown; the directory field takes paths.
  if (name.find('/') != std::string::npos) {
    t.error = "a file name cannot contain '/' (" + name + "): choose the directory above";
    return t;
  }
  if (name == "." || name == "..") {
    t.error = "\"" + name + "\" is not a file name";
    return t;
  }
  std::error_code ec;
  const fs::path d = fs::absolute(dir, ec).lexically_normal();
  const fs::file_status ds = fs::status(d, ec);
  if (!fs::exists(ds)) {
    t.error = d.string() + ": no such directory";
    return t;
  }
  if (!fs::is_directory(ds)) {
    t.error = d.string() + ": not a directory";
    return t;
  }
  const fs::path target = d / withExtension(name, extension);
  const fs::file_status ts = fs::status(target, ec);
  if (fs::is_directory(ts)) {
    t.error = target.string() + " is a directory";
    return t;
  }
  t.path = target;
  t.exists = fs::exists(ts);
  return t;
}

std::string loadTargetError(const fs::path& path) {
  if (path.empty()) return "no file chosen";
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (!fs::exists(s)) return path.string() + ": no such file";
  if (fs::is_directory(s)) return path.string() + " is a directory";
  return "";
}

SuggestedPath splitSuggestedPath(const fs::path& suggested, const fs::path& base) {
  fs::path p = suggested.is_absolute() ? suggested : base / suggested;
  p = p.lexically_normal();
  std::error_code ec;
  if (suggested.empty() || fs::is_directory(p, ec) || !p.has_filename()) {
    if (p.has_relative_path() && !p.has_filename()) p = p.parent_path();
    return {p, ""};
  }
  return {p.parent_path(), p.filename().string()};
}

}  // namespace easel
