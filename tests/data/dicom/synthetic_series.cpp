#include "tests/data/dicom/synthetic_series.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkDICOMCTGenerator.h>
#include <vtkDICOMDictionary.h>
#include <vtkDICOMMetaData.h>
#include <vtkDICOMUIDGenerator.h>
#include <vtkDICOMWriter.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <stdexcept>

namespace easel::test {
namespace fs = std::filesystem;

namespace {

// vtkDICOMGenerator always makes new study and series UIDs; this one hands out fixed ones, so
// that two writes can produce parts of one series.
class FixedSeriesUids : public vtkDICOMUIDGenerator {
 public:
  static FixedSeriesUids* New() {
    auto* g = new FixedSeriesUids;
    g->InitializeObjectBase();
    return g;
  }
  std::string GenerateUID(vtkDICOMTag tag) override {
    if (tag == vtkDICOMTag(DC::StudyInstanceUID)) return study;
    if (tag == vtkDICOMTag(DC::SeriesInstanceUID)) return series;
    return vtkDICOMUIDGenerator::GenerateUID(tag);
  }
  void GenerateUIDs(vtkDICOMTag tag, vtkStringArray* uids) override {
    if (tag == vtkDICOMTag(DC::StudyInstanceUID) || tag == vtkDICOMTag(DC::SeriesInstanceUID)) {
      for (vtkIdType i = 0; i < uids->GetNumberOfValues(); ++i) uids->SetValue(i, GenerateUID(tag));
      return;
    }
    vtkDICOMUIDGenerator::GenerateUIDs(tag, uids);
  }
  std::string study, series;
};

}  // namespace

int syntheticValue(const SyntheticSeries& s, int i, int j, int k) {
  return s.valueOffset + i + s.nx * (j + s.ny * (s.firstSlice + k));
}

glm::ivec3 syntheticIndex(const SyntheticSeries& s, int value) {
  value -= s.valueOffset;
  return {value % s.nx, (value / s.nx) % s.ny, value / (s.nx * s.ny)};
}

glm::dvec3 syntheticWorld(const SyntheticSeries& s, glm::dvec3 ijk) {
  return glm::dvec3(s.patientMatrix * glm::dvec4(ijk * s.spacing, 1.0));
}

std::vector<fs::path> writeSynthetic(const fs::path& dir, const SyntheticSeries& s) {
  fs::create_directories(dir);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(s.nx, s.ny, s.nz);
  image->SetSpacing(s.spacing.x, s.spacing.y, s.spacing.z);
  image->SetOrigin(0.0, 0.0, s.firstSlice * s.spacing.z);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* p = static_cast<short*>(image->GetScalarPointer());
  for (int k = 0; k < s.nz; ++k)
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) *p++ = static_cast<short>(syntheticValue(s, i, j, k));

  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) matrix->SetElement(r, c, s.patientMatrix[c][r]);

  auto meta = vtkSmartPointer<vtkDICOMMetaData>::New();
  meta->Set(DC::PatientName, "Synthetic^Phantom");
  meta->Set(DC::StudyDescription, "easel test study");
  if (s.kvp > 0.0) meta->Set(DC::KVP, s.kvp);
  if (!s.frameOfReferenceUid.empty()) meta->Set(DC::FrameOfReferenceUID, s.frameOfReferenceUid);
  auto generator = vtkSmartPointer<vtkDICOMCTGenerator>::New();
  if (!s.studyUid.empty() || !s.seriesUid.empty()) {
    auto uids = vtkSmartPointer<FixedSeriesUids>::New();
    uids->study = s.studyUid;
    uids->series = s.seriesUid;
    generator->SetUIDGenerator(uids);
  }

  auto writer = vtkSmartPointer<vtkDICOMWriter>::New();
  writer->SetInputData(image);
  writer->SetGenerator(generator);
  writer->SetMetaData(meta);
  writer->SetPatientMatrix(matrix);
  writer->SetSeriesDescription(s.description.c_str());
  writer->SetRescaleSlope(s.slope);
  writer->SetRescaleIntercept(s.intercept);
  if (s.fileNativeRows) writer->SetMemoryRowOrderToFileNative();
  const std::string prefix = (dir / s.filePrefix).string();
  writer->SetFilePrefix(prefix.c_str());
  writer->SetFilePattern("%s-%04d.dcm");
  writer->Write();
  if (writer->GetErrorCode() != 0) throw std::runtime_error("vtkDICOMWriter failed in " + prefix);

  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().starts_with(s.filePrefix + "-")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

fs::path freshTempDir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = "easel-dicom-" + std::to_string(::getpid()) + "-" + tag;
  if (info) name += std::string("-") + info->name();
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace easel::test
