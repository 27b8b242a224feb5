#pragma once
// Binary space partition of a set of oriented boxes into convex regions, each homogeneously
// occupied by a known set of boxes (Lindholm et al., "Fused Multi-Volume DVR using Binary Space
// Partitioning", 2009). GL-free.
//
// Build: the root cell is the bounding box of all boxes; a cell is split by a face plane of a
// box only where that plane actually cuts it (cell vertices on both sides by more than epsilon,
// epsilon relative to the scene's size); a cell that no box boundary crosses is a leaf and
// carries the mask of the boxes containing it; leaves with an empty mask are dropped.
// Traversal: the leaves in front-to-back order from an eye point (perspective) or along a view
// direction (orthographic).
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "fusion/bsp/convex_polyhedron.h"
#include "fusion/bsp/oriented_box.h"

namespace easel::fusion {

struct Region {
  ConvexPolyhedron cell;  // convex, outward face planes
  VolumeMask mask = 0;    // never 0
};

struct BspStats {
  int nodes = 0;          // interior + leaf nodes kept in the tree
  int regions = 0;        // leaves with a non-empty mask
  int depth = 0;          // longest root-to-leaf path
  double epsilon = 0.0;   // the cut tolerance used, world units
};

class BspTree {
 public:
  BspTree() = default;
  // Throws easel::Error for more than kMaxBoxes boxes, a singular or non-finite matrix, or
  // lo >= hi on an axis (naming the box index). Zero boxes give an empty tree.
  static BspTree build(std::span<const OrientedBox> boxes);

  const std::vector<Region>& regions() const { return regions_; }
  const BspStats& stats() const { return stats_; }

  // Region indices, nearest first, for rays leaving `eye` (perspective).
  std::vector<int> frontToBack(const glm::dvec3& eye) const;
  // Region indices, nearest first, for parallel rays travelling along `viewDir`.
  std::vector<int> frontToBackOrthographic(const glm::dvec3& viewDir) const;
  // Mask of the boxes containing p according to the tree (0 outside every box).
  VolumeMask containing(const glm::dvec3& p) const;

 private:
  // The leaves in the order the traversal visits them, taking a node's front (positive) child
  // first where frontFirst(its plane) holds.
  std::vector<int> order(const std::function<bool(const Plane&)>& frontFirst) const;

  struct Node {
    Plane plane;        // interior nodes
    std::int32_t front = -1;  // child on the positive side (signedDistance > 0), -1: none
    std::int32_t back = -1;   // child on the negative side
    std::int32_t region = -1; // leaves: index into regions_; -1 for interior or dropped
  };
  std::vector<Node> nodes_;  // node 0 is the root; nodes are a pool, children by index
  std::vector<Region> regions_;
  BspStats stats_;
  glm::dvec3 bounds_lo_{0.0};  // the root cell (the boxes' bounding box): the leaves tile it
  glm::dvec3 bounds_hi_{0.0};

  // Removes subtrees without regions, renumbers the pool, fills stats_.
  void prune();
};

// Brute force: the mask of the boxes containing p, each box tested directly.
VolumeMask boxesContaining(std::span<const OrientedBox> boxes, const glm::dvec3& p);

}  // namespace easel::fusion
