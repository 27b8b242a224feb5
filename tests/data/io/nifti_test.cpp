// NIfTI: hand-written headers (so VTK's reader is checked against the standard, not against
// VTK's writer) covering qform, sform, qfac = -1, flipped sforms, rescale and type conversion.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "data/io/nifti_geometry.h"
#include "tests/data/io/io_test_util.h"

namespace easel::test {
namespace {

constexpr std::array<int, 3> kDims{4, 5, 6};

NiftiSpec codedFloatSpec() {
  NiftiSpec s;
  s.dims = kDims;
  s.voxels = asBytes(codedVoxels<float>(kDims));
  return s;
}

Volume writeAndLoad(const TempDir& dir, const NiftiSpec& spec, const std::string& name = "v.nii") {
  const auto path = dir / name;
  const std::string bytes = niftiBytes(spec);
  writeBytes(path, name.ends_with(".gz") ? gzipBytes(bytes) : bytes);
  return loadVolume(path);
}

bool hasWarning(const Volume& v, const std::string& part) {
  for (const auto& w : v.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

TEST(IoNifti, QformRotationSpacingOriginInLps) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.qformCode = 1;
  s.quatern[2] = 1.0f;  // (b,c,d) = (0,0,1): 180 degrees about z, R = diag(-1,-1,1)
  s.pixdim[1] = 0.5f;
  s.pixdim[2] = 0.75f;
  s.pixdim[3] = 1.25f;
  s.qoffset[0] = 10.0f;
  s.qoffset[1] = -20.0f;
  s.qoffset[2] = 30.0f;
  const Volume v = writeAndLoad(dir, s);
  // RAS x = -0.5 i + 10, y = -0.75 j - 20, z = 1.25 k + 30; LPS negates x and y.
  const glm::dmat4 expected = affine(glm::dmat3(glm::dvec3(0.5, 0, 0), glm::dvec3(0, 0.75, 0), glm::dvec3(0, 0, 1.25)),
                                     {-10.0, 20.0, 30.0});
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, expected));
  EXPECT_EQ(v.frameNote, "RAS (NIfTI qform), converted to LPS");
  EXPECT_EQ(v.type(), VoxelType::F32);
}

TEST(IoNifti, QformNinetyDegreesAboutZ) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.qformCode = 1;
  s.quatern[2] = float(std::sqrt(0.5));  // 90 degrees about z: i -> +y (anterior), j -> -x (right)
  s.qoffset[0] = 1.0f;
  const Volume v = writeAndLoad(dir, s);
  // RAS: (x,y,z) = (-j + 1, i, k); LPS: (j - 1, -i, k).
  const glm::dmat4 expected = affine(glm::dmat3(glm::dvec3(0, -1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1)),
                                     {-1.0, 0.0, 0.0});
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, expected, 1e-6));  // quaternion stored as float
}

TEST(IoNifti, QfacMinusOneReversesSliceAxis) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.qformCode = 1;
  s.pixdim[0] = -1.0f;
  s.pixdim[3] = 2.0f;
  s.qoffset[2] = 7.0f;
  const Volume v = writeAndLoad(dir, s);
  // RAS z = -2 k + 7 (qfac flips the third column); x and y negate for LPS.
  const glm::dmat4 expected = affine(glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, -2)),
                                     {0.0, 0.0, 7.0});
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, expected));
}

TEST(IoNifti, SformOnlyGeneralAffine) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.sformCode = 2;
  // i -> RAS y, j -> -RAS x, k -> z, with a shear of k into x.
  const float srow[3][4] = {{0, -0.75f, 0.25f, 5}, {0.5f, 0, 0, -6}, {0, 0, 1.25f, 7}};
  std::memcpy(s.srow, srow, sizeof srow);
  const Volume v = writeAndLoad(dir, s);
  const glm::dmat4 ras = affine(glm::dmat3(glm::dvec3(0, 0.5, 0), glm::dvec3(-0.75, 0, 0), glm::dvec3(0.25, 0, 1.25)),
                                {5, -6, 7});
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, rasToLps() * ras));
  EXPECT_EQ(v.frameNote, "RAS (NIfTI sform), converted to LPS");
}

TEST(IoNifti, FlippedSformWithoutQformMakesVtkReverseSlices) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.sformCode = 1;
  const float srow[3][4] = {{-2, 0, 0, 90}, {0, 2, 0, -126}, {0, 0, 2, -72}};  // MNI-like, det < 0
  std::memcpy(s.srow, srow, sizeof srow);
  const Volume v = writeAndLoad(dir, s);
  const glm::dmat4 ras = affine(glm::dmat3(glm::dvec3(-2, 0, 0), glm::dvec3(0, 2, 0), glm::dvec3(0, 0, 2)),
                                {90, -126, -72});
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, rasToLps() * ras));
}

