// loadDicomSeries / listDicomSeries on small series written by vtk-dicom at test time.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "data/error.h"
#include "data/io/dicom_series.h"
#include "tests/data/dicom/synthetic_series.h"
#include "tests/support/error_message.h"

namespace easel {
namespace {
namespace fs = std::filesystem;
using test::SyntheticSeries;

class DicomSynthetic : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::freshTempDir("syn"); }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path dir;
};

std::string allWarnings(const Volume& v) {
  std::string s;
  for (const std::string& w : v.warnings) s += w + "\n";
  return s;
}

// Every loaded voxel carries its written (i,j,k) in its value; voxelToWorld must put it where
// vtk-dicom's writer put that voxel.
void expectGridMatches(const Volume& v, const SyntheticSeries& s, int slices) {
  ASSERT_EQ(v.dims()[0], s.nx);
  ASSERT_EQ(v.dims()[1], s.ny);
  ASSERT_EQ(v.dims()[2], slices);
  int bad = 0;
  for (int k = 0; k < slices; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) {
        const int value = static_cast<int>(v.stored(i, j, k));
        const glm::dvec3 expected =
            test::syntheticWorld(s, glm::dvec3(test::syntheticIndex(s, value)));
        const glm::dvec3 actual = glm::dvec3(v.voxelToWorld * glm::dvec4(i, j, k, 1.0));
        if (glm::length(actual - expected) > 1e-3 && bad++ < 3) {
          ADD_FAILURE() << "voxel (" << i << "," << j << "," << k << ") value " << value << " at ("
                        << actual.x << "," << actual.y << "," << actual.z << "), written at ("
                        << expected.x << "," << expected.y << "," << expected.z << ")";
        }
      }
  EXPECT_EQ(bad, 0) << "voxels misplaced";
}

glm::dmat4 obliquePose() {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(-100.0, 50.0, 20.0));
  return glm::rotate(m, std::numbers::pi / 6, glm::normalize(glm::dvec3(1.0, 2.0, 3.0)));
}

TEST_F(DicomSynthetic, ObliqueSeriesPutsEveryVoxelWhereItWasWritten) {
  SyntheticSeries s;
  s.patientMatrix = obliquePose();
  test::writeSynthetic(dir, s);
  const Volume v = loadDicomSeries(dir);
  expectGridMatches(v, s, s.nz);
  EXPECT_NEAR(v.spacing().x, 0.8, 1e-6);
  EXPECT_NEAR(v.spacing().y, 0.6, 1e-6);
  EXPECT_NEAR(v.spacing().z, 2.5, 1e-6);
  EXPECT_DOUBLE_EQ(v.rescaleSlope, 1.0);
  EXPECT_DOUBLE_EQ(v.rescaleIntercept, -1024.0);
  EXPECT_NE(v.type(), VoxelType::F32);
  EXPECT_TRUE(v.warnings.empty()) << allWarnings(v);
}

TEST_F(DicomSynthetic, BottomUpWrittenRowsAreStillPlacedExactly) {
  SyntheticSeries s;
  s.patientMatrix = obliquePose();
  s.fileNativeRows = false;
  test::writeSynthetic(dir, s);
  expectGridMatches(loadDicomSeries(dir), s, s.nz);
}

TEST_F(DicomSynthetic, GantryTiltIsASheardGridWithAWarning) {
  SyntheticSeries s;
  const double tilt = 15.0 * std::numbers::pi / 180.0;
  s.patientMatrix = glm::translate(glm::dmat4(1.0), glm::dvec3(5.0, -7.0, 30.0));
  s.patientMatrix[2] = glm::dvec4(0.0, std::tan(tilt), 1.0, 0.0);  // y moves with z
  test::writeSynthetic(dir, s);
  const Volume v = loadDicomSeries(dir);
  expectGridMatches(v, s, s.nz);
  EXPECT_NEAR(v.voxelToWorld[2].y, 2.5 * std::tan(tilt), 1e-4);
  EXPECT_NEAR(v.voxelToWorld[2].z, 2.5, 1e-4);
  EXPECT_NE(allWarnings(v).find("gantry tilt of 15.00 degrees"), std::string::npos)
      << allWarnings(v);
}

TEST_F(DicomSynthetic, MissingMiddleSliceIsRefusedNamingTheGap) {
  SyntheticSeries s;
  const auto files = test::writeSynthetic(dir, s);
  ASSERT_EQ(files.size(), 8u);
  fs::remove(files[3]);
  const std::string msg = test::inputErrorMessageOf([&] { loadDicomSeries(dir); });
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("gap of 5 mm between 5 mm"), std::string::npos) << msg;
  EXPECT_NE(msg.find(files[2].filename().string()), std::string::npos) << msg;
  EXPECT_NE(msg.find(files[4].filename().string()), std::string::npos) << msg;
  EXPECT_NE(msg.find(dir.string()), std::string::npos) << msg;
}

