#include "data/file_replace.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>

namespace easel {

namespace fs = std::filesystem;

namespace {
fs::path temporaryBeside(const fs::path& path, const std::string& suffix) {
  static std::atomic<unsigned> counter{0};
  std::string base = path.filename().string();
  base.resize(base.size() - std::min(base.size(), suffix.size()));
  return path.parent_path() / ("." + base + ".tmp-" + std::to_string(::getpid()) + "-" +
                               std::to_string(counter++) + suffix);
}

void flushToDisk(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

std::error_code replaceFile(const fs::path& path, const std::string& suffix,
                            const std::function<void(const fs::path&)>& write) {
  const fs::path temp = temporaryBeside(path, suffix);
  std::error_code ignored;
  try {
    write(temp);
  } catch (...) {
    fs::remove(temp, ignored);
    throw;
  }
  flushToDisk(temp);
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) fs::remove(temp, ignored);
  return ec;
}

}  // namespace easel
