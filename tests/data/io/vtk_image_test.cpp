// VTK's own image formats: .vti keeps a direction matrix and extents that need not start at 0;
// legacy .vtk structured points keep origin and spacing.
#include <cmath>

#include <gtest/gtest.h>

#include <cstring>

#include <vtkBitArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkXMLImageDataWriter.h>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "tests/data/io/io_test_util.h"
#include "tests/data/io/vtk_test_writers.h"

namespace easel::test {
namespace {

constexpr std::array<int, 3> kDims{4, 5, 6};

VtkImageSpec obliqueSpec() {
  VtkImageSpec s;
  s.dims = kDims;
  s.extentStart = {2, -1, 3};
  s.spacing = {0.5, 0.75, 1.25};
  s.origin = {10, -20, 30};
  // A rotation by atan(4/3) about z.
  s.direction = glm::dmat3(glm::dvec3(0.6, 0.8, 0), glm::dvec3(-0.8, 0.6, 0), glm::dvec3(0, 0, 1));
  s.values = codedVoxels<float>(kDims);
  return s;
}

// World point of the first stored voxel: VTK places structured index (i,j,k) at
// origin + D (ijk * spacing), and the first voxel has the extent's start index.
glm::dmat4 expectedGeometry(const VtkImageSpec& s) {
  glm::dmat3 l;
  for (int a = 0; a < 3; ++a) l[a] = s.direction[a] * s.spacing[a];
  const glm::dvec3 start(s.extentStart[0], s.extentStart[1], s.extentStart[2]);
  return affine(l, s.origin + l * start);
}

class IoVtiModes : public ::testing::TestWithParam<XmlMode> {};

TEST_P(IoVtiModes, DirectionSpacingOriginAndExtentRoundTrip) {
  TempDir dir;
  const VtkImageSpec s = obliqueSpec();
  writeVti(dir / "v.vti", s, GetParam());
  const Volume v = loadVolume(dir / "v.vti");
  EXPECT_EQ(v.type(), VoxelType::F32);
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, expectedGeometry(s), 1e-9));
  EXPECT_TRUE(matricesNear(v.voxelToWorld, expectedGeometry(s), 1e-12));
  EXPECT_EQ(v.frameNote, "LPS");
  EXPECT_EQ(v.source, (dir / "v.vti").string());
}

INSTANTIATE_TEST_SUITE_P(Io, IoVtiModes,
                         ::testing::Values(XmlMode::Ascii, XmlMode::Binary, XmlMode::Appended, XmlMode::Compressed));

TEST(IoLegacyVtk, SpacingAndOriginRoundTripInBinaryAndAscii) {
  TempDir dir;
  VtkImageSpec s = obliqueSpec();
  s.direction = glm::dmat3(1.0);  // the 9.1 legacy format has no direction
  s.extentStart = {0, 0, 0};
  for (bool binary : {true, false}) {
    const auto path = dir / (binary ? "b.vtk" : "a.vtk");
    writeLegacyImage(path, s, binary);
    const Volume v = loadVolume(path);
    EXPECT_TRUE(voxelsAtFileWorld(v, kDims, expectedGeometry(s), 1e-9)) << path;
  }
}

TEST(IoLegacyVtk, PolyDataIsNotAVolume) {
  TempDir dir;
  writeOctahedron(dir / "mesh.vtk", MeshFormat::LegacyVtk);
  try {
    loadVolume(dir / "mesh.vtk");
    FAIL() << "polydata accepted as a volume";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("load it as a mesh"), std::string::npos) << e.what();
  }
}

TEST(IoVti, NonPositiveSpacingIsRefused) {
  TempDir dir;
  VtkImageSpec s = obliqueSpec();
  for (double bad : {0.0, -0.5}) {
    s.spacing.y = bad;
    writeVti(dir / "bad.vti", s, XmlMode::Ascii);
    try {
      loadVolume(dir / "bad.vti");
      ADD_FAILURE() << "spacing " << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("spacing must be positive"), std::string::npos) << e.what();
    }
  }
}

