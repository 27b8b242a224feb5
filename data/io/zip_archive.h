#pragma once
// A zip archive's entries read whole through minizip (stored or deflated, zip64 included), every
// failure an InputError naming the archive and the entry. The TRX reader's container.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace easel::io {

struct ZipEntry {
  std::string name;        // as stored: '/' separated, directories end in '/'
  std::uint64_t size = 0;  // uncompressed size the central directory declares
};

class ZipArchive {
 public:
  // Reads the central directory. InputError when the file is not a zip archive, is truncated
  // (no end of central directory), or lists two entries of one name.
  explicit ZipArchive(const std::filesystem::path& path);
  ~ZipArchive();
  ZipArchive(const ZipArchive&) = delete;
  ZipArchive& operator=(const ZipArchive&) = delete;

  const std::vector<ZipEntry>& entries() const { return entries_; }
  const ZipEntry* find(const std::string& name) const;

  // The whole entry, which must inflate to exactly entry.size bytes with a matching CRC.
  // InputError for an unsupported method (not stored or deflated), encryption, a declared
  // size its compressed bytes cannot produce (checked before allocating), a corrupt stream, a
  // size that disagrees with the directory or a CRC mismatch.
  std::string read(const ZipEntry& entry) const;

 private:
  struct Located;
  std::filesystem::path path_;
  std::uint64_t fileSize_ = 0;
  void* zip_ = nullptr;  // unzFile
  std::vector<ZipEntry> entries_;
  std::vector<Located> positions_;  // where each entry is, parallel to entries_
};

}  // namespace easel::io
