#include "data/host_memory.h"

#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "data/error.h"

namespace easel {
namespace {

constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();

std::optional<std::uint64_t> parseSize(const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::string suffix = text.substr(used);
  while (!suffix.empty() && std::isspace(static_cast<unsigned char>(suffix.back())))
    suffix.pop_back();
  while (!suffix.empty() && std::isspace(static_cast<unsigned char>(suffix.front())))
    suffix.erase(0, 1);
  double scale = 1.0;
  if (!suffix.empty()) {
    const char unit = static_cast<char>(std::toupper(static_cast<unsigned char>(suffix[0])));
    const std::string rest = suffix.substr(1);
    if (rest != "" && rest != "B" && rest != "iB" && rest != "b") return std::nullopt;
    switch (unit) {
      case 'K':
        scale = 1024.0;
        break;
      case 'M':
        scale = 1024.0 * 1024.0;
        break;
      case 'G':
        scale = 1024.0 * 1024.0 * 1024.0;
        break;
      case 'T':
        scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
        break;
      case 'B':
        if (rest.empty()) break;
        return std::nullopt;
      default:
        return std::nullopt;
    }
  }
  if (!std::isfinite(value) || value < 0.0 || value * scale > 1.8e19) return std::nullopt;
  return static_cast<std::uint64_t>(value * scale);
}

// "MemAvailable:   12345 kB" from /proc/meminfo.
std::optional<std::uint64_t> memAvailable() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return kib * 1024;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> readNumberFile(const char* path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text == "max") return std::nullopt;
  return parseSize(text);
}

// cgroup v2: a container's limit can be far below the machine's MemAvailable.
std::optional<std::uint64_t> cgroupRoom() {
  const auto max = readNumberFile("/sys/fs/cgroup/memory.max");
  if (!max) return std::nullopt;
  const std::uint64_t current = readNumberFile("/sys/fs/cgroup/memory.current").value_or(0);
  return *max > current ? *max - current : 0;
}

std::optional<std::uint64_t> addressSpaceLimit() {
  rlimit r{};
  if (getrlimit(RLIMIT_AS, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return std::nullopt;
  return static_cast<std::uint64_t>(r.rlim_cur);
}

}  // namespace

std::string formatByteCount(double bytes) {
  char text[48];
  if (bytes >= 1024.0 * 1024.0 * 1024.0)
    std::snprintf(text, sizeof text, "%.2f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  else if (bytes >= 1024.0 * 1024.0)
    std::snprintf(text, sizeof text, "%.1f MiB", bytes / (1024.0 * 1024.0));
  else
    std::snprintf(text, sizeof text, "%.0f bytes", bytes);
  return text;
}

HostMemoryLimit hostMemoryLimit() {
  if (const char* env = std::getenv("EASEL_HOST_MEMORY"); env && *env) {
    const auto size = parseSize(env);
    if (!size)
      throw Error(std::string("EASEL_HOST_MEMORY='") + env +
                  "' is not a size (bytes, or a number with K, M, G or T)");
    return {*size, "EASEL_HOST_MEMORY"};
  }
  HostMemoryLimit limit{kUnlimited, "no limit found"};
  auto consider = [&](std::optional<std::uint64_t> bytes, const char* source) {
    if (bytes && *bytes < limit.bytes) limit = {*bytes, source};
  };
  consider(memAvailable(), "MemAvailable in /proc/meminfo");
  consider(cgroupRoom(), "the cgroup's memory.max less memory.current");
  consider(addressSpaceLimit(), "the address-space limit (ulimit -v)");
  return limit;
}

void requireHostMemory(const std::string& what, double bytes) {
  const HostMemoryLimit limit = hostMemoryLimit();
  if (bytes <= double(limit.bytes)) return;
  throw LimitError(what + " needs " + formatByteCount(bytes) + ", but only " +
                   formatByteCount(double(limit.bytes)) + " of host memory is available (" +
                   limit.source + ")");
}

}  // namespace easel
