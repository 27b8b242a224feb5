// TrxEntries: a TRX's top-level files from a zip archive (ZipArchive) or a directory.
#include "data/io/trx_entries.h"

#include <algorithm>
#include <fstream>
#include <system_error>

#include "data/error.h"
#include "data/io/zip_archive.h"

namespace easel::io {

namespace fs = std::filesystem;

TrxEntries::TrxEntries(const fs::path& path) : path_(path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    throw InputError(path.string(), "file not found (expected a TRX file)");
  if (!fs::is_directory(st)) {
    zip_ = std::make_unique<ZipArchive>(path);
    for (const ZipEntry& e : zip_->entries()) {
      if (e.name.find('/') != std::string::npos) continue;  // in a folder, or a folder itself
      names_.push_back(e.name);
      sizes_.push_back(e.size);
    }
    return;
  }
  for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code fileEc;
    if (!it->is_regular_file(fileEc)) continue;
    const std::uintmax_t bytes = it->file_size(fileEc);
    if (fileEc)
      throw InputError(path.string(), it->path().filename().string() +
                                          ": cannot determine the file size: " + fileEc.message());
    names_.push_back(it->path().filename().string());
    sizes_.push_back(std::uint64_t(bytes));
  }
  if (ec) throw InputError(path.string(), "cannot list the TRX directory: " + ec.message());
}

TrxEntries::~TrxEntries() = default;

std::optional<std::uint64_t> TrxEntries::size(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) return std::nullopt;
  return sizes_[std::size_t(it - names_.begin())];
}

std::string TrxEntries::read(const std::string& name) const {
  const std::optional<std::uint64_t> bytes = size(name);
  if (!bytes) throw InputError(path_.string(), "has no entry '" + name + "'");
  if (zip_) return zip_->read(*zip_->find(name));
  std::ifstream in(path_ / name, std::ios::binary);
  if (!in) throw InputError(path_.string(), name + ": cannot be opened for reading");
  std::string data(std::size_t(*bytes), '\0');
  in.read(data.data(), std::streamsize(data.size()));
  if (std::uint64_t(in.gcount()) != *bytes)
    throw InputError(path_.string(), name + ": ends after " + std::to_string(in.gcount()) + " of " +
                                         std::to_string(*bytes) + " bytes");
  return data;
}

}  // namespace easel::io
