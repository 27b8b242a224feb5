#include "data/io/dicom_pixels.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "data/error.h"

namespace easel::dicom {
namespace {

template <class Src, class Dst>
OutOfRange copyTyped(const SliceSource& s, Dst* dst) {
  const Src* src = static_cast<const Src*>(s.data);
  OutOfRange r;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  if (std::numeric_limits<Src>::is_integer && s.bitsStored > 0 &&
      s.bitsStored < int(8 * sizeof(Src))) {
    const double span = double(std::uint64_t{1} << s.bitsStored);
    lo = s.isSigned ? -span / 2 : 0.0;
    hi = s.isSigned ? span / 2 - 1 : span - 1;
  }
  r.min = std::numeric_limits<double>::infinity();
  r.max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.values; ++i) {
    const double v = double(src[i]);
    if (v < lo || v > hi) {
      ++r.count;
      r.min = std::min(r.min, v);
      r.max = std::max(r.max, v);
    }
    if constexpr (std::is_same_v<Dst, float>) {
      dst[i] = float(s.applyRescale ? v * s.slope + s.intercept : v);
    } else {
      dst[i] = static_cast<Dst>(src[i]);
    }
  }
  if (r.count == 0) r.min = r.max = 0.0;
  return r;
}

template <class Dst>
OutOfRange copyTo(const SliceSource& s, Dst* dst) {
  switch (s.kind) {
    case PixelKind::U8:
      return copyTyped<std::uint8_t>(s, dst);
    case PixelKind::I8:
      return copyTyped<std::int8_t>(s, dst);
    case PixelKind::U16:
      return copyTyped<std::uint16_t>(s, dst);
    case PixelKind::I16:
      return copyTyped<std::int16_t>(s, dst);
    case PixelKind::U32:
      return copyTyped<std::uint32_t>(s, dst);
    case PixelKind::I32:
      return copyTyped<std::int32_t>(s, dst);
    case PixelKind::F32:
      return copyTyped<float>(s, dst);
    case PixelKind::F64:
      return copyTyped<double>(s, dst);
  }
  return {};
}

}  // namespace

void OutOfRange::merge(const OutOfRange& o) {
  if (o.count == 0) return;
  min = count ? std::min(min, o.min) : o.min;
  max = count ? std::max(max, o.max) : o.max;
  count += o.count;
}

VoxelType voxelTypeFor(PixelKind kind) {
  switch (kind) {
    case PixelKind::U8:
      return VoxelType::U8;
    case PixelKind::I8:
    case PixelKind::I16:
      return VoxelType::I16;
    case PixelKind::U16:
      return VoxelType::U16;
    default:
      return VoxelType::F32;
  }
}

bool isInteger(PixelKind kind) { return kind != PixelKind::F32 && kind != PixelKind::F64; }

OutOfRange copySlice(const SliceSource& s, Volume& dst, std::size_t firstValue) {
  if (firstValue + s.values > dst.voxelCount() * std::size_t(dst.components())) {
    throw Error("DICOM slice copy out of the volume's bounds");
  }
  if (s.applyRescale && dst.type() != VoxelType::F32) {
    throw Error("DICOM rescale on copy needs a float32 volume");
  }
  switch (dst.type()) {
    case VoxelType::U8:
      return copyTo(s, dst.as<std::uint8_t>() + firstValue);
    case VoxelType::I16:
      return copyTo(s, dst.as<std::int16_t>() + firstValue);
    case VoxelType::U16:
      return copyTo(s, dst.as<std::uint16_t>() + firstValue);
    case VoxelType::F32:
      return copyTo(s, dst.as<float>() + firstValue);
  }
  return {};
}

}  // namespace easel::dicom
