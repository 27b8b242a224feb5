#include "data/io/dicom_meta_check.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>

#include "data/error.h"

namespace easel::dicom {

namespace {

constexpr std::array<std::string_view, 34> kVrs = {
    "AE", "AS", "AT", "CS", "DA", "DS", "DT", "FD", "FL", "IS", "LO", "LT",
    "OB", "OD", "OF", "OL", "OV", "OW", "PN", "SH", "SL", "SQ", "SS", "ST",
    "SV", "TM", "UC", "UI", "UL", "UN", "UR", "US", "UT", "UV"};

// VRs whose explicit-VR element has 2 reserved bytes and a 4-byte length.
bool longLength(std::string_view vr) {
  for (std::string_view l :
       {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"})
    if (vr == l) return true;
  return false;
}

std::string hex4(unsigned v) {
  char t[8];
  std::snprintf(t, sizeof t, "%04X", v & 0xFFFFu);
  return t;
}

}  // namespace

void validateDicomMetaInformation(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  // The meta group is small; 64 KiB holds any real one.
  std::string b(65536, '\0');
  in.read(b.data(), std::streamsize(b.size()));
  b.resize(std::size_t(in.gcount()));
  if (b.size() < 132 || b.compare(128, 4, "DICM") != 0) return;
  auto u16 = [&](std::size_t at) {
    return unsigned(static_cast<unsigned char>(b[at])) |
           unsigned(static_cast<unsigned char>(b[at + 1])) << 8;
  };
  auto u32 = [&](std::size_t at) {
    return std::uint32_t(u16(at)) | std::uint32_t(u16(at + 2)) << 16;
  };
  auto fail = [&](const std::string& m) -> void {
    throw InputError(path.string(), "DICOM file meta information: " + m + " (damaged file?)");
  };
  std::size_t at = 132;
  while (at + 8 <= b.size() && u16(at) == 0x0002) {
    const unsigned element = u16(at + 2);
    const std::string_view vr(b.data() + at + 4, 2);
    bool known = false;
    for (std::string_view v : kVrs) known = known || v == vr;
    const std::string where = "element (0002," + hex4(element) + ")";
    if (!known) {
      std::string shown;
      for (char c : vr) shown += (c >= 0x20 && c < 0x7F) ? c : '?';
      fail(where + " has VR '" + shown + "', which is not a DICOM VR");
    }
    std::uint64_t length = 0, header = 8;
    if (longLength(vr)) {
      if (at + 12 > b.size()) fail(where + " is cut off");
      length = u32(at + 8);
      header = 12;
    } else {
      length = u16(at + 6);
    }
    if (length == 0xFFFFFFFFu)
      fail(where + " has an undefined length, which group 0002 may not have");
    if (at + header + length > b.size()) fail(where + " runs past the end of the meta information");
    at += std::size_t(header + length);
  }
}

}  // namespace easel::dicom