TEST(IoNifti, FlippedSformAgreeingWithQfacMinusOneQform) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.sformCode = 1;
  s.qformCode = 1;
  s.quatern[1] = 1.0f;  // 180 degrees about y: R = diag(-1, 1, -1)
  s.pixdim[0] = -1.0f;  // qfac -1 => qform = diag(-1, 1, 1): the same as the sform below
  s.pixdim[1] = s.pixdim[2] = s.pixdim[3] = 2.0f;
  s.qoffset[0] = 90.0f;
  s.qoffset[1] = -126.0f;
  s.qoffset[2] = -72.0f;
  const float srow[3][4] = {{-2, 0, 0, 90}, {0, 2, 0, -126}, {0, 0, 2, -72}};
  std::memcpy(s.srow, srow, sizeof srow);
  const Volume v = writeAndLoad(dir, s);
  const glm::dmat4 ras = affine(glm::dmat3(glm::dvec3(-2, 0, 0), glm::dvec3(0, 2, 0), glm::dvec3(0, 0, 2)),
                                {90, -126, -72});
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, rasToLps() * ras));
  EXPECT_FALSE(hasWarning(v, "disagree")) << "qform and sform describe the same frame";
}

TEST(IoNifti, FlippedSformBesideUnflippedQformKeepsSliceOrder) {
  // qfac = +1, so VTK keeps the file's slice order although the sform (which wins) flips.
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.qformCode = 1;
  s.sformCode = 1;
  const float srow[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, -1.5f, 9}};
  std::memcpy(s.srow, srow, sizeof srow);
  const Volume v = writeAndLoad(dir, s);
  const glm::dmat4 ras = affine(glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1.5)), {0, 0, 9});
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, rasToLps() * ras));
  EXPECT_TRUE(hasWarning(v, "qform and sform disagree"));
}

TEST(IoNifti, SformWinsOverDifferentQform) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.qformCode = 1;
  s.qoffset[0] = 100.0f;
  s.sformCode = 1;
  const float srow[3][4] = {{1, 0, 0, -3}, {0, 1, 0, 4}, {0, 0, 1, 5}};
  std::memcpy(s.srow, srow, sizeof srow);
  const Volume v = writeAndLoad(dir, s);
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, rasToLps() * affine(glm::dmat3(1.0), {-3, 4, 5})));
  EXPECT_TRUE(hasWarning(v, "qform and sform disagree"));
  s.sformCode = 0;  // now the qform counts
  const Volume q = writeAndLoad(dir, s, "q.nii");
  EXPECT_TRUE(voxelsAtFileWorld(q, kDims, rasToLps() * affine(glm::dmat3(1.0), {100, 0, 0})));
}

TEST(IoNifti, NoOrientationIsAxisAlignedWithWarning) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.pixdim[1] = 3.0f;
  const Volume v = writeAndLoad(dir, s);
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, rasToLps() * affine(glm::dmat3(glm::dvec3(3, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)), {0, 0, 0})));
  EXPECT_TRUE(hasWarning(v, "no orientation"));
}

TEST(IoNifti, GzipRoundTrip) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.qformCode = 1;
  s.pixdim[0] = -1.0f;
  s.qoffset[1] = 2.5f;
  const Volume v = writeAndLoad(dir, s, "v.nii.gz");
  EXPECT_TRUE(voxelsAtFileWorld(v, kDims, rasToLps() * affine(glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1)), {0, 2.5, 0})));
}

TEST(IoNifti, RescaleSlopeAndIntercept) {
  TempDir dir;
  NiftiSpec s;
  s.dims = kDims;
  s.datatype = 4;  // int16
  s.bitpix = 16;
  s.sformCode = 1;
  s.srow[0][0] = s.srow[1][1] = s.srow[2][2] = 1.0f;
  s.sclSlope = 2.0f;
  s.sclInter = -1024.0f;
  s.voxels = asBytes(codedVoxels<std::int16_t>(kDims));
  const Volume v = writeAndLoad(dir, s);
  EXPECT_EQ(v.type(), VoxelType::I16);
  EXPECT_DOUBLE_EQ(v.rescaleSlope, 2.0);
  EXPECT_DOUBLE_EQ(v.rescaleIntercept, -1024.0);
  const double stored = v.stored(3, 2, 1);
  EXPECT_DOUBLE_EQ(v.value(3, 2, 1), stored * 2.0 - 1024.0);

  s.sclSlope = 0.0f;  // "no scaling" by the standard, whatever scl_inter says
  s.sclInter = 5.0f;
  const Volume u = writeAndLoad(dir, s, "u.nii");
  EXPECT_DOUBLE_EQ(u.rescaleSlope, 1.0);
  EXPECT_DOUBLE_EQ(u.rescaleIntercept, 0.0);
}

