#pragma once
// Test files written with VTK's own writers (kept out of the test sources so that only this
// file pays for VTK's headers).
#include <array>
#include <filesystem>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "data/mesh.h"

namespace easel::test {

struct VtkImageSpec {
  std::array<int, 3> dims{4, 5, 6};
  std::array<int, 3> extentStart{0, 0, 0};
  glm::dvec3 spacing{1.0};
  glm::dvec3 origin{0.0};
  glm::dmat3 direction{1.0};
  std::vector<float> values;  // x fastest; written as float32
};

enum class XmlMode { Ascii, Binary, Appended, Compressed };
void writeVti(const std::filesystem::path& path, const VtkImageSpec& spec, XmlMode mode);
// Legacy STRUCTURED_POINTS (VTK 9.1 writes no direction: spec.direction is ignored).
void writeLegacyImage(const std::filesystem::path& path, const VtkImageSpec& spec, bool binary);

// An octahedron (6 points, 8 triangles) with unit outward normals.
Mesh octahedron();
enum class MeshFormat { StlAscii, StlBinary, Obj, Ply, Vtp, LegacyVtk };
// Writes octahedron() (normals where the format keeps them).
void writeOctahedron(const std::filesystem::path& path, MeshFormat format);
// Two polylines (3 and 4 points) and no polygons, as legacy .vtk or .vtp.
void writePolylines(const std::filesystem::path& path, bool xml);
// Points only (vertices, no polygons or lines), as .vtp.
void writePointCloud(const std::filesystem::path& path);

}  // namespace easel::test
