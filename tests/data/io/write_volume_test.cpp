// writeVolume(): NIfTI round trips through loadVolume (geometry, types, values, rescale), the
// header as other tools read it (qform alone, file voxel order), atomic replacement, refusals.
#include "data/io/write_volume.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <string>
#include <vector>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "data/io/nifti_geometry.h"
#include "data/io/nifti_header_fields.h"
#include "tests/data/io/io_test_util.h"
#include "tests/support/error_message.h"
#include "tests/support/unprivileged.h"

namespace easel::test {
namespace {

namespace fs = std::filesystem;

struct Frame {
  const char* name;
  glm::dmat4 voxelToWorld;
  bool orthogonal;
};

glm::dmat4 frameOf(const glm::dmat3& direction, glm::dvec3 spacing, glm::dvec3 origin) {
  Volume v;
  v.setGeometry(spacing, origin, direction);
  return v.voxelToWorld;
}

std::vector<Frame> frames() {
  const glm::dvec3 spacing(0.5, 0.75, 1.25);
  const glm::dvec3 origin(-100.25, 50.5, 200.125);
  const glm::dmat3 oblique(glm::rotate(glm::dmat4(1.0), 0.5, glm::normalize(glm::dvec3(1, 2, 3))));
  // Gantry tilt: the slice axis leans 12 degrees towards y, so the axes are not orthogonal.
  glm::dmat3 tilt(1.0);
  tilt[2] = glm::dvec3(0.0, std::sin(0.21), std::cos(0.21));
  return {
      {"identity", frameOf(glm::dmat3(1.0), spacing, origin), true},
      // LPS diag(1,1,-1) is RAS diag(-1,-1,-1): left-handed, written with qfac = -1.
      {"flipped-z",
       frameOf(glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1)), spacing,
               origin),
       true},
      {"flipped-xz",
       frameOf(glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1)), spacing,
               origin),
       true},
      {"oblique", frameOf(oblique, spacing, origin), true},
      {"oblique-left-handed",
       frameOf(oblique * glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1)),
               spacing, origin),
       true},
      {"sheared", frameOf(tilt, spacing, origin), false},
      {"sheared-left-handed",
       frameOf(tilt * glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1)),
               spacing, origin),
       false},
  };
}

// Distinct values spanning the type's range, so any voxel landing elsewhere is caught.
Volume codedVolume(VoxelType type, std::array<int, 3> dims = {5, 4, 3}) {
  Volume v(dims, type);
  int n = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i, ++n) {
        switch (type) {
          case VoxelType::U8:
            v.setStored(i, j, k, double((n * 37) % 256));
            break;
          case VoxelType::I16:
            v.setStored(i, j, k, double(n * 523 % 65536 - 32768));
            break;
          case VoxelType::U16:
            v.setStored(i, j, k, double(n * 1021 % 65536));
            break;
          case VoxelType::F32:
            v.setStored(i, j, k, n * 0.37 - 5.0);
            break;
        }
      }
  if (type == VoxelType::F32) {
    v.as<float>()[1] = std::numeric_limits<float>::quiet_NaN();
    v.as<float>()[2] = -std::numeric_limits<float>::infinity();
  }
  v.invalidateStatistics();
  return v;
}

::testing::AssertionResult sameVolume(const Volume& back, const Volume& v) {
  if (back.dims() != v.dims()) return ::testing::AssertionFailure() << "dims differ";
  if (back.type() != v.type())
    return ::testing::AssertionFailure()
           << "type " << voxelTypeName(back.type()) << ", expected " << voxelTypeName(v.type());
  if (back.components() != 1)
    return ::testing::AssertionFailure() << back.components() << " components";
  // Bytes, not values: NaN and -inf must survive too.
  if (back.byteSize() != v.byteSize() || std::memcmp(back.data(), v.data(), v.byteSize()) != 0)
    return ::testing::AssertionFailure() << "voxel bytes differ";
  if (back.rescaleSlope != v.rescaleSlope || back.rescaleIntercept != v.rescaleIntercept)
    return ::testing::AssertionFailure()
           << "rescale " << back.rescaleSlope << " " << back.rescaleIntercept;
  if (auto m = matricesNear(back.voxelToWorld, v.voxelToWorld, 1e-4); !m) return m;
  for (const std::string& w : back.warnings)
    if (w.find("NaN or infinite") == std::string::npos)
      return ::testing::AssertionFailure() << "warning: " << w;
  return ::testing::AssertionSuccess();
}

bool leftHanded(const Volume& v) { return glm::determinant(glm::dmat3(v.voxelToWorld)) < 0.0; }

// What loadVolume() makes of a file holding `v`: for a left-handed frame the NIfTI reader keeps
// VTK's reversed slice order (data/io/nifti_file.cpp) with the matching matrix, so the same
// voxels sit at the same world positions, slice k read back as slice n-1-k.
Volume asLoaded(const Volume& v) {
  if (!leftHanded(v)) return v;
  Volume r = v;
  const int n = v.dims()[2];
  const std::size_t slice = v.byteSize() / std::size_t(n);
  for (int k = 0; k < n; ++k)
    std::memcpy(r.data() + std::size_t(k) * slice, v.data() + std::size_t(n - 1 - k) * slice,
                slice);
  glm::dmat4 flip(1.0);
  flip[2][2] = -1.0;
  flip[3][2] = double(n - 1);
  r.voxelToWorld = v.voxelToWorld * flip;
  r.invalidateStatistics();
  return r;
}

