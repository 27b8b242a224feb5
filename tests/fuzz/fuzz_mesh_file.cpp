// Mesh files through loadMesh (data/io/load_mesh.cpp): Easel's structural checks in front of
// VTK's STL, PLY, OBJ, legacy and XML poly-data readers. The first byte picks the format; the
// rest is the file. A mesh that loads indexes only vertices it has.
#include "data/io/load_volume.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace easel;
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".stl", ".ply", ".obj", ".vtk", ".vtp"};
  const std::string ext = kExtensions[data[0] % (sizeof kExtensions / sizeof *kExtensions)];
  const auto path = fuzz::writeScratch(data + 1, size - 1, ext);
  try {
    const Mesh m = loadMesh(path);
    for (const auto& t : m.triangles)
      for (std::uint32_t i : t) fuzz::require(i < m.positions.size(), "triangles index vertices");
    for (const auto& line : m.polylines)
      for (std::uint32_t i : line) fuzz::require(i < m.positions.size(), "lines index vertices");
    fuzz::require(m.normals.empty() || m.normals.size() == m.positions.size(),
                  "one normal per vertex");
  } catch (const Error&) {
  }
  return 0;
}
