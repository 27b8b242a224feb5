#include "fusion/bsp/bsp_tree.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "data/error.h"
#include "fusion/bsp/polyhedron_split.h"

namespace easel::fusion {

namespace {

// The cut tolerance eps, relative to the scene's bounding diagonal L: a plane cuts a cell when
// cell vertices lie beyond eps on both sides, and a leaf is inside a box when all its vertices
// are within eps behind the box's six planes. Vertices carry rounding errors of a few 1e-16 L,
// and more (up to ~1e-9 L, i.e. 1e-16 / angle) along the line where two planes 1e-7 rad apart
// meet; that error lies along the planes, so distances to those planes stay at rounding level.
// eps sits well above rounding so that faces made coplanar by different matrices never cut one
// another into slivers of noise. A cut thinner than eps is missed, which gives a sliver of the
// wrong mask of volume at most eps times the face area, ~1e-11 of the scene's volume per missed
// cut: far below the 1e-9 relative agreement with the exact union volume that the tests ask
// for (the invariant tests also passed with 1e-13 and with 1e-9: two decades either way).
constexpr double kRelativeEpsilon = 1e-11;
// Leaves below eps^2 L in volume are numerical dust and get no region.
constexpr double kDustVolumeFactor = 1.0;

std::string boxName(std::size_t i) { return "BSP box " + std::to_string(i) + ": "; }

void validate(std::span<const OrientedBox> boxes) {
  if (boxes.size() > std::size_t(kMaxBoxes)) {
    throw Error("BSP: " + std::to_string(boxes.size()) + " boxes given, at most " +
                std::to_string(kMaxBoxes) + " are supported (box " + std::to_string(kMaxBoxes) +
                " is the first one too many)");
  }
  const char* axis = "xyz";
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const OrientedBox& b = boxes[i];
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        if (!std::isfinite(b.indexToWorld[c][r])) {
          throw Error(boxName(i) + "indexToWorld has a non-finite entry (column " +
                      std::to_string(c) + ", row " + std::to_string(r) + ")");
        }
      }
    }
    if (b.indexToWorld[0][3] != 0.0 || b.indexToWorld[1][3] != 0.0 ||
        b.indexToWorld[2][3] != 0.0 || b.indexToWorld[3][3] != 1.0) {
      throw Error(boxName(i) + "indexToWorld is not affine (its last row must be 0 0 0 1)");
    }
    // Scale-free singularity test: the determinant over the product of the column lengths is
    // the sine-like volume of the parallelepiped the columns span, 1 for orthogonal axes.
    const glm::dmat3 lin(b.indexToWorld);
    const double norms = glm::length(lin[0]) * glm::length(lin[1]) * glm::length(lin[2]);
    if (!(norms > 0.0) || !(std::abs(glm::determinant(lin)) > 1e-12 * norms)) {
      throw Error(boxName(i) + "indexToWorld is singular (its axes are degenerate)");
    }
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(b.lo[a]) || !std::isfinite(b.hi[a])) {
        throw Error(boxName(i) + "lo/hi are not finite on axis " + axis[a]);
      }
      if (!(b.lo[a] < b.hi[a])) {
        throw Error(boxName(i) + "lo >= hi on axis " + axis[a] + " (lo " +
                    std::to_string(b.lo[a]) + ", hi " + std::to_string(b.hi[a]) + ")");
      }
    }
  }
}

// A box's six planes as three slabs: plane 2a has normal -normal[a], plane 2a+1 has normal[a]
// (OrientedBox::planes() negates one normal for the other, exactly), so one dot product per
// vertex and axis gives the distances to both planes of the slab.
struct BoxSlabs {
  std::array<glm::dvec3, 3> normal;
  std::array<double, 3> loOffset, hiOffset;
};

BoxSlabs slabsOf(const std::array<Plane, 6>& planes) {
  BoxSlabs s;
  for (int a = 0; a < 3; ++a) {
    s.normal[a] = planes[2 * a + 1].normal;
    s.loOffset[a] = planes[2 * a].offset;
    s.hiOffset[a] = planes[2 * a + 1].offset;
  }
  return s;
}

// Where a cell stands against one box: entirely outside (behind one of its face planes),
// entirely inside (within all six), or straddling, with the planes that cut it.
struct BoxRelation {
  enum Kind { Outside, Inside, Straddles } kind = Inside;
  int cuts = 0;           // how many of the box's planes cut the cell
  int bestFace = -1;      // of those, the one splitting the cell most evenly
  double balance = 0.0;   // min(max distance, -min distance) of bestFace
};

