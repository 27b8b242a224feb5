#include "data/io/file_checks.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "data/error.h"
#include "data/io/header_text.h"

namespace easel::io {

namespace fs = std::filesystem;

std::uintmax_t requireReadableFile(const fs::path& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path.string(), "file not found (expected a " + what + ")");
  if (fs::is_directory(st)) throw InputError(path.string(), "is a directory, expected a " + what);
  if (!fs::is_regular_file(st)) throw InputError(path.string(), "is not a regular file, expected a " + what);
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path.string(), "cannot determine the file size: " + ec.message());
  if (size == 0) throw InputError(path.string(), "file is empty (0 bytes), expected a " + what);
  std::ifstream probe(path, std::ios::binary);
  if (!probe) {
    const int err = errno;
    throw InputError(path.string(), std::string("cannot be opened for reading: ") +
                                        (err ? std::strerror(err) : "unknown reason"));
  }
  return size;
}

std::string lowerExtension(const fs::path& path) {
  std::string ext = lower(path.extension().string());
  if (ext == ".gz") ext = lower(path.stem().extension().string()) + ext;
  return ext;
}

std::string readFilePrefix(const fs::path& path, std::size_t maxBytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot be opened for reading");
  // Never allocate more than the file holds: callers pass generous limits.
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  const std::size_t want = ec ? maxBytes : std::size_t(std::min<std::uintmax_t>(size, maxBytes));
  std::string buf(want, '\0');
  in.read(buf.data(), std::streamsize(want));
  buf.resize(std::size_t(in.gcount()));
  return buf;
}

}  // namespace easel::io
