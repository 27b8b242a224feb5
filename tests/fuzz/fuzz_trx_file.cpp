// TRX streamline files through loadTrx (data/io/trx_file.cpp): Easel's zip reader over minizip,
// header.json through the JSON helpers, and the entry checks. The first byte picks the form:
// even, the rest is a .trx zip archive; odd, the rest is a TRX directory, split at each
// "EASELENTRY" into files, each "<name>\n<bytes>". A TRX that loads is what it says: every
// streamline indexes vertices it has, in order, and every position is finite.
#include <cmath>
#include <string_view>

#include "data/io/trx_file.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

// Names of the directory form kept to one plain file name each.
std::string entryName(std::string_view raw) {
  std::string name;
  for (char c : raw.substr(0, 64))
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
        c == '_' || c == '-')
      name += c;
  return name.empty() || name == "." || name == ".." ? "unnamed" : name;
}

std::filesystem::path writeDirectory(std::string_view input) {
  namespace fs = std::filesystem;
  static const fs::path dir = easel::fuzz::scratchFile("-trx-folder.trx");
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  constexpr std::string_view kSeparator = "EASELENTRY";
  std::size_t begin = 0;
  for (int n = 0; n < 16; ++n) {
    const std::size_t end = std::min(input.find(kSeparator, begin), input.size());
    const std::string_view file = input.substr(begin, end - begin);
    const std::size_t newline = std::min(file.find('\n'), file.size());
    const std::string_view body = file.substr(std::min(newline + 1, file.size()));
    std::ofstream(dir / entryName(file.substr(0, newline)), std::ios::binary)
        .write(body.data(), std::streamsize(body.size()));
    if (end == input.size()) break;
    begin = end + kSeparator.size();
  }
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace easel;
  if (size == 0) return 0;
  const std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  const std::filesystem::path path =
      data[0] % 2 == 0 ? fuzz::writeScratch(data + 1, size - 1, ".trx") : writeDirectory(rest);
  try {
    const Mesh m = loadTrx(path);
    fuzz::require(m.triangles.empty() && m.normals.empty(), "streamlines only");
    fuzz::require(!m.polylines.empty(), "at least one streamline");
    std::size_t next = 0;
    for (const auto& line : m.polylines)
      for (std::uint32_t i : line)
        fuzz::require(i == next++, "streamlines index vertices in order");
    fuzz::require(next == m.positions.size(), "the streamlines use every vertex");
    for (const auto& p : m.positions)
      fuzz::require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z),
                    "finite positions");
  } catch (const Error&) {
  }
  return 0;
}