// All six planes are measured before any is judged, and judged by selects rather than
// branches: whether a plane cuts is as good as random, and a misprediction costs more than the
// distances of a small cell to a slab. The result is the one a plane-by-plane scan gives.
BoxRelation relate(const ConvexPolyhedron& cell, const BoxSlabs& box, double eps) {
  const std::vector<glm::dvec3>& v = cell.vertices;
  std::array<double, 6> lo, hi;
  for (int a = 0; a < 3; ++a) {
    // Two vertices at a time, into separate extremes: the min/max chains, not the dot
    // products, would otherwise bound the loop.
    const glm::dvec3 normal = box.normal[a];
    double min0 = std::numeric_limits<double>::infinity(), max0 = -min0, min1 = min0, max1 = max0;
    std::size_t i = 0;
    for (; i + 1 < v.size(); i += 2) {
      const double t0 = glm::dot(normal, v[i]), t1 = glm::dot(normal, v[i + 1]);
      min0 = std::min(min0, t0);
      max0 = std::max(max0, t0);
      min1 = std::min(min1, t1);
      max1 = std::max(max1, t1);
    }
    if (i < v.size()) {
      const double t = glm::dot(normal, v[i]);
      min0 = std::min(min0, t);
      max0 = std::max(max0, t);
    }
    const double tMin = std::min(min0, min1), tMax = std::max(max0, max1);
    // Rounding is monotonic and negation exact, so these are bit for bit the extremes of the
    // per-vertex distances dot(-normal, v) - loOffset and dot(normal, v) - hiOffset.
    lo[2 * a] = -tMax - box.loOffset[a];
    hi[2 * a] = -tMin - box.loOffset[a];
    lo[2 * a + 1] = tMin - box.hiOffset[a];
    hi[2 * a + 1] = tMax - box.hiOffset[a];
  }
  bool outside = false;
  BoxRelation r;
  for (int f = 0; f < 6; ++f) {
    outside |= lo[f] >= -eps;
    const bool cuts = hi[f] > eps;
    r.cuts += cuts;
    const double balance = std::min(hi[f], -lo[f]);
    const bool better = cuts & (balance > r.balance);
    r.balance = better ? balance : r.balance;
    r.bestFace = better ? f : r.bestFace;
  }
  if (outside) return {BoxRelation::Outside, 0, -1, 0.0};
  r.kind = r.cuts > 0 ? BoxRelation::Straddles : BoxRelation::Inside;
  return r;
}

// A cell still to be resolved; its geometry lives in the build's pool of cells.
struct Work {
  int cell = -1;          // index into the pool
  VolumeMask active = 0;  // boxes whose relation to the cell is still open
  VolumeMask inside = 0;  // boxes known to contain the cell
  int parent = -1;
  bool frontChild = false;
  int depth = 0;
};

// Cells whose storage is recycled: a depth-first build holds only about two cells per level at
// once, and the pool is kept per thread, so that after the first build no cell allocates.
class CellPool {
 public:
  // Every cell free again, its storage kept (at the start of a build).
  void reset() {
    free_.resize(cells_.size());
    for (std::size_t i = 0; i < free_.size(); ++i) free_[i] = int(i);
  }
  int acquire() {
    if (!free_.empty()) {
      const int i = free_.back();
      free_.pop_back();
      return i;
    }
    cells_.emplace_back();
    return int(cells_.size()) - 1;
  }
  void release(int i) { free_.push_back(i); }
  ConvexPolyhedron& operator[](int i) { return cells_[std::size_t(i)]; }

 private:
  std::vector<ConvexPolyhedron> cells_;
  std::vector<int> free_;
};

}  // namespace

VolumeMask boxesContaining(std::span<const OrientedBox> boxes, const glm::dvec3& p) {
  VolumeMask m = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (boxes[i].contains(p)) m |= VolumeMask(1) << i;
  }
  return m;
}

