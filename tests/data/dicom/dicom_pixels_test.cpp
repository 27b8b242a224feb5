// copySlice: stored values kept bit for bit, BitsStored overflow counted, never masked.
#include "data/io/dicom_pixels.h"

#include <gtest/gtest.h>

#include <cstdint>

#include "data/error.h"

namespace easel::dicom {
namespace {

TEST(DicomPixels, UnsignedValuesAboveBitsStoredAreCountedAndKept) {
  const std::uint16_t raw[5] = {0, 4095, 4096, 4868, 17};
  Volume v({5, 1, 1}, VoxelType::U16);
  SliceSource s;
  s.data = raw;
  s.kind = PixelKind::U16;
  s.values = 5;
  s.bitsStored = 12;
  const OutOfRange r = copySlice(s, v, 0);
  EXPECT_EQ(r.count, 2u);
  EXPECT_EQ(r.min, 4096.0);
  EXPECT_EQ(r.max, 4868.0);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(v.stored(i, 0, 0), raw[i]);
}

TEST(DicomPixels, SignedRangeIsCheckedOnBothSides) {
  const std::int16_t raw[4] = {-2048, 2047, -2049, 2048};
  Volume v({4, 1, 1}, VoxelType::I16);
  SliceSource s;
  s.data = raw;
  s.kind = PixelKind::I16;
  s.values = 4;
  s.bitsStored = 12;
  s.isSigned = true;
  EXPECT_EQ(copySlice(s, v, 0).count, 2u);
  EXPECT_EQ(v.stored(2, 0, 0), -2049.0);
}

TEST(DicomPixels, RescaleOnCopyWritesPhysicalFloats) {
  const std::uint16_t raw[2] = {10, 1000};
  Volume v({2, 1, 2}, VoxelType::F32);
  SliceSource s;
  s.data = raw;
  s.kind = PixelKind::U16;
  s.values = 2;
  s.applyRescale = true;
  s.slope = 2.0;
  s.intercept = -1000.0;
  copySlice(s, v, 2);  // second slice
  EXPECT_EQ(v.stored(0, 0, 1), -980.0);
  EXPECT_EQ(v.stored(1, 0, 1), 1000.0);
  EXPECT_EQ(v.stored(0, 0, 0), 0.0);
  EXPECT_THROW(copySlice(s, v, 3), Error);  // would run past the volume
}

TEST(DicomPixels, EightBitSignedWidensToI16) {
  EXPECT_EQ(voxelTypeFor(PixelKind::I8), VoxelType::I16);
  EXPECT_EQ(voxelTypeFor(PixelKind::U8), VoxelType::U8);
  EXPECT_EQ(voxelTypeFor(PixelKind::I32), VoxelType::F32);
}

}  // namespace
}  // namespace easel::dicom