TEST_F(DicomSynthetic, TwoInstancesAtOnePositionAreRefused) {
  SyntheticSeries s;
  s.studyUid = "1.2.826.0.1.3680043.2.1125.1";
  s.seriesUid = "1.2.826.0.1.3680043.2.1125.1.2";
  const auto files = test::writeSynthetic(dir, s);
  SyntheticSeries again = s;
  again.filePrefix = "AGAIN";
  const auto other = test::writeSynthetic(dir / "other", again);
  fs::copy_file(other[4], dir / other[4].filename());
  fs::remove_all(dir / "other");
  const std::string msg = test::inputErrorMessageOf([&] { loadDicomSeries(dir); });
  EXPECT_NE(msg.find("duplicated slice positions"), std::string::npos) << msg;
  EXPECT_NE(msg.find(other[4].filename().string()), std::string::npos) << msg;
  EXPECT_NE(msg.find(files[4].filename().string()), std::string::npos) << msg;
}

TEST_F(DicomSynthetic, ACopiedFileIsDroppedWithAWarning) {
  SyntheticSeries s;
  const auto files = test::writeSynthetic(dir, s);
  fs::copy_file(files[3], dir / "copy.dcm");
  const Volume v = loadDicomSeries(dir);
  expectGridMatches(v, s, s.nz);
  const std::string w = allWarnings(v);
  EXPECT_NE(w.find("dropped"), std::string::npos) << w;
  EXPECT_TRUE(w.find("copy.dcm") != std::string::npos ||
              w.find(files[3].filename().string()) != std::string::npos)
      << w;
}

TEST_F(DicomSynthetic, TwoSeriesInOneDirectory) {
  SyntheticSeries big;
  big.filePrefix = "BIG";
  big.description = "big one";
  test::writeSynthetic(dir, big);
  SyntheticSeries small;
  small.filePrefix = "SMALL";
  small.description = "small one";
  small.nz = 4;
  small.patientMatrix = obliquePose();
  const auto smallFiles = test::writeSynthetic(dir, small);

  const auto list = listDicomSeries(dir);
  ASSERT_EQ(list.size(), 2u);
  const DicomSeriesInfo& a = list[0].sliceCount == 8 ? list[0] : list[1];
  const DicomSeriesInfo& b = list[0].sliceCount == 8 ? list[1] : list[0];
  EXPECT_EQ(a.sliceCount, 8);
  EXPECT_EQ(b.sliceCount, 4);
  EXPECT_EQ(a.description, "big one");
  EXPECT_EQ(b.description, "small one");
  EXPECT_EQ(a.modality, "CT");
  EXPECT_EQ(a.studyDescription, "easel test study");
  EXPECT_NE(a.patientName.find("Synthetic"), std::string::npos) << a.patientName;
  ASSERT_FALSE(a.seriesUid.empty());
  ASSERT_NE(a.seriesUid, b.seriesUid);

  const Volume v = loadDicomSeries(dir);
  expectGridMatches(v, big, 8);
  const std::string w = allWarnings(v);
  EXPECT_NE(w.find(a.seriesUid), std::string::npos) << w;
  EXPECT_NE(w.find(b.seriesUid), std::string::npos) << w;
  EXPECT_NE(w.find("small one\" (4 slices)"), std::string::npos) << w;

  expectGridMatches(loadDicomSeries(dir, b.seriesUid), small, 4);
  // A slice file stands for its series.
  expectGridMatches(loadDicomSeries(smallFiles[1]), small, 4);

  const std::string msg = test::inputErrorMessageOf([&] { loadDicomSeries(dir, "1.2.3.999"); });
  EXPECT_NE(msg.find("1.2.3.999"), std::string::npos) << msg;
  EXPECT_NE(msg.find(a.seriesUid), std::string::npos) << msg;
}

