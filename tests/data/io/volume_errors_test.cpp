// Bad input for every volume format: truncated files (cut at several offsets), empty files,
// wrong kinds of path, unknown extensions, unreadable folders. Each must be an InputError
// naming the file, never a crash, and VTK must not print anything while it happens.
#include <functional>

#include <gtest/gtest.h>

#include <cstring>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "tests/data/io/io_test_util.h"
#include "tests/data/io/volume_samples.h"
#include "tests/data/io/vtk_test_writers.h"
#include "tests/support/error_message.h"
#include "tests/support/unprivileged.h"

namespace easel::test {
namespace {

namespace fs = std::filesystem;

class IoTruncated : public ::testing::TestWithParam<VolumeSample> {};

TEST_P(IoTruncated, EveryCutIsAnInputErrorNamingTheFile) {
  TempDir dir;
  const SampleFiles files = GetParam().write(dir);
  const fs::path& loadPath = files.load;
  const fs::path& cutPath = files.payload;
  ASSERT_NO_THROW(loadVolume(loadPath)) << "the untruncated sample must load";
  const std::string full = readBytes(cutPath);
  // Cuts inside the header, at its end, and inside the data (for compressed data: inside the
  // compressed stream, before its last 64 bytes, so that voxels are really missing).
  std::vector<std::size_t> cuts = {1, 7, 40, full.size() / 4, full.size() / 2, full.size() - 70};
  if (cutPath == loadPath && full.size() > 400) cuts.push_back(300);
  for (std::size_t cut : cuts) {
    if (cut == 0 || cut >= full.size()) continue;
    writeBytes(cutPath, full.substr(0, cut));
    ::testing::internal::CaptureStderr();
    bool threw = false;
    try {
      loadVolume(loadPath);
    } catch (const InputError& e) {
      threw = true;
      EXPECT_EQ(e.path(), loadPath.string()) << e.what();
      EXPECT_NE(std::string(e.what()).find(loadPath.filename().string()), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "cut at " << cut << ": not an InputError: " << e.what();
      threw = true;
    }
    const std::string printed = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(threw) << GetParam().name << " cut at " << cut << " of " << full.size() << " bytes loaded";
    EXPECT_EQ(printed, "") << GetParam().name << " cut at " << cut << ": VTK printed instead of reporting";
  }
}

INSTANTIATE_TEST_SUITE_P(Io, IoTruncated, ::testing::ValuesIn(volumeSamples()),
                         [](const ::testing::TestParamInfo<VolumeSample>& p) {
                           return sampleTestName(p.param.name);
                         });

TEST(IoVolumeErrors, ZeroByteFiles) {
  TempDir dir;
  for (const char* name : {"e.nii", "e.nii.gz", "e.nrrd", "e.nhdr", "e.mha", "e.mhd", "e.vti", "e.vtk"}) {
    writeBytes(dir / name, "");
    try {
      loadVolume(dir / name);
      ADD_FAILURE() << name << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.path(), (dir / name).string());
      EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
    }
  }
}

TEST(IoVolumeErrors, UnknownExtensionListsSupportedOnes) {
  TempDir dir;
  writeBytes(dir / "v.xyz", "data");
  try {
    loadVolume(dir / "v.xyz");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* ext : {".vti", ".vtk", ".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".nii.gz", ".dcm"})
      EXPECT_NE(m.find(ext), std::string::npos) << ext << " missing from: " << m;
    EXPECT_NE(m.find("'.xyz'"), std::string::npos) << m;
  }
}

TEST(IoVolumeErrors, MissingFileAndDirectoryInsteadOfFile) {
  TempDir dir;
  EXPECT_THROW(loadVolume(dir / "absent.nii"), InputError);
  fs::create_directories(dir / "folder.nii");
  try {
    loadVolume(dir / "folder.nii");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(IoVolumeErrors, WrongContentForTheExtension) {
  TempDir dir;
  writeBytes(dir / "text.nii", std::string(400, 'x'));
  writeBytes(dir / "text.vti", "<?xml version=\"1.0\"?>\n<NotVTK/>\n");
  writeBytes(dir / "text.vtk", "hello\n");
  for (const char* name : {"text.nii", "text.vti", "text.vtk"}) {
    ::testing::internal::CaptureStderr();
    EXPECT_THROW(loadVolume(dir / name), InputError) << name;
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << name;
  }
}

TEST(IoVolumeErrors, AbsurdNiftiDimensions) {
  TempDir dir;
  NiftiSpec s;
  s.dims = {30000, 30000, 30000};
  s.sformCode = 1;
  s.srow[0][0] = s.srow[1][1] = s.srow[2][2] = 1.0f;
  s.voxels = std::string(64, '\0');
  writeBytes(dir / "huge.nii", niftiBytes(s));
  writeBytes(dir / "huge.nii.gz", gzipBytes(niftiBytes(s)));
  for (const char* name : {"huge.nii", "huge.nii.gz"}) {
    try {
      loadVolume(dir / name);
      ADD_FAILURE() << name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("16 GiB"), std::string::npos) << e.what();
    }
  }
  s.dims = {4, -3, 2};
  writeBytes(dir / "negative.nii", niftiBytes(s));
  EXPECT_THROW(loadVolume(dir / "negative.nii"), InputError);
}

// Found by tests/fuzz/fuzz_volume_file.cpp: vtkNIFTIImageReader 9.1 crashes on a wild
// vox_offset or datatype, so Easel checks the header first (data/io/nifti_header_check.h).
TEST(IoVolumeErrors, NiftiHeaderFieldsVtkWouldCrashOn) {
  TempDir dir;
  NiftiSpec s;
  s.dims = {4, 3, 2};
  s.sformCode = 1;
  s.srow[0][0] = s.srow[1][1] = s.srow[2][2] = 1.0f;
  s.voxels = std::string(24 * 4, '\0');  // float32
  std::string bytes = niftiBytes(s);
  auto refused = [&](const std::string& name, const std::string& file, const std::string& part) {
    writeBytes(dir / name, file);
    try {
      loadVolume(dir / name);
      ADD_FAILURE() << name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << name << ": " << e.what();
    }
  };
  std::string far = bytes;
  const float offset = 2.7e20f;
  std::memcpy(far.data() + 108, &offset, 4);
  refused("far.nii", far, "vox_offset");
  refused("far.nii.gz", gzipBytes(far), "is absurd");
  std::string type = bytes;
  const std::int16_t datatype = 8242;
  std::memcpy(type.data() + 70, &datatype, 2);
  refused("type.nii", type, "datatype 8242 is unknown");
  std::string magic = bytes;
  magic[346] = '0';
  refused("magic.nii", magic, "magic is 'n+0'");
  EXPECT_NO_THROW(loadVolume((writeBytes(dir / "good.nii", bytes), dir / "good.nii")));
}

TEST(IoVolumeErrors, AbsurdLegacyDimensions) {
  TempDir dir;
  writeBytes(dir / "huge.vtk",
             "# vtk DataFile Version 3.0\nhuge\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 100000 100000 100000\n"
             "SPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 1000000000000000\nSCALARS s float 1\nLOOKUP_TABLE default\n");
  ::testing::internal::CaptureStderr();
  EXPECT_THROW(loadVolume(dir / "huge.vtk"), InputError);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

// As root (CI) a mode-000 folder is still listable, so the loads run in a child process that
// has dropped to an unprivileged user.
TEST(IoVolumeErrors, UnreadableDirectory) {
  TempDir dir;
  const fs::path locked = dir / "locked";
  fs::create_directories(locked);
  writeBytes(locked / "a.dcm", "x");
  fs::permissions(locked, fs::perms::none);
  const UnprivilegedResult r =
      runUnprivileged([&] { return inputErrorMessageOf([&] { loadVolume(locked); }); });
  fs::permissions(locked, fs::perms::owner_all);
  ASSERT_TRUE(r.ran) << r.output;
  EXPECT_EQ(r.output.rfind(locked.string() + ": ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("cannot list"), std::string::npos) << r.output;
}

TEST(IoVolumeErrors, UnreadableFile) {
  TempDir dir;
  writeBytes(dir / "v.nii", sampleNiftiBytes());
  fs::permissions(dir / "v.nii", fs::perms::none);
  const UnprivilegedResult r =
      runUnprivileged([&] { return inputErrorMessageOf([&] { loadVolume(dir / "v.nii"); }); });
  ASSERT_TRUE(r.ran) << r.output;
  EXPECT_EQ(r.output.rfind((dir / "v.nii").string() + ": ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("cannot be opened"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace easel::test
