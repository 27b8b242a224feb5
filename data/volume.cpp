#include "data/volume.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "data/error.h"
#include "data/host_memory.h"

namespace easel {

const char* voxelTypeName(VoxelType t) {
  switch (t) {
    case VoxelType::U8: return "uint8";
    case VoxelType::I16: return "int16";
    case VoxelType::U16: return "uint16";
    case VoxelType::F32: return "float32";
  }
  return "?";
}

std::size_t voxelTypeSize(VoxelType t) {
  switch (t) {
    case VoxelType::U8: return 1;
    case VoxelType::I16: return 2;
    case VoxelType::U16: return 2;
    case VoxelType::F32: return 4;
  }
  return 0;
}

// 2^34 bytes: far above any study a desktop viewer can hold, low enough to catch overflowed
// dimensions read from a corrupt header before we try to allocate them.
constexpr std::size_t kMaxVolumeBytes = std::size_t{1} << 34;
constexpr std::size_t kHostCheckBytes = std::size_t{1} << 20;

Volume::Volume(std::array<int, 3> dims, VoxelType type, int components)
    : dims_(dims), components_(components), type_(type) {
  for (int d : dims)
    if (d <= 0)
      throw Error("volume dimensions must be positive, got " + std::to_string(dims[0]) + "x" +
                  std::to_string(dims[1]) + "x" + std::to_string(dims[2]));
  if (components < 1 || components > 4)
    throw Error("volume must have 1-4 components, got " + std::to_string(components));
  const double bytes = double(dims[0]) * dims[1] * dims[2] * components * voxelTypeSize(type);
  if (bytes > double(kMaxVolumeBytes))
    throw LimitError("volume of " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                     std::to_string(dims[2]) + " " + voxelTypeName(type) + " needs " +
                     std::to_string(bytes / (1 << 30)) + " GiB, above the 16 GiB host limit");
  // Small volumes skip the /proc read: they cannot be what exhausts memory.
  if (bytes >= double(kHostCheckBytes))
    requireHostMemory("a volume of " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
                          "x" + std::to_string(dims[2]) + " " + voxelTypeName(type) +
                          (components > 1 ? " x " + std::to_string(components) + " channels" : ""),
                      bytes);
  bytes_.resize(std::size_t(bytes));
}

std::size_t Volume::voxelCount() const {
  return std::size_t(dims_[0]) * dims_[1] * dims_[2];
}

double Volume::stored(int i, int j, int k, int c) const {
  const std::size_t idx =
      ((std::size_t(k) * dims_[1] + j) * dims_[0] + i) * components_ + c;
  switch (type_) {
    case VoxelType::U8: return as<std::uint8_t>()[idx];
    case VoxelType::I16: return as<std::int16_t>()[idx];
    case VoxelType::U16: return as<std::uint16_t>()[idx];
    case VoxelType::F32: return as<float>()[idx];
  }
  return 0.0;
}

void Volume::setStored(int i, int j, int k, double v, int c) {
  const std::size_t idx =
      ((std::size_t(k) * dims_[1] + j) * dims_[0] + i) * components_ + c;
  auto clampTo = [v](double lo, double hi) { return std::clamp(std::round(v), lo, hi); };
  switch (type_) {
    case VoxelType::U8: as<std::uint8_t>()[idx] = std::uint8_t(clampTo(0, 255)); break;
    case VoxelType::I16: as<std::int16_t>()[idx] = std::int16_t(clampTo(-32768, 32767)); break;
    case VoxelType::U16: as<std::uint16_t>()[idx] = std::uint16_t(clampTo(0, 65535)); break;
    case VoxelType::F32: as<float>()[idx] = float(v); break;
  }
  statsValid_ = false;
  revision_ = nextRevision();
}

std::uint64_t Volume::nextRevision() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

glm::dvec3 Volume::spacing() const {
  return {glm::length(glm::dvec3(voxelToWorld[0])), glm::length(glm::dvec3(voxelToWorld[1])),
          glm::length(glm::dvec3(voxelToWorld[2]))};
}

double Volume::minSpacing() const {
  const glm::dvec3 s = spacing();
  return std::min({s.x, s.y, s.z});
}

Bounds Volume::worldBounds() const {
  Bounds b{glm::dvec3(std::numeric_limits<double>::infinity()),
           glm::dvec3(-std::numeric_limits<double>::infinity())};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec4 p(corner & 1 ? dims_[0] - 0.5 : -0.5, corner & 2 ? dims_[1] - 0.5 : -0.5,
                       corner & 4 ? dims_[2] - 0.5 : -0.5, 1.0);
    const glm::dvec3 w(voxelToWorld * p);
    b.min = glm::min(b.min, w);
    b.max = glm::max(b.max, w);
  }
  return b;
}