// Only boxes whose relation to a cell is open are looked at: once a cell lies behind one of a
// box's planes (outside it) or within all six (inside), the box is settled for the whole
// subtree, and the planes of a box a cell is outside of never cut it.
//
// Split heuristic: among the boxes that straddle the cell, the one with the fewest cutting
// planes, cut by its most even cutting plane. A box cut by one plane is resolved on both sides
// by that single cut (one child is inside it, the other outside), so resolving nearly settled
// boxes first keeps the planes of barely-involved boxes from slicing through the big overlaps;
// the even cut keeps the tree shallow. Ties go to the lower box index (deterministic).
BspTree BspTree::build(std::span<const OrientedBox> boxes) {
  validate(boxes);
  BspTree tree;
  if (boxes.empty()) return tree;

  std::vector<std::array<Plane, 6>> planes;
  std::vector<BoxSlabs> slabs;
  glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-lo};
  for (const OrientedBox& b : boxes) {
    planes.push_back(b.planes());
    slabs.push_back(slabsOf(planes.back()));
    for (const glm::dvec3& c : b.corners()) {
      lo = glm::min(lo, c);
      hi = glm::max(hi, c);
    }
  }
  const double diag = glm::length(hi - lo);
  // Splitting snaps vertices to the plane only at rounding level, not at eps: a sliver cell that
  // lost a transverse face to eps-snapping would be bounded by nearly parallel planes alone, its
  // planes a slab far larger than its vertices. (Cutting only where vertices lie beyond eps on
  // both sides still keeps both halves thicker than eps.)
  const double magnitude = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x),
                                     std::abs(hi.y), std::abs(hi.z)});
  const double snap = 64.0 * std::numeric_limits<double>::epsilon() * (diag + magnitude);
  // A scene far from the origin (coordinates >> its size) rounds coarser than its size says:
  // eps stays at least 16 times the snap, i.e. ~1000 ulps of the largest coordinate.
  const double eps = std::max(kRelativeEpsilon * diag, 16.0 * snap);
  const double dust = kDustVolumeFactor * eps * eps * diag;
  tree.stats_.epsilon = eps;
  tree.bounds_lo_ = lo;
  tree.bounds_hi_ = hi;

  OrientedBox root;
  root.indexToWorld = glm::dmat4(1.0);
  root.lo = lo;
  root.hi = hi;

  // Overlapping scenes grow roughly with the square of the box count (about 30 n^2 nodes for 16
  // random overlapping boxes, 12 n^2 for a clinical arrangement).
  tree.nodes_.reserve(32 * boxes.size() * boxes.size());
  thread_local CellPool pool;
  pool.reset();
  const int rootCell = pool.acquire();
  pool[rootCell] = ConvexPolyhedron::fromBox(root);
  std::vector<Work> stack;
  stack.push_back({rootCell, VolumeMask((std::uint64_t(1) << boxes.size()) - 1), 0, -1, false, 0});
  auto link = [&](const Work& w, int node) {
    if (w.parent < 0) return;
    (w.frontChild ? tree.nodes_[w.parent].front : tree.nodes_[w.parent].back) = node;
  };
  while (!stack.empty()) {
    Work w = stack.back();
    stack.pop_back();
    const ConvexPolyhedron& cell = pool[w.cell];  // until the pool grows below
    int bestBox = -1;
    BoxRelation best;
    for (VolumeMask m = w.active; m != 0; m &= m - 1) {
      const int b = std::countr_zero(m);
      const BoxRelation r = relate(cell, slabs[b], eps);
      const VolumeMask bit = VolumeMask(1) << b;
      if (r.kind != BoxRelation::Straddles) {
        w.active &= ~bit;
        if (r.kind == BoxRelation::Inside) w.inside |= bit;
      } else if (bestBox < 0 || r.cuts < best.cuts ||
                 (r.cuts == best.cuts && r.balance > best.balance)) {
        bestBox = b;
        best = r;
      }
    }
    // Each plane cuts at most once on a path (its halves' new vertices lie on it to rounding),
    // so a path longer than all planes means broken arithmetic (say, coordinates near overflow):
    // settle the open boxes by the cell's centroid rather than loop.
    if (bestBox >= 0 && w.depth > 6 * int(boxes.size())) {
      const glm::dvec3 c = cell.centroid();
      for (VolumeMask m = w.active; m != 0; m &= m - 1) {
        const int b = std::countr_zero(m);
        if (boxes[b].contains(c)) w.inside |= VolumeMask(1) << b;
      }
      bestBox = -1;
    }
    if (bestBox < 0) {
      // A leaf; empty ones and dust get no node (the parent's child stays -1). A region gets a
      // copy of its cell, sized to fit, and the pooled storage goes on to the next cells.
      if (w.inside != 0 && cell.faces.size() >= 4 && cell.volume() > dust) {
        const int node = int(tree.nodes_.size());
        tree.nodes_.push_back(Node{});
        tree.nodes_.back().region = int(tree.regions_.size());
        tree.regions_.push_back(Region{cell, w.inside});
        link(w, node);
      }
      pool.release(w.cell);
      continue;
    }
    const Plane& cut = planes[bestBox][best.bestFace];
    int back = pool.acquire(), front = pool.acquire();
    switch (splitInto(pool[w.cell], cut, snap, pool[back], pool[front])) {
      case SplitSides::Both:
        pool.release(w.cell);
        break;
      // The cut plane has vertices beyond eps > snap on both sides, so these do not happen; as
      // in split(), the cell would go on whole.
      case SplitSides::Back:
        pool.release(front);
        pool.release(back);
        back = w.cell;
        front = -1;
        break;
      case SplitSides::Front:
        pool.release(front);
        pool.release(back);
        front = w.cell;
        back = -1;
        break;
    }
    const int node = int(tree.nodes_.size());
    tree.nodes_.push_back(Node{});
    tree.nodes_.back().plane = cut;
    link(w, node);
    // Back first onto the stack so that the front half is built first: either order is fine.
    if (back >= 0) stack.push_back({back, w.active, w.inside, node, false, w.depth + 1});
    if (front >= 0) stack.push_back({front, w.active, w.inside, node, true, w.depth + 1});
  }
  tree.prune();
  return tree;
}

