#pragma once
// A branching vessel tree with contrast in soft tissue, generated from the seed.
//
// The tree grows in a unit cube (then scaled to the box's smallest edge and centred, so one seed
// gives one shape at any dims or spacing): a root enters near the inferior face heading +z and
// bifurcates recursively with Murray's law (r^3 = r1^3 + r2^3), random asymmetry and branching
// angles, until the radius or depth limit; branches that would leave the box are shortened or
// dropped. Each segment is a capsule of constant radius. Contrast falls linearly with the path
// length from the root, from kRootHU to kLeafHU at the farthest leaf end.
//
// Ground truth: a point belongs to the lowest-index segment whose capsule contains it (parents
// precede their children), and its HU interpolates that segment's end values at the nearest
// centreline point; elsewhere it is soft tissue.
#include <vector>

#include "data/phantom/phantom.h"

namespace easel {

struct VesselSegment {
  glm::dvec3 start, end;  // centreline, mm
  double radius;          // mm
  double huStart, huEnd;  // contrast at the two ends
  int parent;             // index into segments(), -1 for the root
  int depth;              // 0 for the root
};

class VesselPhantom : public PhantomTruth {
 public:
  static constexpr double kSoftTissueHU = 40.0;
  static constexpr double kRootHU = 450.0;
  static constexpr double kLeafHU = 150.0;
  static constexpr int kMaxDepth = 7;

  explicit VesselPhantom(const PhantomOptions& options);

  std::string name() const override { return "vessels"; }
  Material material(glm::dvec3 p) const override;
  double hu(glm::dvec3 p) const override;

  const std::vector<VesselSegment>& segments() const { return segments_; }
  // Index of the segment that owns p (see above), or -1 outside every vessel.
  int segmentAt(glm::dvec3 p) const;

 protected:
  std::vector<double> huAtVoxelCentres() const override;
  std::vector<Material> materialsAtVoxelCentres() const override;

 private:
  double segmentHU(int s, glm::dvec3 p) const;
  // segmentAt() for every voxel centre, rasterising each capsule's bounding box only.
  std::vector<int> segmentGrid() const;

  std::vector<VesselSegment> segments_;
};

}  // namespace easel
