// Whole volume files through loadVolume (data/io/load_volume.cpp): Easel's checks in front of
// each VTK reader, the reader, and the conversion. The first byte picks the format; the rest is
// the file. A volume that loads must be what it says: positive dimensions and exactly the bytes
// its dimensions, type and channels need.
#include "data/io/load_volume.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace easel;
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".nii", ".nrrd", ".mha", ".vtk", ".vti", ".dcm"};
  const std::string ext = kExtensions[data[0] % (sizeof kExtensions / sizeof *kExtensions)];
  const auto path = fuzz::writeScratch(data + 1, size - 1, ext);
  try {
    fuzz::requireConsistentVolume(loadVolume(path));
  } catch (const Error&) {
  }
  return 0;
}