// Interior nodes whose subtrees hold no region (every leaf below was empty or dust) are removed,
// and the pool renumbered; children always follow their parent in the pool, so one backward
// pass finds the empty subtrees and one forward pass renumbers.
void BspTree::prune() {
  const int n = int(nodes_.size());
  std::vector<char> keep(n, 0);
  for (int i = n - 1; i >= 0; --i) {
    Node& nd = nodes_[i];
    if (nd.front >= 0 && !keep[nd.front]) nd.front = -1;
    if (nd.back >= 0 && !keep[nd.back]) nd.back = -1;
    keep[i] = nd.region >= 0 || nd.front >= 0 || nd.back >= 0;
  }
  std::vector<int> index(n, -1);
  std::vector<Node> kept;
  kept.reserve(n);
  for (int i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    index[i] = int(kept.size());
    kept.push_back(nodes_[i]);
  }
  for (Node& nd : kept) {
    if (nd.front >= 0) nd.front = index[nd.front];
    if (nd.back >= 0) nd.back = index[nd.back];
  }
  nodes_ = std::move(kept);

  stats_.nodes = int(nodes_.size());
  stats_.regions = int(regions_.size());
  // Depth in edges (a single-leaf tree has depth 0), children after parents again.
  std::vector<int> depth(nodes_.size(), 0);
  stats_.depth = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    stats_.depth = std::max(stats_.depth, depth[i]);
    for (int c : {nodes_[i].front, nodes_[i].back}) {
      if (c >= 0) depth[c] = depth[i] + 1;
    }
  }
}

std::vector<int> BspTree::order(const std::function<bool(const Plane&)>& frontFirst) const {
  std::vector<int> order;
  order.reserve(regions_.size());
  if (nodes_.empty()) return order;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& nd = nodes_[stack.back()];
    stack.pop_back();
    if (nd.region >= 0) {
      order.push_back(nd.region);
      continue;
    }
    const bool front = frontFirst(nd.plane);
    const int nearChild = front ? nd.front : nd.back;
    const int farChild = front ? nd.back : nd.front;
    if (farChild >= 0) stack.push_back(farChild);
    if (nearChild >= 0) stack.push_back(nearChild);
  }
  return order;
}

std::vector<int> BspTree::frontToBack(const glm::dvec3& eye) const {
  // The eye's own side first: no ray from the eye can reach the far side and then come back.
  return order([&](const Plane& p) { return p.signedDistance(eye) > 0.0; });
}

std::vector<int> BspTree::frontToBackOrthographic(const glm::dvec3& viewDir) const {
  // Rays along viewDir with dot(normal, viewDir) > 0 cross from the back (negative) side to the
  // front; rays parallel to the plane never cross it, so either order is right for them.
  return order([&](const Plane& p) { return !(glm::dot(p.normal, viewDir) > 0.0); });
}

VolumeMask BspTree::containing(const glm::dvec3& p) const {
  if (nodes_.empty()) return 0;
  // The leaves tile the root cell only: outside it there is nothing (a one-leaf tree would
  // otherwise claim all of space).
  for (int a = 0; a < 3; ++a) {
    if (!(p[a] >= bounds_lo_[a] && p[a] <= bounds_hi_[a])) return 0;
  }
  int i = 0;
  while (true) {
    const Node& nd = nodes_[i];
    if (nd.region >= 0) return regions_[nd.region].mask;
    i = nd.plane.signedDistance(p) > 0.0 ? nd.front : nd.back;
    if (i < 0) return 0;
  }
}

}  // namespace easel::fusion
