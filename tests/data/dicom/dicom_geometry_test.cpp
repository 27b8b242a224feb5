// arrangeSlices on hand-made headers: the refusals that vtk-dicom's writer cannot produce.
#include "data/io/dicom_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "data/error.h"

namespace easel::dicom {
namespace {

// An axial stack at z = z0 + k * dz, every slice with InstanceNumber-free headers.
std::vector<SliceHeader> axial(int n, double dz, double z0 = -50.0) {
  std::vector<SliceHeader> s;
  for (int k = 0; k < n; ++k) {
    SliceHeader h;
    h.path = "/d/S" + std::to_string(k) + ".dcm";
    h.sopInstanceUid = "1.2.3." + std::to_string(k);
    h.position = glm::dvec3(-120.0, -80.0, z0 + k * dz);
    h.rowDir = glm::dvec3(1, 0, 0);
    h.colDir = glm::dvec3(0, 1, 0);
    h.rowSpacing = 0.5;
    h.colSpacing = 0.7;
    h.rows = h.columns = 16;
    s.push_back(h);
  }
  return s;
}

std::string refusal(const std::vector<SliceHeader>& s) {
  try {
    arrangeSlices(s, "/d");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a refusal";
  return {};
}

TEST(DicomGeometry, SortsByPositionAlongTheNormalWhateverTheFileOrder) {
  auto s = axial(6, -3.0, 0.0);  // z = 0, -3, ..., -15 like the CERR series
  std::reverse(s.begin() + 1, s.end());
  const SliceStack st = arrangeSlices(s, "/d");
  ASSERT_EQ(st.order.size(), 6u);
  for (std::size_t k = 1; k < st.order.size(); ++k) {
    EXPECT_LT(s[st.order[k - 1]].position->z, s[st.order[k]].position->z);
  }
  EXPECT_DOUBLE_EQ(st.voxelToWorld[3].z, -15.0);
  EXPECT_DOUBLE_EQ(st.voxelToWorld[2].z, 3.0);
  EXPECT_DOUBLE_EQ(st.voxelToWorld[0].x, 0.7);  // along a row: PixelSpacing[1]
  EXPECT_DOUBLE_EQ(st.voxelToWorld[1].y, 0.5);  // down a column: PixelSpacing[0]
  EXPECT_TRUE(st.warnings.empty());
}

TEST(DicomGeometry, UnevenSpacingIsRefused) {
  auto s = axial(6, 2.0);
  s[4].position->z += 0.3;
  const std::string msg = refusal(s);
  EXPECT_NE(msg.find("non-uniform slice spacing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("S4.dcm"), std::string::npos) << msg;
}

TEST(DicomGeometry, SmallJitterWithinTolerancePasses) {
  auto s = axial(6, 2.0);
  s[3].position->z += 0.005;
  EXPECT_NO_THROW(arrangeSlices(s, "/d"));
}

TEST(DicomGeometry, GapNamesPositionsAndFiles) {
  auto s = axial(7, 2.0, 0.0);
  s.erase(s.begin() + 3, s.begin() + 5);  // z = 6 and 8 gone
  const std::string msg = refusal(s);
  EXPECT_NE(msg.find("gap of 6 mm between 4 mm (S2.dcm) and 10 mm (S5.dcm)"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("about 2 slices missing"), std::string::npos) << msg;
}

TEST(DicomGeometry, MixedOrientationsAreRefused) {
  auto s = axial(5, 2.0);
  s[2].rowDir = glm::dvec3(0.98, 0.2, 0.0);
  const std::string msg = refusal(s);
  EXPECT_NE(msg.find("mixed slice orientations"), std::string::npos) << msg;
  EXPECT_NE(msg.find("S2.dcm"), std::string::npos) << msg;
}

TEST(DicomGeometry, PositionsOffAStraightLineAreRefused) {
  auto s = axial(6, 2.0);
  s[3].position->x += 1.5;  // not a tilt: only one slice moves sideways
  const std::string msg = refusal(s);
  EXPECT_NE(msg.find("not on a straight line"), std::string::npos) << msg;
}

TEST(DicomGeometry, MissingPositionWithSeveralSlicesIsRefused) {
  auto s = axial(3, 2.0);
  s[1].position.reset();
  EXPECT_NE(refusal(s).find("S1.dcm has no ImagePositionPatient"), std::string::npos);
}

TEST(DicomGeometry, SameInstanceTwiceIsDroppedDifferentInstancesAreNot) {
  auto s = axial(4, 2.0);
  SliceHeader copy = s[2];
  copy.path = "/d/copy.dcm";
  s.push_back(copy);
  const SliceStack st = arrangeSlices(s, "/d");
  EXPECT_EQ(st.order.size(), 4u);
  ASSERT_EQ(st.warnings.size(), 1u);
  EXPECT_NE(st.warnings[0].find("dropped"), std::string::npos) << st.warnings[0];

  s.back().sopInstanceUid = "9.9.9";
  const std::string msg = refusal(s);
  EXPECT_NE(msg.find("S2.dcm and copy.dcm"), std::string::npos) << msg;
}

TEST(DicomGeometry, SingleSliceTakesItsThicknessAlongTheNormal) {
  auto s = axial(1, 2.0);
  s[0].rowDir = glm::dvec3(0, 1, 0);  // sagittal
  s[0].colDir = glm::dvec3(0, 0, -1);
  s[0].sliceThickness = 4.0;
  const SliceStack st = arrangeSlices(s, "/d");
  EXPECT_DOUBLE_EQ(st.voxelToWorld[2].x, -4.0);  // (0,1,0) x (0,0,-1) = (-1,0,0)
  EXPECT_DOUBLE_EQ(st.voxelToWorld[2].y, 0.0);
}

TEST(DicomGeometry, DifferentImageSizesAreRefused) {
  auto s = axial(3, 2.0);
  s[1].rows = 8;
  EXPECT_NE(refusal(s).find("differ in image size"), std::string::npos);
}

}  // namespace
}  // namespace easel::dicom