TEST(IoNifti, TypeConversions) {
  TempDir dir;
  NiftiSpec s;
  s.dims = {2, 2, 1};
  s.sformCode = 1;
  s.srow[0][0] = s.srow[1][1] = s.srow[2][2] = 1.0f;

  s.datatype = 256;  // int8 -> int16, exact
  s.bitpix = 8;
  s.voxels = asBytes(std::vector<std::int8_t>{-128, -1, 0, 127});
  Volume v = writeAndLoad(dir, s, "i8.nii");
  EXPECT_EQ(v.type(), VoxelType::I16);
  EXPECT_EQ(v.stored(0, 0, 0), -128);
  EXPECT_EQ(v.stored(1, 1, 0), 127);
  EXPECT_TRUE(v.warnings.empty());

  s.datatype = 8;  // int32 -> float32; 2^24 + 1 does not survive
  s.bitpix = 32;
  s.voxels = asBytes(std::vector<std::int32_t>{-5, 7, 1 << 20, (1 << 24) + 1});
  v = writeAndLoad(dir, s, "i32.nii");
  EXPECT_EQ(v.type(), VoxelType::F32);
  EXPECT_EQ(v.stored(0, 0, 0), -5);
  EXPECT_EQ(v.stored(0, 1, 0), 1 << 20);
  EXPECT_TRUE(hasWarning(v, "changed 1 of 4 values")) << (v.warnings.empty() ? "" : v.warnings[0]);

  s.datatype = 768;  // uint32 -> float32, exact
  s.voxels = asBytes(std::vector<std::uint32_t>{0, 1, 65536, 4000000});
  v = writeAndLoad(dir, s, "u32.nii");
  EXPECT_EQ(v.stored(1, 1, 0), 4000000);
  EXPECT_TRUE(v.warnings.empty());

  s.datatype = 64;  // float64 -> float32
  s.bitpix = 64;
  s.voxels = asBytes(std::vector<double>{0.5, 0.1, -2.0, 1e300});
  v = writeAndLoad(dir, s, "f64.nii");
  EXPECT_EQ(v.type(), VoxelType::F32);
  EXPECT_EQ(v.stored(0, 0, 0), 0.5);
  EXPECT_TRUE(hasWarning(v, "changed 2 of 4 values"));  // 0.1 rounds, 1e300 overflows

  s.datatype = 128;  // RGB24 -> 3 x uint8
  s.bitpix = 24;
  s.voxels = std::string("\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c", 12);
  v = writeAndLoad(dir, s, "rgb.nii");
  EXPECT_EQ(v.type(), VoxelType::U8);
  EXPECT_EQ(v.components(), 3);
  EXPECT_EQ(v.stored(1, 0, 0, 2), 6);
}

TEST(IoNifti, NonFiniteVoxelsAreKeptAndCounted) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.sformCode = 1;
  s.srow[0][0] = s.srow[1][1] = s.srow[2][2] = 1.0f;
  std::vector<float> vox = codedVoxels<float>(kDims);
  vox[3] = std::numeric_limits<float>::quiet_NaN();
  vox[10] = std::numeric_limits<float>::quiet_NaN();
  vox[11] = std::numeric_limits<float>::infinity();
  s.voxels = asBytes(vox);
  const Volume v = writeAndLoad(dir, s);
  EXPECT_EQ(v.nonFiniteCount(), 3u);
  EXPECT_TRUE(std::isnan(v.stored(3, 0, 0)));
  EXPECT_TRUE(hasWarning(v, "3 of 120 voxel values are NaN or infinite"));
  EXPECT_EQ(v.storedRange().max, 119.0);
}

TEST(IoNifti, TimeSeriesLoadsFirstVolumeWithWarning) {
  TempDir dir;
  NiftiSpec s = codedFloatSpec();
  s.dim0 = 4;
  s.dim4 = 2;
  std::vector<float> vox = codedVoxels<float>(kDims);
  std::vector<float> second(vox.size(), -1.0f);
  s.voxels = asBytes(vox) + asBytes(second);
  s.sformCode = 1;
  s.srow[0][0] = s.srow[1][1] = s.srow[2][2] = 1.0f;
  const Volume v = writeAndLoad(dir, s);
  EXPECT_EQ(v.components(), 1);
  EXPECT_EQ(v.storedRange().min, 0.0);
  EXPECT_TRUE(hasWarning(v, "2 time points"));
}

TEST(IoNifti, NonPositivePixdimIsRefusedWhenItCarriesSpacing) {
  TempDir dir;
  for (float bad : {0.0f, -1.5f}) {
    NiftiSpec s = codedFloatSpec();
    s.qformCode = 1;
    s.pixdim[2] = bad;
    const auto path = dir / "bad.nii";
    writeBytes(path, niftiBytes(s));
    try {
      loadVolume(path);
      ADD_FAILURE() << "pixdim " << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.path(), path.string());
      EXPECT_NE(std::string(e.what()).find("pixdim[2]"), std::string::npos) << e.what();
    }
  }
}

TEST(IoNiftiGeometry, QuaternionToMatrixMatchesTheStandardsFormula) {
  io::NiftiOrientationFields f;
  f.qformCode = 1;
  // 120 degrees about (1,1,1)/sqrt(3): a = 0.5, b = c = d = 0.5; cycles x -> y -> z -> x.
  f.quatern[0] = f.quatern[1] = f.quatern[2] = 0.5;
  f.pixdim[1] = 2.0;
  const glm::dmat4 m = io::niftiQform(f);
  EXPECT_TRUE(matricesNear(m, affine(glm::dmat3(glm::dvec3(0, 2, 0), glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0)), {0, 0, 0}), 1e-12));
}

}  // namespace
}  // namespace easel::test
