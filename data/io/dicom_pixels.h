#pragma once
// Copies decoded DICOM slices into a Volume: stored values are kept exactly (never masked to
// BitsStored), values outside BitsStored are counted so that the loader can report them.
#include <cstddef>

#include "data/volume.h"

namespace easel::dicom {

enum class PixelKind { U8, I8, U16, I16, U32, I32, F32, F64 };

// The voxel type that holds `kind` without loss; 32-bit and float data go to F32.
VoxelType voxelTypeFor(PixelKind kind);
bool isInteger(PixelKind kind);

struct SliceSource {
  const void* data = nullptr;
  PixelKind kind = PixelKind::U16;
  std::size_t values = 0;  // samples in the slice (pixels * components)
  int bitsStored = 0;      // 0: no range check
  bool isSigned = false;
  // When set, the destination receives slope * stored + intercept (F32 destinations only).
  bool applyRescale = false;
  double slope = 1.0;
  double intercept = 0.0;
};

struct OutOfRange {
  std::size_t count = 0;
  double min = 0.0;  // extremes among the out-of-range values
  double max = 0.0;
  void merge(const OutOfRange& o);
};

// Writes the slice at `firstValue` (an index into the volume's samples).
OutOfRange copySlice(const SliceSource& src, Volume& dst, std::size_t firstValue);

}  // namespace easel::dicom