TEST(IoVti, AbsurdExtentIsRefusedBeforeAllocation) {
  TempDir dir;
  writeVti(dir / "v.vti", obliqueSpec(), XmlMode::Appended);
  std::string text = readBytes(dir / "v.vti");
  // Claim a 100000^3 image in the header; the data block stays the small one.
  const std::string from = "WholeExtent=\"2 5 -1 3 3 8\"";
  ASSERT_NE(text.find(from), std::string::npos) << text.substr(0, 300);
  text.replace(text.find(from), from.size(), "WholeExtent=\"0 99999 0 99999 0 99999\"");
  writeBytes(dir / "huge.vti", text);
  try {
    loadVolume(dir / "huge.vti");
    FAIL() << "absurd extent accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), (dir / "huge.vti").string());
  }
}

// One flipped digit of an appended array's offset made vtkXMLImageDataReader 9.1 read past its
// buffer (a segfault, found by the fault-injection test); a split number in an ASCII array made
// it shift every later value. Both are refused before VTK reads the file.
TEST(IoVti, AppendedLayoutPastTheDataIsRefused) {
  TempDir dir;
  for (XmlMode mode : {XmlMode::Appended, XmlMode::Compressed}) {
    writeVti(dir / "v.vti", obliqueSpec(), mode);
    const std::string text = readBytes(dir / "v.vti");
    const std::size_t at = text.find("offset=\"0\"");
    ASSERT_NE(at, std::string::npos);
    for (const char* offset : {"offset=\"1\"", "offset=\"99999999\"", "offset=\"-1\""}) {
      SCOPED_TRACE(offset);
      std::string bad = text;
      bad.replace(at, std::strlen("offset=\"0\""), offset);
      expectLoadRefused(dir, "bad.vti", bad, "VTK XML: DataArray");
    }
  }
}

TEST(IoVti, AsciiArrayWithTheWrongNumberOfValuesIsRefused) {
  TempDir dir;
  writeVti(dir / "v.vti", obliqueSpec(), XmlMode::Ascii);
  const std::string text = readBytes(dir / "v.vti");
  const std::size_t data = text.find(">", text.find("format=\"ascii\"")) + 1;
  const std::size_t space = text.find(' ', text.find_first_not_of(" \n", data));
  std::string extra = text, bad = text;
  extra.insert(space, " 7");  // one number more
  expectLoadRefused(dir, "extra.vti", extra, "numbers where its PointData needs");
  bad.insert(space, "#");  // not a number
  expectLoadRefused(dir, "bad.vti", bad, "which is not a number");
}

// Bit arrays (DataArray type="Bit") and string arrays (<Array type="String">) beside the
// scalars are valid VTK files; the layout check must let them through in every data mode.
TEST(IoVti, BitAndStringArraysBesideTheScalarsLoad) {
  TempDir dir;
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 3, 2);
  image->AllocateScalars(VTK_FLOAT, 1);
  vtkNew<vtkStringArray> note;
  note->SetName("note");
  note->InsertNextValue("hello world");
  image->GetFieldData()->AddArray(note);
  vtkNew<vtkBitArray> flags;
  flags->SetName("flags");
  flags->SetNumberOfTuples(24);
  for (int i = 0; i < 24; ++i) flags->SetValue(i, i % 2);
  image->GetPointData()->AddArray(flags);
  for (int mode = 0; mode < 3; ++mode) {
    vtkNew<vtkXMLImageDataWriter> w;
    w->SetInputData(image);
    const std::filesystem::path path = dir / ("v" + std::to_string(mode) + ".vti");
    w->SetFileName(path.c_str());
    if (mode == 0) w->SetDataModeToAscii();
    if (mode == 1) {
      w->SetDataModeToAppended();
      w->EncodeAppendedDataOff();
    }
    if (mode == 2) w->SetDataModeToBinary();
    ASSERT_EQ(w->Write(), 1);
    EXPECT_NO_THROW(loadVolume(path)) << path;
  }
}

}  // namespace
}  // namespace easel::test
