#include "data/volume_histograms.h"

#include <algorithm>
#include <string>

#include "data/error.h"
#include "data/histogram_scan.h"

namespace easel {

using namespace histogram_scan;

namespace {

std::string boxText(const VoxelBox& b) {
  std::string s;
  for (int a = 0; a < 3; ++a)
    s += (a ? " x [" : "[") + std::to_string(b.min[a]) + ", " + std::to_string(b.max[a]) + ")";
  return s;
}

ValueRange physical(double a, double b, double slope, double intercept) {
  const double x = a * slope + intercept, y = b * slope + intercept;
  return {std::min(x, y), std::max(x, y)};
}

}  // namespace

std::size_t VoxelBox::voxelCount() const {
  std::size_t n = 1;
  for (int a = 0; a < 3; ++a) n *= std::size_t(std::max(0, max[a] - min[a]));
  return n;
}

void checkVoxelBox(const VoxelBox& box, const std::array<int, 3>& dims) {
  for (int a = 0; a < 3; ++a) {
    const std::string axis(1, "xyz"[a]);
    const std::string dimsText = std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                                 " x " + std::to_string(dims[2]);
    if (box.min[a] < 0 || box.max[a] > dims[a])
      throw Error("voxel box " + boxText(box) + " leaves the volume along " + axis +
                  ": indices must lie in [0, " + std::to_string(dims[a]) + ") (dimensions " +
                  dimsText + ")");
    if (box.min[a] >= box.max[a])
      throw Error("voxel box " + boxText(box) + " is empty along " + axis + " (" + axis +
                  "0 must be below " + axis + "1; the box is half-open)");
  }
}

VolumeHistograms::VolumeHistograms(const Volume& v, const HistogramOptions& options)
    : options_(options),
      dims_(v.dims()),
      slope_(v.rescaleSlope),
      intercept_(v.rescaleIntercept),
      revision_(v.revision()) {
  if (options.brickSize < 0 || options.brickSize > kMaxBrickSize)
    throw Error("local histogram brick size must be 0 (none) or 1.." +
                std::to_string(kMaxBrickSize) + " voxels, got " +
                std::to_string(options.brickSize));
  // Refuses a bad bin count or rescale before the first pass over the voxels, not after it.
  (void)chooseHistogramBins({0.0, 0.0}, v.type(), slope_, intercept_, options.bins);
  const int b = scanBrick(v, options.brickSize);
  for (int a = 0; a < 3; ++a) grid_[a] = (dims_[a] + b - 1) / b;
  const std::size_t scanBricks = std::size_t(grid_[0]) * grid_[1] * grid_[2];

  std::vector<BrickRange> ranges(scanBricks);
  dispatch(v.type(), [&](auto t) { scanRanges<decltype(t)>(v, options.brickSize, ranges); });
  BrickRange all;
  for (const BrickRange& r : ranges) {
    all.min = std::min(all.min, r.min);
    all.max = std::max(all.max, r.max);
    all.finite += r.finite;
    all.nonFinite += r.nonFinite;
  }
  const ValueRange stored = all.finite ? ValueRange{all.min, all.max} : ValueRange{0.0, 0.0};
  global_.bins = chooseHistogramBins(stored, v.type(), slope_, intercept_, options.bins);
  global_.nonFinite = all.nonFinite;
  const auto bins = std::size_t(global_.bins.count);
  global_.counts.assign(bins, 0);

  if (options.brickSize == 0) {
    grid_ = {0, 0, 0};
    dispatch(v.type(), [&](auto t) {
      countBins<decltype(t)>(v, 0, global_.bins, stored, global_.counts.data(), 0);
    });
    return;
  }
  const double bytes = double(scanBricks) * double(bins) * sizeof(std::uint32_t);
  if (bytes > double(kMaxLocalHistogramBytes))
    throw LimitError("local histograms of " + std::to_string(scanBricks) + " bricks of " +
                     std::to_string(b) + "^3 voxels with " + std::to_string(bins) +
                     " bins need " + std::to_string(int(bytes / (1 << 20))) +
                     " MiB, above the " + std::to_string(kMaxLocalHistogramBytes >> 20) +
                     " MiB limit: use fewer bins or larger bricks");
  bricks_.resize(scanBricks);
  for (std::size_t i = 0; i < scanBricks; ++i) {
    const int bx = int(i % grid_[0]), by = int(i / grid_[0] % grid_[1]),
              bz = int(i / (std::size_t(grid_[0]) * grid_[1]));
    BrickSummary& s = bricks_[i];
    s.box.min = {bx * b, by * b, bz * b};
    for (int a = 0; a < 3; ++a) s.box.max[a] = std::min(s.box.min[a] + b, dims_[a]);
    const BrickRange& r = ranges[i];
    s.finite = std::uint32_t(r.finite);
    s.nonFinite = std::uint32_t(r.nonFinite);
    s.range = r.finite ? physical(r.min, r.max, slope_, intercept_) : ValueRange{};
  }
  brickCounts_.assign(scanBricks * bins, 0);
  dispatch(v.type(), [&](auto t) {
    countBins<decltype(t)>(v, options.brickSize, global_.bins, stored, brickCounts_.data(), bins);
  });
  for (std::size_t i = 0; i < scanBricks; ++i) {
    const std::uint32_t* c = brickCounts_.data() + i * bins;
    for (std::size_t k = 0; k < bins; ++k) global_.counts[k] += c[k];
  }
}

std::span<const std::uint32_t> VolumeHistograms::brickCounts(std::size_t brick) const {
  const auto bins = std::size_t(global_.bins.count);
  return {brickCounts_.data() + brick * bins, bins};
}

Histogram VolumeHistograms::brickHistogram(std::size_t brick) const {
  Histogram h{global_.bins, {}, bricks_.at(brick).nonFinite};
  const auto c = brickCounts(brick);
  h.counts.assign(c.begin(), c.end());
  return h;
}

void VolumeHistograms::checkSameVolume(const Volume& v) const {
  if (v.dims() != dims_ || v.rescaleSlope != slope_ || v.rescaleIntercept != intercept_ ||
      v.revision() != revision_)
    throw Error("histograms were computed for another volume, or before its voxels or rescale "
                "changed: request them again from Volume::histograms()");
}

void VolumeHistograms::addVoxels(const Volume& v, const VoxelBox& box, Histogram& h) const {
  dispatch(v.type(), [&](auto t) { countBox<decltype(t)>(v, box, h); });
}

Histogram VolumeHistograms::region(const Volume& v, const VoxelBox& box) const {
  checkSameVolume(v);
  checkVoxelBox(box, dims_);
  Histogram h{global_.bins, std::vector<std::uint64_t>(std::size_t(global_.bins.count), 0), 0};
  if (bricks_.empty()) {
    addVoxels(v, box, h);
    return h;
  }
  const int b = options_.brickSize;
  std::array<int, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    lo[a] = box.min[a] / b;
    hi[a] = (box.max[a] - 1) / b;
  }
  for (int bz = lo[2]; bz <= hi[2]; ++bz)
    for (int by = lo[1]; by <= hi[1]; ++by)
      for (int bx = lo[0]; bx <= hi[0]; ++bx) {
        const std::size_t i = (std::size_t(bz) * grid_[1] + by) * grid_[0] + bx;
        const BrickSummary& s = bricks_[i];
        VoxelBox part;
        for (int a = 0; a < 3; ++a) {
          part.min[a] = std::max(s.box.min[a], box.min[a]);
          part.max[a] = std::min(s.box.max[a], box.max[a]);
        }
        if (part != s.box) {
          addVoxels(v, part, h);
          continue;
        }
        const auto c = brickCounts(i);
        for (std::size_t k = 0; k < c.size(); ++k) h.counts[k] += c[k];
        h.nonFinite += s.nonFinite;
      }
  return h;
}

Histogram regionHistogram(const Volume& v, const VoxelBox& box, const HistogramOptions& options) {
  return v.histograms(options)->region(v, box);
}

}  // namespace easel
