// The header parsers Easel runs before any reader sees a file (data/io): NRRD and MetaImage
// headers. The first byte picks the parser, the rest is the header text.
#include "data/io/metaimage_header.h"
#include "data/io/nrrd_header.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace easel;
  if (size == 0) return 0;
  const std::string text = fuzz::text(data + 1, size - 1);
  try {
    if (data[0] & 1)
      io::parseMetaImageHeader(text, "/fuzz/header.mhd");
    else
      io::parseNrrdHeader(text, "/fuzz/header.nhdr");
  } catch (const Error&) {
  }
  return 0;
}
