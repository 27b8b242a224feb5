#pragma once
// The files of a TRX: the entries of its zip archive or the files of its directory, listed by
// name and size and read whole, so that the TRX reader does not care which form it was given.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace easel::io {

class ZipArchive;

class TrxEntries {
 public:
  // A directory is read as a TRX directory, anything else as a zip archive (InputError if it
  // is neither).
  explicit TrxEntries(const std::filesystem::path& path);
  ~TrxEntries();
  TrxEntries(const TrxEntries&) = delete;
  TrxEntries& operator=(const TrxEntries&) = delete;

  bool isZip() const { return zip_ != nullptr; }
  const std::filesystem::path& path() const { return path_; }
  // Names of the regular files at the top level ("header.json", "positions.3.float32");
  // folders (dps/, dpv/, groups/, ...) and what is inside them are left out.
  const std::vector<std::string>& topLevelNames() const { return names_; }
  // Size of a top-level file; nullopt when there is none of that name.
  std::optional<std::uint64_t> size(const std::string& name) const;
  // The whole file; its size must be size(name), which the caller has checked.
  std::string read(const std::string& name) const;

 private:
  std::filesystem::path path_;
  std::unique_ptr<ZipArchive> zip_;
  std::vector<std::string> names_;
  std::vector<std::uint64_t> sizes_;
};

}  // namespace easel::io
