#include "data/phantom/vessel_phantom.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "data/phantom/random.h"
#include "data/phantom/segment_distance.h"

namespace easel {

namespace {
constexpr std::uint64_t kTreeStream = 0x74726565ull;  // "tree"
constexpr double kRootRadius = 0.045;                 // unit-cube units
constexpr double kMinRadius = 0.006;
constexpr double kDegree = M_PI / 180.0;

// Farthest distance along `dir` from `start` that keeps a capsule of radius r inside the unit
// cube centred at the origin.
double roomAlong(glm::dvec3 start, glm::dvec3 dir, double r) {
  const double lim = 0.5 - r;
  double t = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (dir[a] > 0.0) t = std::min(t, (lim - start[a]) / dir[a]);
    if (dir[a] < 0.0) t = std::min(t, (-lim - start[a]) / dir[a]);
  }
  return std::max(t, 0.0);
}

// Any unit vector perpendicular to d.
glm::dvec3 perpendicular(glm::dvec3 d) {
  const glm::dvec3 helper = std::abs(d.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(d, helper));
}

class TreeBuilder {
 public:
  explicit TreeBuilder(std::uint64_t seed) : rng_(seed, kTreeStream) {}

  std::vector<VesselSegment> build() {
    // One draw per statement: the order of draws inside one call's arguments is unspecified
    // (GCC drew y before x, clang x before y, so the two compilers grew different trees; the
    // sanitizer build, made with clang, found it). y first keeps the tree GCC always grew.
    const double startY = rng_.uniform(-0.1, 0.1);
    const double startX = rng_.uniform(-0.1, 0.1);
    const glm::dvec3 start(startX, startY, -0.45);
    const double dirY = rng_.uniform(-0.15, 0.15);
    const double dirX = rng_.uniform(-0.15, 0.15);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(dirX, dirY, 1.0));
    grow(start, dir, kRootRadius, rng_.uniform(0.25, 0.32), -1, 0);
    return std::move(segments_);
  }

 private:
  void grow(glm::dvec3 start, glm::dvec3 dir, double r, double length, int parent, int depth) {
    length = std::min(length, roomAlong(start, dir, r));
    if (length < 2.0 * r) return;
    const glm::dvec3 end = start + dir * length;
    const int self = int(segments_.size());
    segments_.push_back({start, end, r, 0.0, 0.0, parent, depth});
    if (depth + 1 >= VesselPhantom::kMaxDepth) return;

    // Draw everything for both children before recursing, so each bifurcation consumes the
    // same draws whatever its subtrees do.
    const double q = rng_.uniform(0.6, 1.0);
    const double r1 = r / std::cbrt(1.0 + q * q * q), r2 = q * r1;
    const double phi = rng_.uniform(0.0, 2.0 * M_PI);
    const double theta1 = rng_.uniform(20.0, 40.0) * kDegree;
    const double theta2 = rng_.uniform(25.0, 50.0) * kDegree;
    const double len1 = r1 * rng_.uniform(6.0, 10.0), len2 = r2 * rng_.uniform(6.0, 10.0);

    const glm::dvec3 e1 = perpendicular(dir), e2 = glm::cross(dir, e1);
    const glm::dvec3 n = std::cos(phi) * e1 + std::sin(phi) * e2;
    const glm::dvec3 d1 = glm::normalize(std::cos(theta1) * dir + std::sin(theta1) * n);
    const glm::dvec3 d2 = glm::normalize(std::cos(theta2) * dir - std::sin(theta2) * n);
    if (r1 >= kMinRadius) grow(end, d1, r1, len1, self, depth + 1);
    if (r2 >= kMinRadius) grow(end, d2, r2, len2, self, depth + 1);
  }

  PhantomRandom rng_;
  std::vector<VesselSegment> segments_;
};
}  // namespace

