// Imported TF formats (tf/import): ParaView colour-map JSON and 3D Slicer volume properties.
// The first byte picks the format, the rest is the file.
#include "tests/fuzz/fuzz_input.h"
#include "tf/import/paraview_colormap.h"
#include "tf/import/slicer_volume_property.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace easel;
  if (size == 0) return 0;
  const std::string text = fuzz::text(data + 1, size - 1);
  try {
    if (data[0] & 1)
      parseSlicerVolumeProperty(text, "fuzz.vp");
    else
      parseParaViewColorMap(text, "fuzz.json");
  } catch (const Error&) {
  }
  return 0;
}
