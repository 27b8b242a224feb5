#pragma once
// A scalar (or multi-component) voxel grid placed in Easel's world frame.
//
// World frame: patient LPS in millimetres (x towards the patient's left, y posterior, z superior),
// the DICOM convention. Readers of RAS formats (NIfTI) convert on load, so every volume and mesh
// in a scene shares one frame and overlays without per-format special cases.
//
// Voxel (i,j,k) has its centre at voxelToWorld * (i,j,k,1); the volume's box spans
// [-0.5, dims-0.5] in index space. voxelToWorld is a general affine: direction cosines, spacing,
// and shear (gantry tilt) are all represented by it, never by resampling.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "data/histogram_cache.h"
#include "data/histogram_options.h"

namespace easel {

enum class VoxelType : std::uint8_t { U8, I16, U16, F32 };

const char* voxelTypeName(VoxelType t);
std::size_t voxelTypeSize(VoxelType t);

struct ValueRange {
  double min = 0.0;
  double max = 0.0;
};

struct Bounds {
  glm::dvec3 min{0.0};
  glm::dvec3 max{0.0};
  glm::dvec3 centre() const { return 0.5 * (min + max); }
  glm::dvec3 extent() const { return max - min; }
};

class Volume {
 public:
  Volume() = default;
  // Allocates zeroed voxels. Throws easel::Error on non-positive or absurd dimensions.
  Volume(std::array<int, 3> dims, VoxelType type, int components = 1);

  const std::array<int, 3>& dims() const { return dims_; }
  int components() const { return components_; }
  VoxelType type() const { return type_; }
  std::size_t voxelCount() const;
  std::size_t byteSize() const { return bytes_.size(); }
  const std::byte* data() const { return bytes_.data(); }
  std::byte* data() { return bytes_.data(); }

  template <class T>
  T* as() { return reinterpret_cast<T*>(bytes_.data()); }
  template <class T>
  const T* as() const { return reinterpret_cast<const T*>(bytes_.data()); }

  // Stored (raw) value, no rescale. Index order x fastest, channels interleaved per voxel.
  double stored(int i, int j, int k, int c = 0) const;
  void setStored(int i, int j, int k, double v, int c = 0);
  // Physical value (HU for CT): stored * slope + intercept of channel c.
  double value(int i, int j, int k, int c = 0) const {
    return stored(i, j, k, c) * slopeOf(c) + interceptOf(c);
  }
  // The physical value with indices clamped to the grid, as a CLAMP_TO_EDGE texture fetch reads
  // it: what every CPU kernel reads at and beyond the volume's faces.
  double valueClamped(int i, int j, int k, int c = 0) const {
    return value(std::clamp(i, 0, dims_[0] - 1), std::clamp(j, 0, dims_[1] - 1),
                 std::clamp(k, 0, dims_[2] - 1), c);
  }

  // Geometry.
  glm::dmat4 voxelToWorld{1.0};
  glm::dvec3 spacing() const;        // lengths of voxelToWorld's first three columns
  double minSpacing() const;
  Bounds worldBounds() const;        // axis-aligned bounds of the voxel box's 8 corners
  // Sets voxelToWorld from spacing, origin (centre of voxel 0) and direction cosines (columns).
  void setGeometry(glm::dvec3 spacing, glm::dvec3 origin, const glm::dmat3& direction);

  // HU (or other physical unit) rescale applied to stored values (of channel 0 when `channels`
  // is given).
  double rescaleSlope = 1.0;
  double rescaleIntercept = 0.0;

  // A multi-channel volume (a dual-energy pair, co-registered MR contrasts) names each channel
  // and gives it its own rescale, since its files or series each had their own. Empty: the
  // channels are unnamed and share rescaleSlope/Intercept. When given it has components()
  // entries, and channels[0] agrees with rescaleSlope/Intercept (code that reads only channel
  // 0 through them stays right); data/channels.h builds and checks such volumes.
  struct Channel {
    std::string name;  // "80 kV", "T1"; unique within the volume
    double slope = 1.0;
    double intercept = 0.0;
    bool operator==(const Channel&) const = default;
  };
  std::vector<Channel> channels;
  double slopeOf(int c) const {
    return channels.empty() ? rescaleSlope : channels[std::size_t(c)].slope;
  }
  double interceptOf(int c) const {
    return channels.empty() ? rescaleIntercept : channels[std::size_t(c)].intercept;
  }
  // channels[c].name, or "channel c" for unnamed channels.
  std::string channelName(int c) const;
  // Range of channel c's finite physical (stored) values; not cached: one pass over the voxels.
  // Error for a channel that does not exist.
  ValueRange channelRange(int c) const;
  ValueRange storedChannelRange(int c) const;

  // Range of finite stored values, and of physical values (after rescale). Computed on demand
  // and cached; call invalidateStatistics() after editing voxels. Of a multi-channel volume:
  // over every channel's stored values, through channel 0's rescale (channelRange gives each
  // channel's own).
  ValueRange storedRange() const;
  ValueRange valueRange() const;
  // Number of NaN/Inf voxels (F32 only). Renderers treat them as transparent.
  std::size_t nonFiniteCount() const;
  void invalidateStatistics() {
    statsValid_ = false;
    revision_ = nextRevision();
    histograms_.clear();
  }
  // Changes whenever the voxels are known to have changed (setStored, invalidateStatistics);
  // derived data computed at one revision is stale at another. Unique across volumes too: a
  // new volume allocated where an old one was (same address, same buffer) is still told apart.
  std::uint64_t revision() const { return revision_; }

  // Global and per-brick histograms of the physical values (data/volume_histograms.h), computed
  // on the first request for these options and shared until the voxels or the rescale change.
  // Thread-safe for concurrent requests.
  std::shared_ptr<const VolumeHistograms> histograms(const HistogramOptions& options = {}) const {
    return histograms_.get(*this, options);
  }

  // Provenance and non-fatal findings a user should see (e.g. values above BitsStored).
  std::string source;
  std::vector<std::string> warnings;
  // "LPS" (native) or the frame the file was converted from, e.g. "RAS (NIfTI sform)".
  std::string frameNote = "LPS";

 private:
  void computeStatistics() const;

  std::array<int, 3> dims_{0, 0, 0};
  int components_ = 1;
  VoxelType type_ = VoxelType::U8;
  std::vector<std::byte> bytes_;

  mutable bool statsValid_ = false;
  mutable ValueRange stored_{};
  mutable std::size_t nonFinite_ = 0;
  static std::uint64_t nextRevision();
  std::uint64_t revision_ = nextRevision();
  mutable HistogramCache histograms_;
};

// LPS <-> RAS: flip x and y.
glm::dmat4 rasToLps();

}  // namespace easel