io::NiftiOrientationFields headerFields(const fs::path& path, int* dataType = nullptr) {
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  vtkNIFTIImageHeader* h = reader->GetNIFTIHeader();
  const io::NiftiOrientationFields f = io::orientationOf(h);
  if (dataType) *dataType = h->GetDataType();
  return f;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(WriteVolume, RoundTripsEveryFrameTypeAndCompression) {
  TempDir dir;
  for (const Frame& frame : frames())
    for (VoxelType type : {VoxelType::U8, VoxelType::I16, VoxelType::U16, VoxelType::F32})
      for (const char* ext : {".nii", ".nii.gz"}) {
        SCOPED_TRACE(std::string(frame.name) + " " + voxelTypeName(type) + " " + ext);
        Volume v = codedVolume(type);
        v.voxelToWorld = frame.voxelToWorld;
        const fs::path path =
            dir / (std::string("v-") + frame.name + "-" + voxelTypeName(type) + ext);
        writeVolume(v, path);
        const Volume back = loadVolume(path);
        EXPECT_TRUE(sameVolume(back, asLoaded(v)));
        EXPECT_EQ(back.source, path.string());
      }
}

TEST(WriteVolume, HeaderHoldsSformAndQformInTheVolumesVoxelOrder) {
  TempDir dir;
  for (const Frame& frame : frames()) {
    SCOPED_TRACE(frame.name);
    Volume v = codedVolume(VoxelType::I16);
    v.voxelToWorld = frame.voxelToWorld;
    const fs::path path = dir / (std::string(frame.name) + ".nii");
    writeVolume(v, path);
    io::NiftiOrientationFields f = headerFields(path);
    const glm::dmat4 fileToRas = rasToLps() * v.voxelToWorld;
    EXPECT_EQ(f.sformCode, 2);
    EXPECT_TRUE(matricesNear(io::niftiIndexToRas(f, path).indexToRas, fileToRas, 1e-4));
    // Tools that read only the qform see the same frame.
    if (frame.orthogonal) {
      EXPECT_EQ(f.qformCode, 1);
      f.sformCode = 0;
      EXPECT_TRUE(matricesNear(io::niftiIndexToRas(f, path).indexToRas, fileToRas, 1e-4));
    } else {
      EXPECT_EQ(f.qformCode, 0);
    }
    // The file's voxels are in the Volume's order whatever qfac is.
    const std::string bytes = readBytes(path);
    ASSERT_EQ(bytes.size(), 352 + v.byteSize());
    EXPECT_EQ(std::memcmp(bytes.data() + 352, v.data(), v.byteSize()), 0);
  }
}

TEST(WriteVolume, RescaleIsWrittenToTheHeader) {
  TempDir dir;
  Volume v = codedVolume(VoxelType::I16);
  v.rescaleSlope = 0.5;
  v.rescaleIntercept = -1024.0;
  writeVolume(v, dir / "ct.nii.gz");
  const Volume back = loadVolume(dir / "ct.nii.gz");
  EXPECT_TRUE(sameVolume(back, v));
  EXPECT_EQ(back.value(3, 2, 1), v.value(3, 2, 1));

  Volume f = codedVolume(VoxelType::F32);
  f.rescaleSlope = 2.0;
  f.rescaleIntercept = 0.25;
  writeVolume(f, dir / "f.nii");
  EXPECT_TRUE(sameVolume(loadVolume(dir / "f.nii"), f));
}

TEST(WriteVolume, SingleSliceVolume) {
  TempDir dir;
  Volume v = codedVolume(VoxelType::U16, {6, 7, 1});
  v.voxelToWorld = frames()[1].voxelToWorld;  // left-handed: the reversed-slice path with one slice
  writeVolume(v, dir / "slice.nii");
  EXPECT_TRUE(sameVolume(loadVolume(dir / "slice.nii"), asLoaded(v)));
  v.voxelToWorld = frames()[3].voxelToWorld;  // oblique, right-handed
  writeVolume(v, dir / "slice.nii.gz");
  EXPECT_TRUE(sameVolume(loadVolume(dir / "slice.nii.gz"), v));
}

TEST(WriteVolume, ReplacesAnExistingFileAndLeavesNoTemporaries) {
  TempDir dir;
  writeVolume(codedVolume(VoxelType::U8), dir / "out.nii.gz");
  const Volume second = codedVolume(VoxelType::F32, {3, 3, 3});
  writeVolume(second, dir / "out.nii.gz");
  EXPECT_TRUE(sameVolume(loadVolume(dir / "out.nii.gz"), second));
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"out.nii.gz"});
}

