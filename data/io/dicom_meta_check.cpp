#include "data/io/dicom_meta_check.h"

#include <vtkDICOMVR.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "data/error.h"
#include "data/io/file_checks.h"

namespace easel::dicom {

namespace {

// vtk-dicom's own table of VRs, less the two it keeps for dictionary entries only (OX for OB
// or OW, XS for SS or US), which no data element may carry.
vtkDICOMVR dataElementVr(const char* text) {
  const vtkDICOMVR vr(text);
  return vr == vtkDICOMVR::OX || vr == vtkDICOMVR::XS ? vtkDICOMVR() : vr;
}

std::string hex4(unsigned v) {
  char t[8];
  std::snprintf(t, sizeof t, "%04X", v & 0xFFFFu);
  return t;
}

}  // namespace

void validateDicomMetaInformation(const std::filesystem::path& path) {
  // The meta group is small; 64 KiB holds any real one.
  const std::string b = io::readFilePrefix(path, 65536);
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
    const vtkDICOMVR vr = dataElementVr(b.data() + at + 4);
    const std::string where = "element (0002," + hex4(element) + ")";
    if (!vr.IsValid()) {
      std::string shown;
      for (char c : std::string_view(b.data() + at + 4, 2))
        shown += (c >= 0x20 && c < 0x7F) ? c : '?';
      fail(where + " has VR '" + shown + "', which is not a DICOM VR");
    }
    std::uint64_t length = 0, header = 8;
    if (vr.HasLongVL()) {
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
