#include "data/io/nifti_header_check.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>

#include "data/error.h"

namespace easel::io {

namespace {

template <class T>
T field(const std::array<unsigned char, 348>& h, std::size_t offset, bool swap) {
  std::array<unsigned char, sizeof(T)> b;
  std::memcpy(b.data(), h.data() + offset, sizeof(T));
  if (swap) std::reverse(b.begin(), b.end());
  T v;
  std::memcpy(&v, b.data(), sizeof(T));
  return v;
}

// NIfTI-1 datatypes and their bits per voxel.
int bitsOf(int datatype) {
  switch (datatype) {
    case 2:
    case 256:
      return 8;  // uint8, int8
    case 4:
    case 512:
      return 16;  // int16, uint16
    case 8:
    case 16:
    case 768:
      return 32;  // int32, float32, uint32
    case 64:
    case 1024:
    case 1280:
    case 32:
      return 64;  // float64, int64, uint64, complex64
    case 128:
      return 24;  // rgb24
    case 2304:
      return 32;  // rgba32
    case 1536:
    case 1792:
      return 128;  // float128, complex128
    case 2048:
      return 256;  // complex256
    default:
      return 0;
  }
}

}  // namespace

void validateNiftiHeader(const std::filesystem::path& path, std::uintmax_t fileSize,
                         bool compressed) {
  auto fail = [&](const std::string& m) { throw InputError(path.string(), "NIfTI header: " + m); };
  std::array<unsigned char, 348> h{};
  gzFile in = gzopen(path.c_str(), "rb");
  if (!in) fail("cannot be opened for reading");
  const int got = gzread(in, h.data(), unsigned(h.size()));
  gzclose(in);
  if (got < 4) fail("the file is shorter than a header (truncated?)");
  const std::int32_t size = field<std::int32_t>(h, 0, false);
  const bool swap = size == 0x5C010000 || size == 0x1C020000;
  const std::int32_t sizeOfHeader = swap ? field<std::int32_t>(h, 0, true) : size;
  if (sizeOfHeader == 540) return;  // NIfTI-2: vtkNIFTIImageReader checks it
  if (sizeOfHeader != 348)
    fail("sizeof_hdr is " + std::to_string(sizeOfHeader) + ", not 348 (not a NIfTI-1 file?)");
  if (got < 348) fail("the header is cut short at " + std::to_string(got) + " bytes (truncated)");
  const std::string magic(reinterpret_cast<const char*>(h.data()) + 344, 3);
  if (magic != "n+1" && magic != "ni1")
    fail("magic is '" + std::string(magic.c_str()) + "', not 'n+1' (not a NIfTI-1 file?)");
  const int rank = field<std::int16_t>(h, 40, swap);
  if (rank < 1 || rank > 7) fail("dim[0] = " + std::to_string(rank) + " is outside 1..7");
  for (int a = 1; a <= rank; ++a)
    if (field<std::int16_t>(h, 40 + 2 * std::size_t(a), swap) < 1)
      fail("dim[" + std::to_string(a) +
           "] = " + std::to_string(field<std::int16_t>(h, 40 + 2 * std::size_t(a), swap)) +
           " is not a positive extent");
  const int datatype = field<std::int16_t>(h, 70, swap), bitpix = field<std::int16_t>(h, 72, swap);
  const int bits = bitsOf(datatype);
  if (bits == 0) fail("datatype " + std::to_string(datatype) + " is unknown");
  if (bitpix != bits)
    fail("bitpix " + std::to_string(bitpix) + " does not match datatype " +
         std::to_string(datatype) + " (" + std::to_string(bits) + " bits)");
  const float offset = field<float>(h, 108, swap);
  if (magic == "n+1") {
    if (!(offset >= 352.0f)) fail("vox_offset " + std::to_string(offset) + " is below 352");
    // No volume Easel reads is larger than 16 GiB: an offset past that is a corrupt header.
    if (!(double(offset) <= double(std::uintmax_t{1} << 34)))
      fail("vox_offset " + std::to_string(offset) + " is absurd (corrupt header?)");
    if (!compressed && !(double(offset) <= double(fileSize)))
      fail("vox_offset " + std::to_string(offset) + " is past the end of the file (" +
           std::to_string(fileSize) + " bytes)");
  }
}

}  // namespace easel::io