TEST_F(DicomSynthetic, EmptyDirectoryIsAnErrorNamingIt) {
  const std::string msg = test::inputErrorMessageOf([&] { loadDicomSeries(dir); });
  EXPECT_NE(msg.find(dir.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("no DICOM"), std::string::npos) << msg;
  EXPECT_TRUE(listDicomSeries(dir).empty());
}

TEST_F(DicomSynthetic, MissingPathIsAnError) {
  const std::string msg = test::inputErrorMessageOf([&] { loadDicomSeries(dir / "nowhere"); });
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
}

TEST_F(DicomSynthetic, DirectoryOfNonDicomFilesNamesThem) {
  std::ofstream(dir / "notes.txt") << "not an image\n";
  const std::string msg = test::inputErrorMessageOf([&] { loadDicomSeries(dir); });
  EXPECT_NE(msg.find("notes.txt"), std::string::npos) << msg;
}

TEST_F(DicomSynthetic, NonDicomFileAmongSlicesIsIgnoredWithAWarning) {
  SyntheticSeries s;
  test::writeSynthetic(dir, s);
  std::ofstream(dir / "README") << "scan notes\n";
  const Volume v = loadDicomSeries(dir);
  expectGridMatches(v, s, s.nz);
  EXPECT_NE(allWarnings(v).find("README"), std::string::npos) << allWarnings(v);
}

TEST_F(DicomSynthetic, TruncatedPixelDataIsAnErrorNamingTheFile) {
  SyntheticSeries s;
  const auto files = test::writeSynthetic(dir, s);
  fs::resize_file(files[5], fs::file_size(files[5]) - 400);
  try {
    loadDicomSeries(dir);
    FAIL() << "a truncated slice was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(fs::path(e.path()).filename(), files[5].filename()) << e.what();
    const std::string msg = e.what();
    EXPECT_TRUE(msg.find("truncated") != std::string::npos ||
                msg.find("Premature end of file") != std::string::npos)
        << msg;
  }
}

TEST_F(DicomSynthetic, TruncatedHeaderInTheMiddleIsRefusedAsAGap) {
  SyntheticSeries s;
  const auto files = test::writeSynthetic(dir, s);
  fs::resize_file(files[4], 200);
  const std::string msg = test::inputErrorMessageOf([&] { loadDicomSeries(dir); });
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not readable DICOM images: " + files[4].filename().string()),
            std::string::npos)
      << msg;
}

TEST_F(DicomSynthetic, TruncatedLastFileIsSkippedWithAWarningNamingIt) {
  SyntheticSeries s;
  const auto files = test::writeSynthetic(dir, s);
  fs::resize_file(files.back(), 200);
  const Volume v = loadDicomSeries(dir);
  expectGridMatches(v, s, s.nz - 1);
  EXPECT_NE(allWarnings(v).find(files.back().filename().string()), std::string::npos)
      << allWarnings(v);
}

// GDCM (which vtk-dicom hands some files to) aborts the process on a meta element with an
// invalid VR; found by tests/fuzz/fuzz_dicom_directory.cpp.
TEST_F(DicomSynthetic, MetaInformationWithAnInvalidVrIsRefusedNamingTheFile) {
  SyntheticSeries s;
  const auto files = test::writeSynthetic(dir, s);
  std::ifstream in(files[2], std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::string transferSyntax("\x02\x00\x10\x00UI", 6);
  const std::size_t at = bytes.find(transferSyntax);
  ASSERT_NE(at, std::string::npos);
  bytes[at + 4] = ']';
  std::ofstream(files[2], std::ios::binary | std::ios::trunc) << bytes;
  const std::string msg = test::inputErrorMessageOf([&] { loadDicomSeries(dir); });
  EXPECT_NE(msg.find("element (0002,0010) has VR ']I', which is not a DICOM VR"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find(files[2].filename().string()), std::string::npos) << msg;
}

TEST_F(DicomSynthetic, RescaleThatDiffersPerSliceBecomesFloatValues) {
  SyntheticSeries lower;
  lower.studyUid = "1.2.826.0.1.3680043.2.1125.7";
  lower.seriesUid = "1.2.826.0.1.3680043.2.1125.7.1";
  lower.nz = 4;
  test::writeSynthetic(dir, lower);
  SyntheticSeries upper = lower;
  upper.firstSlice = 4;
  upper.intercept = -1000.0;
  upper.slope = 2.0;
  upper.filePrefix = "UP";
  test::writeSynthetic(dir, upper);

  const Volume v = loadDicomSeries(dir);
  ASSERT_EQ(v.type(), VoxelType::F32);
  ASSERT_EQ(v.dims()[2], 8);
  EXPECT_DOUBLE_EQ(v.rescaleSlope, 1.0);
  EXPECT_DOUBLE_EQ(v.rescaleIntercept, 0.0);
  EXPECT_DOUBLE_EQ(v.value(3, 2, 1), test::syntheticValue(lower, 3, 2, 1) - 1024.0);
  EXPECT_DOUBLE_EQ(v.value(3, 2, 6), 2.0 * test::syntheticValue(upper, 3, 2, 2) - 1000.0);
  EXPECT_NE(allWarnings(v).find("differ between slices"), std::string::npos) << allWarnings(v);
}

}  // namespace
}  // namespace easel
