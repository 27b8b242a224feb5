// ZipArchive over minizip's unzip API: the central directory listed once, entries located by
// their recorded position and read with the declared size as a hard limit, so that a lying
// directory or a deflate bomb cannot make the reader allocate more than the entry says.
#include "data/io/zip_archive.h"

#include <minizip/unzip.h>

#include <fstream>
#include <set>

#include "data/error.h"
#include "data/io/file_checks.h"

namespace easel::io {

namespace fs = std::filesystem;

struct ZipArchive::Located {
  unz64_file_pos pos{};
  int method = 0;
  unsigned long flag = 0;
  std::uint64_t compressed = 0;
};

namespace {

std::string unzipError(int code) {
  switch (code) {
    case UNZ_ERRNO:
      return "an I/O error";
    case UNZ_PARAMERROR:
      return "a parameter error";
    case UNZ_BADZIPFILE:
      return "a malformed zip structure";
    case UNZ_INTERNALERROR:
      return "an internal minizip error";
    case UNZ_CRCERROR:
      return "a CRC mismatch";
    case Z_DATA_ERROR:
      return "corrupt deflate data";
    case Z_MEM_ERROR:
      return "out of memory while inflating";
    case Z_BUF_ERROR:
      return "a truncated deflate stream";
    default:
      return "minizip error " + std::to_string(code);
  }
}

// Whether the file ends in a complete end-of-central-directory record (with its comment).
// minizip reads the record's last fields past the end of a truncated file as zeros.
bool endsInCentralDirectoryRecord(const fs::path& path, std::uintmax_t size) {
  constexpr std::uintmax_t kRecord = 22, kMaxComment = 0xffff;
  if (size < kRecord) return false;
  const std::uintmax_t tail = std::min(size, kRecord + kMaxComment);
  std::ifstream in(path, std::ios::binary);
  in.seekg(std::streamoff(size - tail));
  std::string bytes(std::size_t(tail), '\0');
  in.read(bytes.data(), std::streamsize(tail));
  if (std::uintmax_t(in.gcount()) != tail) return false;
  for (std::size_t at = std::size_t(tail - kRecord) + 1; at-- > 0;) {
    if (bytes.compare(at, 4, "PK\5\6") != 0) continue;
    const std::size_t comment =
        std::size_t(std::uint8_t(bytes[at + 20])) | std::size_t(std::uint8_t(bytes[at + 21])) << 8;
    if (at + kRecord + comment == tail) return true;
  }
  return false;
}

}  // namespace

ZipArchive::ZipArchive(const fs::path& path) : path_(path) {
  const std::uintmax_t size = requireReadableFile(path, "zip archive");
  fileSize_ = size;
  if (!endsInCentralDirectoryRecord(path, size))
    throw InputError(path.string(),
                     "is not a readable zip archive (truncated, or not a zip file: it does not end "
                     "in a complete end of central directory record)");
  zip_ = unzOpen64(path.c_str());
  if (!zip_)
    throw InputError(path.string(),
                     "is not a readable zip archive (truncated, or not a zip file: its end of "
                     "central directory is missing or malformed)");
  unz_global_info64 global{};
  int rc = unzGetGlobalInfo64(zip_, &global);
  if (rc != UNZ_OK) {
    unzClose(zip_);
    throw InputError(path.string(), "zip central directory unreadable: " + unzipError(rc));
  }
  std::set<std::string> seen;
  try {
    for (rc = unzGoToFirstFile(zip_); rc == UNZ_OK; rc = unzGoToNextFile(zip_)) {
      unz_file_info64 info{};
      rc = unzGetCurrentFileInfo64(zip_, &info, nullptr, 0, nullptr, 0, nullptr, 0);
      if (rc != UNZ_OK) break;
      std::string name(info.size_filename, '\0');
      rc = unzGetCurrentFileInfo64(zip_, &info, name.data(), uLong(name.size()), nullptr, 0,
                                   nullptr, 0);
      if (rc != UNZ_OK) break;
      if (!seen.insert(name).second)
        throw InputError(path.string(), "the zip archive holds two entries named '" + name + "'");
      Located where;
      rc = unzGetFilePos64(zip_, &where.pos);
      if (rc != UNZ_OK) break;
      where.method = int(info.compression_method);
      where.flag = info.flag;
      where.compressed = info.compressed_size;
      entries_.push_back({name, info.uncompressed_size});
      positions_.push_back(where);
    }
    if (rc != UNZ_END_OF_LIST_OF_FILE)
      throw InputError(path.string(), "zip central directory unreadable after " +
                                          std::to_string(entries_.size()) +
                                          " entries: " + unzipError(rc));
    if (global.number_entry != entries_.size())
      throw InputError(path.string(), "the zip directory announces " +
                                          std::to_string(global.number_entry) +
                                          " entries but lists " + std::to_string(entries_.size()));
  } catch (...) {
    unzClose(zip_);
    throw;
  }
}

ZipArchive::~ZipArchive() {
  if (zip_) unzClose(zip_);
}

const ZipEntry* ZipArchive::find(const std::string& name) const {
  for (const ZipEntry& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

std::string ZipArchive::read(const ZipEntry& entry) const {
  const std::size_t index = std::size_t(&entry - entries_.data());
  if (index >= entries_.size()) throw Error("ZipArchive::read: entry of another archive");
  const Located& where = positions_[index];
  const std::string what = "zip entry '" + entry.name + "'";
  if (where.flag & 1u) throw InputError(path_.string(), what + " is encrypted");
  if (where.method != 0 && where.method != Z_DEFLATED)
    throw InputError(path_.string(), what + " uses compression method " +
                                         std::to_string(where.method) +
                                         "; only stored (0) and deflated (8) are supported");
  // The declared size is what gets allocated: it must be one the compressed bytes, which the
  // file must hold, can produce (stored: equal; deflate: at most 1032:1).
  if (where.compressed > fileSize_)
    throw InputError(path_.string(), what + " declares " + std::to_string(where.compressed) +
                                         " compressed bytes, more than the archive's " +
                                         std::to_string(fileSize_));
  if (where.method == 0 && where.compressed != entry.size)
    throw InputError(path_.string(), what + " is stored but declares " +
                                         std::to_string(entry.size) + " bytes from " +
                                         std::to_string(where.compressed));
  if (where.method == Z_DEFLATED && entry.size > where.compressed * 1032 + 1024)
    throw InputError(path_.string(), what + " declares " + std::to_string(entry.size) +
                                         " bytes from " + std::to_string(where.compressed) +
                                         " deflated, beyond deflate's 1032:1 limit");
  unz64_file_pos pos = where.pos;
  int rc = unzGoToFilePos64(zip_, &pos);
  if (rc == UNZ_OK) rc = unzOpenCurrentFile(zip_);
  if (rc != UNZ_OK) throw InputError(path_.string(), what + " cannot be opened: " + unzipError(rc));
  std::string bytes;
  try {
    bytes.resize(std::size_t(entry.size));
    std::uint64_t done = 0;
    while (done < entry.size) {
      const unsigned chunk = unsigned(std::min<std::uint64_t>(entry.size - done, 1u << 30));
      const int got = unzReadCurrentFile(zip_, bytes.data() + done, chunk);
      if (got < 0)
        throw InputError(path_.string(), what + " is corrupt after " + std::to_string(done) +
                                             " of " + std::to_string(entry.size) +
                                             " bytes: " + unzipError(got));
      if (got == 0)
        throw InputError(path_.string(), what + " ends after " + std::to_string(done) +
                                             " bytes; the zip directory declares " +
                                             std::to_string(entry.size));
      done += std::uint64_t(got);
    }
    char extra = 0;
    const int more = unzReadCurrentFile(zip_, &extra, 1);
    if (more != 0)
      throw InputError(path_.string(),
                       what + (more > 0 ? " holds more than the " : " is corrupt past the ") +
                           std::to_string(entry.size) + " bytes its zip directory entry declares");
  } catch (...) {
    unzCloseCurrentFile(zip_);
    throw;
  }
  rc = unzCloseCurrentFile(zip_);
  if (rc != UNZ_OK) throw InputError(path_.string(), what + ": " + unzipError(rc));
  return bytes;
}

}  // namespace easel::io