VesselPhantom::VesselPhantom(const PhantomOptions& options) : PhantomTruth(options) {
  segments_ = TreeBuilder(options.seed).build();

  const glm::dvec3 h = halfExtent();
  const double scale = 2.0 * std::min({h.x, h.y, h.z});
  std::vector<double> pathStart(segments_.size()), pathEnd(segments_.size());
  double farthest = 0.0;
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    VesselSegment& seg = segments_[s];
    pathStart[s] = seg.parent < 0 ? 0.0 : pathEnd[std::size_t(seg.parent)];
    pathEnd[s] = pathStart[s] + glm::length(seg.end - seg.start);
    farthest = std::max(farthest, pathEnd[s]);
    seg.start *= scale;
    seg.end *= scale;
    seg.radius *= scale;
  }
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    segments_[s].huStart = kRootHU - (kRootHU - kLeafHU) * pathStart[s] / farthest;
    segments_[s].huEnd = kRootHU - (kRootHU - kLeafHU) * pathEnd[s] / farthest;
  }
}

int VesselPhantom::segmentAt(glm::dvec3 p) const {
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    const VesselSegment& seg = segments_[s];
    if (segmentDistanceSquared(p, seg.start, seg.end) <= seg.radius * seg.radius) return int(s);
  }
  return -1;
}

double VesselPhantom::segmentHU(int s, glm::dvec3 p) const {
  const VesselSegment& seg = segments_[std::size_t(s)];
  const double t = segmentParameter(p, seg.start, seg.end);
  return seg.huStart + (seg.huEnd - seg.huStart) * t;
}

Material VesselPhantom::material(glm::dvec3 p) const {
  return segmentAt(p) < 0 ? Material::SoftTissue : Material::Vessel;
}

double VesselPhantom::hu(glm::dvec3 p) const {
  const int s = segmentAt(p);
  return s < 0 ? kSoftTissueHU : segmentHU(s, p);
}

std::vector<int> VesselPhantom::segmentGrid() const {
  const auto& d = options().dims;
  const glm::dvec3 sp = options().spacing;
  std::vector<int> grid(voxelCount(), -1);
  const glm::dvec3 origin = voxelCentre(0, 0, 0);
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    const VesselSegment& seg = segments_[s];
    const glm::dvec3 lo = glm::min(seg.start, seg.end) - seg.radius;
    const glm::dvec3 hi = glm::max(seg.start, seg.end) + seg.radius;
    int first[3], last[3];
    for (int a = 0; a < 3; ++a) {
      // One voxel of slack: the exact test below decides, the box only has to cover.
      first[a] = std::max(0, int(std::floor((lo[a] - origin[a]) / sp[a])) - 1);
      last[a] = std::min(d[a] - 1, int(std::ceil((hi[a] - origin[a]) / sp[a])) + 1);
    }
    const double r2 = seg.radius * seg.radius;
    for (int k = first[2]; k <= last[2]; ++k)
      for (int j = first[1]; j <= last[1]; ++j)
        for (int i = first[0]; i <= last[0]; ++i) {
          int& cell = grid[(std::size_t(k) * d[1] + j) * d[0] + i];
          // Segments run in index order, so the first to claim a voxel is the lowest index.
          if (cell < 0 && segmentDistanceSquared(voxelCentre(i, j, k), seg.start, seg.end) <= r2)
            cell = int(s);
        }
  }
  return grid;
}

std::vector<double> VesselPhantom::huAtVoxelCentres() const {
  const auto& d = options().dims;
  const std::vector<int> grid = segmentGrid();
  std::vector<double> out(grid.size());
  std::size_t n = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i, ++n)
        out[n] = grid[n] < 0 ? kSoftTissueHU : segmentHU(grid[n], voxelCentre(i, j, k));
  return out;
}

std::vector<Material> VesselPhantom::materialsAtVoxelCentres() const {
  const std::vector<int> grid = segmentGrid();
  std::vector<Material> out(grid.size());
  for (std::size_t n = 0; n < grid.size(); ++n)
    out[n] = grid[n] < 0 ? Material::SoftTissue : Material::Vessel;
  return out;
}

}  // namespace easel