void Volume::setGeometry(glm::dvec3 spacing, glm::dvec3 origin, const glm::dmat3& direction) {
  for (int a = 0; a < 3; ++a)
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
      throw Error("voxel spacing must be positive and finite, got " + std::to_string(spacing[a]) +
                  " along axis " + std::to_string(a));
  voxelToWorld = glm::dmat4(1.0);
  for (int a = 0; a < 3; ++a) voxelToWorld[a] = glm::dvec4(direction[a] * spacing[a], 0.0);
  voxelToWorld[3] = glm::dvec4(origin, 1.0);
}

namespace {

// The finite range and the non-finite count of `count` stored values from element `first`,
// every `stride` elements.
struct StoredScan {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  std::size_t nonFinite = 0;
};

template <class T>
StoredScan scanStored(const T* p, std::size_t first, std::size_t stride, std::size_t count) {
  StoredScan r;
  for (std::size_t i = 0; i < count; ++i) {
    const double v = double(p[first + i * stride]);
    if (!std::isfinite(v)) {
      ++r.nonFinite;
      continue;
    }
    r.lo = std::min(r.lo, v);
    r.hi = std::max(r.hi, v);
  }
  return r;
}

StoredScan scanVolume(const Volume& v, std::size_t first, std::size_t stride, std::size_t count) {
  switch (v.type()) {
    case VoxelType::U8: return scanStored(v.as<std::uint8_t>(), first, stride, count);
    case VoxelType::I16: return scanStored(v.as<std::int16_t>(), first, stride, count);
    case VoxelType::U16: return scanStored(v.as<std::uint16_t>(), first, stride, count);
    case VoxelType::F32: return scanStored(v.as<float>(), first, stride, count);
  }
  return {};
}

}  // namespace

void Volume::computeStatistics() const {
  const StoredScan r = scanVolume(*this, 0, 1, voxelCount() * std::size_t(components_));
  // All voxels non-finite (or none): an empty range at 0.
  stored_ = r.lo > r.hi ? ValueRange{0.0, 0.0} : ValueRange{r.lo, r.hi};
  nonFinite_ = r.nonFinite;
  statsValid_ = true;
}

std::string Volume::channelName(int c) const {
  if (c >= 0 && std::size_t(c) < channels.size() && !channels[std::size_t(c)].name.empty())
    return channels[std::size_t(c)].name;
  return "channel " + std::to_string(c);
}


ValueRange Volume::storedChannelRange(int c) const {
  if (c < 0 || c >= components_)
    throw Error("channel " + std::to_string(c) + " does not exist: the volume has " +
                std::to_string(components_));
  const StoredScan r = scanVolume(*this, std::size_t(c), std::size_t(components_), voxelCount());
  return r.lo > r.hi ? ValueRange{0.0, 0.0} : ValueRange{r.lo, r.hi};
}

ValueRange Volume::channelRange(int c) const {
  const ValueRange s = storedChannelRange(c);
  const double a = s.min * slopeOf(c) + interceptOf(c), b = s.max * slopeOf(c) + interceptOf(c);
  return {std::min(a, b), std::max(a, b)};
}


ValueRange Volume::storedRange() const {
  if (!statsValid_) computeStatistics();
  return stored_;
}

ValueRange Volume::valueRange() const {
  const ValueRange s = storedRange();
  const double a = s.min * rescaleSlope + rescaleIntercept;
  const double b = s.max * rescaleSlope + rescaleIntercept;
  return {std::min(a, b), std::max(a, b)};
}

std::size_t Volume::nonFiniteCount() const {
  if (!statsValid_) computeStatistics();
  return nonFinite_;
}

glm::dmat4 rasToLps() {
  glm::dmat4 m(1.0);
  m[0][0] = -1.0;
  m[1][1] = -1.0;
  return m;
}

}  // namespace easel
