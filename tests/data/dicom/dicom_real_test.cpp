// The shared real DICOM studies: CERR head & neck (uncompressed, InstanceNumber 1 everywhere,
// values above BitsStored) and the TotalSegmentator body CT (JPEG 2000 lossless).
#include <gtest/gtest.h>
#include <vtkDICOMDictionary.h>
#include <vtkDICOMMetaData.h>
#include <vtkDICOMReader.h>
#include <vtkImageData.h>
#include <vtkNIFTIImageReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <vector>

#include "data/io/dicom_series.h"
#include "tests/support/data_root.h"

namespace easel {
namespace {

std::string allWarnings(const Volume& v) {
  std::string s;
  for (const std::string& w : v.warnings) s += w + "\n";
  return s;
}

// Reads one file on its own with vtk-dicom: its z position and stored pixels (file row order).
struct OneSlice {
  double z = 0.0;
  std::vector<unsigned short> pixels;
};

OneSlice readOne(const std::filesystem::path& file) {
  auto r = vtkSmartPointer<vtkDICOMReader>::New();
  r->SetFileName(file.string().c_str());
  r->AutoRescaleOff();
  r->SetMemoryRowOrderToFileNative();
  r->Update();
  OneSlice s;
  s.z = r->GetMetaData()->Get(DC::ImagePositionPatient).GetDouble(2);
  vtkImageData* img = r->GetOutput();
  const auto* p = static_cast<const unsigned short*>(img->GetScalarPointer());
  s.pixels.assign(p, p + img->GetNumberOfPoints());
  return s;
}

TEST(DicomReal, CerrHeadNeckSeries) {
  EASEL_REQUIRE_DATA(dir, "ct-dicom-headneck-cerr/dicom");
  const auto t0 = std::chrono::steady_clock::now();
  const Volume v = loadDicomSeries(dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "CERR series (511x511x90) loaded in " << seconds << " s\n";
  RecordProperty("load_seconds", std::to_string(seconds));

  ASSERT_EQ(v.dims(), (std::array<int, 3>{511, 511, 90}));
  EXPECT_EQ(v.type(), VoxelType::U16);
  EXPECT_NEAR(v.spacing().x, 1.0, 1e-9);
  EXPECT_NEAR(v.spacing().y, 1.0, 1e-9);
  EXPECT_NEAR(v.spacing().z, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(v.rescaleIntercept, -1024.0);
  const ValueRange hu = v.valueRange();
  EXPECT_DOUBLE_EQ(hu.min, -1024.0);
  EXPECT_DOUBLE_EQ(hu.max, 3844.0);  // raw 4868 > 4095: not masked to 12 bits
  EXPECT_NE(allWarnings(v).find("29 voxels have stored values outside BitsStored = 12"),
            std::string::npos)
      << allWarnings(v);

  // Ordered by ImagePositionPatient (z = -267 .. 0), not by InstanceNumber (1 on every slice).
  EXPECT_NEAR(v.voxelToWorld[3].z, -267.0, 1e-6);
  EXPECT_NEAR(v.voxelToWorld[2].z, 3.0, 1e-9);
  for (const char* name : {"IMG_00000.dcm", "IMG_00037.dcm", "IMG_00089.dcm"}) {
    const OneSlice one = readOne(dir / name);
    const int k = static_cast<int>(std::lround((one.z - v.voxelToWorld[3].z) / 3.0));
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 90);
    const auto* slice = v.as<std::uint16_t>() + std::size_t(k) * 511 * 511;
    EXPECT_TRUE(std::equal(one.pixels.begin(), one.pixels.end(), slice))
        << name << " (z = " << one.z << ") is not slice " << k;
  }
}

TEST(DicomReal, CerrListing) {
  EASEL_REQUIRE_DATA(dir, "ct-dicom-headneck-cerr/dicom");
  const auto list = listDicomSeries(dir);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].sliceCount, 90);
  EXPECT_EQ(list[0].modality, "CT");
  EXPECT_NE(list[0].patientName.find("head_neck"), std::string::npos) << list[0].patientName;
}

TEST(DicomReal, Jpeg2000BodySeriesDecodes) {
  EASEL_REQUIRE_DATA(dir, "ct-dicom-j2k-body-totalseg/dicom");
  const auto t0 = std::chrono::steady_clock::now();
  const Volume v = loadDicomSeries(dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "J2K series (512x512x20) loaded in " << seconds << " s\n";

  ASSERT_EQ(v.dims(), (std::array<int, 3>{512, 512, 20}));
  EXPECT_NEAR(v.spacing().z, 2.0, 1e-6);
  EXPECT_NEAR(v.spacing().x, 0.977, 1e-3);
  EXPECT_NEAR(v.voxelToWorld[3].z, -804.5, 1e-6);

  // Plausible HU: outside the body is air (~-1000), the body's bulk is soft tissue (~40).
  ASSERT_EQ(v.type(), VoxelType::U16);
  std::vector<double> hu;
  hu.reserve(v.voxelCount());
  const auto* raw = v.as<std::uint16_t>();
  for (std::size_t n = 0; n < v.voxelCount(); ++n) {
    hu.push_back(raw[n] * v.rescaleSlope + v.rescaleIntercept);
  }
  std::size_t air = 0, soft = 0;
  for (double h : hu) {
    air += (h > -1100 && h < -900);
    soft += (h > -100 && h < 150);
  }
  EXPECT_GT(double(air) / hu.size(), 0.2) << "air fraction";
  EXPECT_GT(double(soft) / hu.size(), 0.2) << "soft tissue fraction";
  std::vector<double> body;
  for (double h : hu) {
    if (h > -200 && h < 300) body.push_back(h);
  }
  std::nth_element(body.begin(), body.begin() + body.size() / 2, body.end());
  const double median = body[body.size() / 2];
  EXPECT_GT(median, 0.0);
  EXPECT_LT(median, 100.0);

  const auto list = listDicomSeries(dir);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_TRUE(list[0].seriesUid.empty());
  EXPECT_EQ(list[0].sliceCount, 20);
}

TEST(DicomReal, Jpeg2000LabelMapIsOnTheSameGrid) {
  EASEL_REQUIRE_DATA(dir, "ct-dicom-j2k-body-totalseg/dicom");
  EASEL_REQUIRE_DATA(labels, "ct-dicom-j2k-body-totalseg/example_seg_dicom.nii.gz");
  const Volume v = loadDicomSeries(dir);
  auto r = vtkSmartPointer<vtkNIFTIImageReader>::New();
  r->SetFileName(labels.string().c_str());
  r->Update();
  const int* d = r->GetOutput()->GetDimensions();
  EXPECT_EQ(v.dims(), (std::array<int, 3>{d[0], d[1], d[2]}));
  const double* s = r->GetOutput()->GetSpacing();
  EXPECT_NEAR(v.spacing().x, s[0], 1e-3);
  EXPECT_NEAR(v.spacing().z, s[2], 1e-3);
}

}  // namespace
}  // namespace easel
