// A folder of DICOM files through the series loader (data/io/dicom_scan, dicom_series): the
// directory scan, grouping into series, slice geometry and pixel decoding. The input is split
// at each "EASELSLICE" into the files of one scratch folder. A series that loads must be what
// it says; listing the folder must agree with loading it.
#include <algorithm>
#include <string_view>

#include "data/io/dicom_series.h"
#include "data/io/load_volume.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace easel;
  namespace fs = std::filesystem;
  static const fs::path dir = fuzz::scratchFile("-dicom-folder");
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view kSeparator = "EASELSLICE";
  std::size_t begin = 0;
  for (int n = 0; n < 16; ++n) {
    const std::size_t end = std::min(input.find(kSeparator, begin), input.size());
    std::ofstream(dir / ("s" + std::to_string(n) + ".dcm"), std::ios::binary)
        .write(input.data() + begin, std::streamsize(end - begin));
    if (end == input.size()) break;
    begin = end + kSeparator.size();
  }
  bool listed = false;
  try {
    listed = !listDicomSeries(dir).empty();
  } catch (const Error&) {
  }
  try {
    fuzz::requireConsistentVolume(loadVolume(dir));
    fuzz::require(listed, "a folder that loads lists at least one series");
  } catch (const Error&) {
  }
  return 0;
}