TEST(WriteVolume, FailedWriteLeavesThePreviousFileIntact) {
  TempDir dir;
  const fs::path target = dir / "keep.nii";
  writeVolume(codedVolume(VoxelType::U8), target);
  const std::string before = readBytes(target);

  // Too large for NIfTI-1's int16 dimensions.
  const std::string tooBig = test::errorMessageOf([&] {
    writeVolume(Volume({40000, 1, 1}, VoxelType::U8), target);
  });
  EXPECT_NE(tooBig.find("32767"), std::string::npos) << tooBig;
  EXPECT_NE(tooBig.find(target.string()), std::string::npos) << tooBig;
  EXPECT_EQ(readBytes(target), before);

  // An existing file under an unsupported extension is not touched either.
  writeBytes(dir / "notes.png", "not a volume");
  const std::string ext =
      test::errorMessageOf([&] { writeVolume(codedVolume(VoxelType::U8), dir / "notes.png"); });
  EXPECT_NE(ext.find("supported: .nii .nii.gz"), std::string::npos) << ext;
  EXPECT_EQ(readBytes(dir / "notes.png"), "not a volume");
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"keep.nii", "notes.png"}));
}

// Run as an unprivileged user: root (CI) writes into a read-only folder regardless.
TEST(WriteVolume, ReadOnlyDirectoryIsRefusedByName) {
  TempDir dir;
  const fs::path locked = dir / "locked";
  fs::create_directories(locked);
  const fs::path target = locked / "v.nii";
  writeVolume(codedVolume(VoxelType::U8), target);
  const std::string before = readBytes(target);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
  const test::UnprivilegedResult r = test::runUnprivileged(
      [&] { return test::errorMessageOf([&] { writeVolume(codedVolume(VoxelType::I16), target); }); });
  fs::permissions(locked, fs::perms::owner_all);
  ASSERT_TRUE(r.ran) << r.output;
  EXPECT_NE(r.output.find("'" + locked.string() + "' is not writable"), std::string::npos) << r.output;
  EXPECT_EQ(readBytes(target), before);
  EXPECT_EQ(entries(locked), std::vector<std::string>{"v.nii"});
}

TEST(WriteVolume, RefusesToOverwriteItsOwnSource) {
  TempDir dir;
  const fs::path path = dir / "src.nii.gz";
  writeVolume(codedVolume(VoxelType::I16), path);
  const std::string before = readBytes(path);
  const Volume loaded = loadVolume(path);

  fs::create_directories(dir / "sub");
  fs::create_symlink(path, dir / "link.nii.gz");
  for (const fs::path& target : {path, dir / "sub" / ".." / "src.nii.gz", dir / "link.nii.gz"}) {
    SCOPED_TRACE(target.string());
    const std::string m = test::errorMessageOf([&] { writeVolume(loaded, target); });
    EXPECT_NE(m.find("own input file"), std::string::npos) << m;
    EXPECT_NE(m.find(target.string()), std::string::npos) << m;
    EXPECT_NE(m.find(loaded.source), std::string::npos) << m;
  }
  // A relative source naming the same file is caught as well.
  Volume relative = loaded;
  relative.source = fs::relative(path).string();
  EXPECT_NE(test::errorMessageOf([&] { writeVolume(relative, path); }).find("own input file"),
            std::string::npos);
  EXPECT_EQ(readBytes(path), before);

  // Elsewhere is fine.
  writeVolume(loaded, dir / "copy.nii");
  EXPECT_TRUE(sameVolume(loadVolume(dir / "copy.nii"), codedVolume(VoxelType::I16)));
}

TEST(WriteVolume, RefusesUnwritableVolumesAndPaths) {
  TempDir dir;
  auto expectRefused = [&](const Volume& v, const fs::path& path, const std::string& part) {
    const std::string m = test::errorMessageOf([&] { writeVolume(v, path); });
    EXPECT_NE(m.find(part), std::string::npos) << m;
    EXPECT_NE(m.find(path.string()), std::string::npos) << m;
  };
  const Volume good = codedVolume(VoxelType::U8);
  expectRefused(Volume(), dir / "empty.nii", "empty");
  Volume twoRescales({2, 2, 2}, VoxelType::U8, 2);
  twoRescales.channels = {{"low", 1.0, 0.0}, {"high", 2.0, 0.0}};
  expectRefused(twoRescales, dir / "rgb.nii",
                "channel high has its own rescale; NIfTI holds one for all components");
  Volume zeroSlope = good;
  zeroSlope.rescaleSlope = 0.0;
  expectRefused(zeroSlope, dir / "slope.nii", "slope");
  Volume flat = good;
  flat.voxelToWorld[2] = glm::dvec4(0.0);
  expectRefused(flat, dir / "flat.nii", "zero");
  expectRefused(good, dir / "v.mha", "unknown volume file extension '.mha'");
  expectRefused(good, dir / "no" / "such" / "v.nii",
                "'" + (dir / "no" / "such").string() + "' does not exist");
  writeBytes(dir / "file", "x");
  expectRefused(good, dir / "file" / "v.nii", "is not a directory");
  fs::create_directories(dir / "d.nii");
  expectRefused(good, dir / "d.nii", "the target is a directory");
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"d.nii", "file"}));
}

}  // namespace
}  // namespace easel::test
