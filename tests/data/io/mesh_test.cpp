// Meshes written with VTK's writers and read back: same triangles (as position triples, since
// STL merging renumbers points), normals where the format keeps them, polylines kept.
#include <algorithm>
#include <set>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "tests/data/io/io_test_util.h"
#include "tests/data/io/vtk_test_writers.h"

namespace easel::test {
namespace {

namespace fs = std::filesystem;

using Tri = std::array<std::array<float, 3>, 3>;

// Triangles as vertex positions, rotated so the smallest vertex comes first (orientation kept).
std::multiset<Tri> triangleSet(const Mesh& m) {
  std::multiset<Tri> out;
  for (const auto& t : m.triangles) {
    Tri tri;
    for (int c = 0; c < 3; ++c) {
      const glm::vec3& p = m.positions.at(t[c]);
      tri[c] = {p.x, p.y, p.z};
    }
    const auto first = std::min_element(tri.begin(), tri.end()) - tri.begin();
    std::rotate(tri.begin(), tri.begin() + first, tri.end());
    out.insert(tri);
  }
  return out;
}

struct MeshCase {
  const char* file;
  MeshFormat format;
  bool normals;
};

class IoMeshRoundTrip : public ::testing::TestWithParam<MeshCase> {};

TEST_P(IoMeshRoundTrip, TrianglesAndNormalsSurvive) {
  TempDir dir;
  const auto path = dir / GetParam().file;
  writeOctahedron(path, GetParam().format);
  const Mesh m = loadMesh(path);
  const Mesh ref = octahedron();
  EXPECT_EQ(m.source, path.string());
  EXPECT_EQ(m.triangles.size(), 8u);
  EXPECT_EQ(triangleSet(m), triangleSet(ref));
  EXPECT_TRUE(m.polylines.empty());
  if (GetParam().normals) {
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i)
      EXPECT_LT(glm::length(m.normals[i] - m.positions[i]), 1e-6f) << "normal " << i;  // unit octahedron
  } else {
    EXPECT_TRUE(m.normals.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Io, IoMeshRoundTrip,
                         ::testing::Values(MeshCase{"a.stl", MeshFormat::StlAscii, false},
                                           MeshCase{"b.stl", MeshFormat::StlBinary, false},
                                           MeshCase{"m.obj", MeshFormat::Obj, true},
                                           MeshCase{"m.ply", MeshFormat::Ply, false},  // VTK's writer drops normals
                                           MeshCase{"m.vtp", MeshFormat::Vtp, true},
                                           MeshCase{"m.vtk", MeshFormat::LegacyVtk, true}));

TEST(IoMesh, PlyNormalsAndQuadsWrittenByHand) {
  TempDir dir;
  writeBytes(dir / "q.ply",
             "ply\nformat ascii 1.0\ncomment a unit square as one quad\nelement vertex 4\n"
             "property float x\nproperty float y\nproperty float z\n"
             "property float nx\nproperty float ny\nproperty float nz\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
             "0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n4 0 1 2 3\n");
  const Mesh m = loadMesh(dir / "q.ply");
  EXPECT_EQ(m.triangles.size(), 2u);  // the quad, triangulated
  ASSERT_EQ(m.normals.size(), 4u);
  EXPECT_EQ(m.normals[2], glm::vec3(0, 0, 1));
  std::set<std::uint32_t> used;
  for (const auto& t : m.triangles) used.insert(t.begin(), t.end());
  EXPECT_EQ(used.size(), 4u);

  writeBytes(dir / "bad.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  try {
    loadMesh(dir / "bad.ply");
    FAIL() << "face index 7 of 3 vertices accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("uses vertex 7 of 3"), std::string::npos) << e.what();
  }
}

TEST(IoMesh, StlVerticesAreMerged) {
  TempDir dir;
  writeOctahedron(dir / "o.stl", MeshFormat::StlBinary);
  EXPECT_EQ(loadMesh(dir / "o.stl").positions.size(), 6u);
}

TEST(IoMesh, PolylinesAreKept) {
  TempDir dir;
  for (bool xml : {false, true}) {
    const auto path = dir / (xml ? "l.vtp" : "l.vtk");
    writePolylines(path, xml);
    const Mesh m = loadMesh(path);
    EXPECT_TRUE(m.triangles.empty());
    ASSERT_EQ(m.polylines.size(), 2u) << path;
    EXPECT_EQ(m.polylines[0], (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(m.polylines[1], (std::vector<std::uint32_t>{3, 4, 5, 6}));
    EXPECT_EQ(m.positions[5], glm::vec3(5, 10, -5));
  }
}

// loadMesh(path) must throw an InputError naming `path` and holding `part`, with nothing printed.
void expectMeshRefused(const fs::path& path, const std::string& part) {
  ::testing::internal::CaptureStderr();
  try {
    loadMesh(path);
    ADD_FAILURE() << path << " accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path.string());
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << path;
}

TEST(IoMesh, Errors) {
  TempDir dir;
  writeBytes(dir / "e.stl", "");
  expectMeshRefused(dir / "e.stl", "empty");
  expectMeshRefused(dir / "missing.obj", "not found");
  writeBytes(dir / "m.xyz", "x");
  expectMeshRefused(dir / "m.xyz", ".stl .obj .ply .vtp .vtk");
  writePointCloud(dir / "points.vtp");
  expectMeshRefused(dir / "points.vtp", "no polygons or lines");
  writeBytes(dir / "cut.vtp", "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"><PolyData>");
  expectMeshRefused(dir / "cut.vtp", "truncated");
  writeBytes(dir / "garbage.vtp", "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"><broken </VTKFile>");
  expectMeshRefused(dir / "garbage.vtp", "vtkXMLPolyDataReader");
  writeBytes(dir / "garbage.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 99\nend_header\n");
  expectMeshRefused(dir / "garbage.ply", "garbage.ply");

  VtkImageSpec img;
  img.values = codedVoxels<float>(img.dims);
  writeLegacyImage(dir / "volume.vtk", img, true);
  expectMeshRefused(dir / "volume.vtk", "not a legacy VTK POLYDATA");

  // Cell sections cut short or pointing past the points: vtkPolyDataReader 9.1 dereferences a
  // null pointer on the first (found by tests/fuzz/fuzz_mesh_file.cpp).
  const std::string head =
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
      "0 0 0 1 0 0 0 1 0\n";
  writeBytes(dir / "cut.vtk", head + "POLYGONS 1 2\n");
  expectMeshRefused(dir / "cut.vtk", "POLYGONS declares 2 values; found 0");
  writeBytes(dir / "paren.vtk", head + "POLYGONS 1 4)\n3 0 1 2\n");  // found by fuzz_mesh_file
  expectMeshRefused(dir / "paren.vtk", "bad POLYGONS line 'POLYGONS 1 4)'");
  writeBytes(dir / "far.vtk", head + "POLYGONS 1 4\n3 0 1 7\n");
  expectMeshRefused(dir / "far.vtk", "indexes point 7 of 3");
  writeBytes(dir / "few.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n"
                              "POINTS 3 float\n0 0 0 1 0\n");
  expectMeshRefused(dir / "few.vtk", "POINTS declares 9 values; found 5");
  writeBytes(dir / "v5.vtk", "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\n"
                             "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 2 3\n"
                             "OFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1\n");
  expectMeshRefused(dir / "v5.vtk", "POLYGONS CONNECTIVITY declares 3 values; found 2");
  // vtkPolyDataReader picks the cell layout by the version line and trusts the offsets: a
  // damaged version or an offset that steps back made it crash (found by the fault-injection
  // test, tests/data/io/fault_injection_test.cpp).
  const std::string v5 = "ASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
                         "POLYGONS 3 6\nOFFSETS vtktypeint64\n";
  writeBytes(dir / "version.vtk", "# vtk DataFile Version!5.1\nt\n" + v5 + "0 3 6\nCONNECTIVITY vtktypeint64\n0 1 2 0 1 2\n");
  expectMeshRefused(dir / "version.vtk", "cannot read the version in '# vtk DataFile Version!5.1'");
  writeBytes(dir / "back.vtk", "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
                               "0 0 0 1 0 0 0 1 0\nPOLYGONS 4 6\nOFFSETS vtktypeint64\n0 4 2 6\n"
                               "CONNECTIVITY vtktypeint64\n0 1 2 0 1 2\n");
  expectMeshRefused(dir / "back.vtk", "OFFSETS step back at cell 1 (4 then 2)");
  writeBytes(dir / "old.vtk", "# vtk DataFile Version 4.2\nt\n" + v5 + "0 3 6\nCONNECTIVITY vtktypeint64\n0 1 2 0 1 2\n");
  expectMeshRefused(dir / "old.vtk", "OFFSETS in a file of version below 5");
  // vtkOBJReader keeps a face whose vertex was never read (found by fuzz_mesh_file.cpp).
  writeBytes(dir / "face.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
  expectMeshRefused(dir / "face.obj", "OBJ line 3: '3' names a vertex");
  writeBytes(dir / "texture.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2/3 3\n");
  expectMeshRefused(dir / "texture.obj", "0 texture coordinates");
  // An ASCII PLY record is one line of numbers (vtkPLYReader freed memory it never allocated
  // on one spread over lines; found by fuzz_mesh_file.cpp).
  const std::string plyHead =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  writeBytes(dir / "split.ply", plyHead + "0 0\n0 1 0 0\n0 1 0\n3 0 1 2\n");
  expectMeshRefused(dir / "split.ply", "record 0 has too few values on its line");
  writeBytes(dir / "word.ply", plyHead + "0 0 0\n1 0 0\n0 1 0\n3 0 1t 2\n");
  expectMeshRefused(dir / "word.ply", "'1t' is not a number");
  writeBytes(dir / "vtab.ply", plyHead + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\v\n");
  expectMeshRefused(dir / "vtab.ply", "holds a control character");
  std::string misnamed = plyHead;
  misnamed.replace(misnamed.find("vertex_indices"), 14, "veptex_indices");
  writeBytes(dir / "misnamed.ply", misnamed + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expectMeshRefused(dir / "misnamed.ply", "element 'face' has no 'vertex_indices' list");
  std::string binaryHeader = plyHead;
  binaryHeader[plyHead.find("face")] = '\xc0';
  writeBytes(dir / "byte.ply", binaryHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expectMeshRefused(dir / "byte.ply", "not ASCII text");
}

// vtkPLYReader 9.1 crashes on a vertex element that names y twice and x never (found by the
// fault-injection test).
TEST(IoMesh, PlyPropertyNamedTwiceIsRefused) {
  TempDir dir;
  writeBytes(dir / "twice.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float y\nproperty float y\n"
             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
             "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expectMeshRefused(dir / "twice.ply", "property 'y' appears twice in element 'vertex'");
}

// vtkXMLPolyDataReader 9.1 leaks what it read when the points lose their NumberOfComponents
// (one flipped letter; found by the sanitized fault-injection test).
TEST(IoMesh, VtpPointsThatAreNotThreeVectorsAreRefused) {
  TempDir dir;
  writeOctahedron(dir / "m.vtp", MeshFormat::Vtp);
  std::string text = readBytes(dir / "m.vtp");
  const std::string from = "Name=\"Points\" NumberOfComponents=\"3\"";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "Name=\"Points\" NumbesOfComponents=\"3\"");
  writeBytes(dir / "bad.vtp", text);
  expectMeshRefused(dir / "bad.vtp", "NumberOfComponents 1 (missing or damaged attribute?)");
}

TEST(IoMesh, TruncatedFilesAreErrors) {
  TempDir dir;
  for (auto [name, format] : {std::pair{"b.stl", MeshFormat::StlBinary}, std::pair{"a.stl", MeshFormat::StlAscii},
                              std::pair{"m.ply", MeshFormat::Ply}, std::pair{"m.vtp", MeshFormat::Vtp}}) {
    const auto path = dir / name;
    writeOctahedron(path, format);
    const std::string full = readBytes(path);
    for (std::size_t cut : {std::size_t(3), full.size() / 2, full.size() - 10}) {
      writeBytes(path, full.substr(0, cut));
      ::testing::internal::CaptureStderr();
      EXPECT_THROW(loadMesh(path), InputError) << name << " cut at " << cut << " of " << full.size();
      EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << name << " cut at " << cut;
    }
  }
}

}  // namespace
}  // namespace easel::test
