#include "fusion/bsp/polyhedron_split.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

namespace easel::fusion {

Plane flipped(const Plane& p) { return Plane{-p.normal, -p.offset}; }

namespace {

// The buffers of a split, per thread and only ever grown, so that once they fit the largest
// cell seen a split allocates nothing; sized up front from bounds, they are written through
// raw pointers. The loops below avoid data-dependent branches where they can (writing always,
// keeping by a count; selecting rather than searching): which side a vertex lies on is
// unpredictable, and mispredictions, not arithmetic, were most of a split's time.
template <class T>
T* atLeast(std::vector<T>& v, std::size_t n, const T& fill = T()) {
  if (v.size() < n) v.resize(n, fill);
  return v.data();
}

// An edge (a, b) as one key ordered as the pair (a, b) is; a and b are nonnegative.
std::uint64_t edgeKey(int a, int b) { return std::uint64_t(a) << 32 | std::uint32_t(b); }
int edgeFrom(std::uint64_t key) { return int(key >> 32); }
int edgeTo(std::uint64_t key) { return int(std::uint32_t(key)); }

struct HalfScratch {
  std::vector<int> loop;             // one face's half, input numbering
  std::vector<int> remap;            // input numbering -> the half's, -1 while unused
  std::vector<int> order;            // the half's vertices, by input number
  std::vector<int> indices, ends;    // the half's loops so far
  std::vector<Plane> planes;
  std::vector<std::uint64_t> edges;  // directed edges between on-plane points, input numbering
  std::vector<std::uint64_t> open;   // those of them whose reverse is not among them
};
struct Scratch {
  std::vector<double> dist;
  std::vector<signed char> side;  // -1 back, 0 on the plane, 1 front
  std::vector<glm::dvec3> verts;  // the input numbering: the cell's vertices, then the crossings
  // Edge p * n + q (p < q) -> its crossing, -1 (between splits too): n^2 entries, a few
  // thousand for the cells of a BSP, against a search per cut edge.
  std::vector<int> crossingOf;
  std::vector<int> crossed;       // the edges p * n + q with a crossing, in order
  HalfScratch back, front;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// One half under construction. Its loops come in the input numbering (the cell's n vertices,
// then the crossings) and are renumbered as they are added, by first use, so that the half
// holds only the vertices it uses. Edges between on-plane points are noted on the way: only
// they can bound the cap.
class Half {
 public:
  // For a cell of n vertices and `loopIndices` loop indices: each loop edge crosses at most
  // once, a face's half is at most twice its length (each point, then the crossing after it),
  // and a cap chain uses each noted edge at most once (plus its start point). One spare slot
  // takes the writes that are not kept.
  Half(HalfScratch& s, const signed char* side, std::size_t n, std::size_t faces,
       std::size_t loopIndices)
      : side_(side), n_(n) {
    loop_ = atLeast(s.loop, 2 * loopIndices + 1);
    remap_ = atLeast(s.remap, n + loopIndices);
    std::fill_n(remap_, n + loopIndices, -1);
    order_ = atLeast(s.order, n + loopIndices + 1);
    indices_ = atLeast(s.indices, 4 * loopIndices);
    ends_ = atLeast(s.ends, faces + 2 * loopIndices);
    planes_ = atLeast(s.planes, faces + 2 * loopIndices);
    edges_ = atLeast(s.edges, 2 * loopIndices + 1);
    open_ = atLeast(s.open, 2 * loopIndices + 1);
  }

  // The buffer for a face's half, to be passed to addFace.
  int* loop() const { return loop_; }

  // loop()[0, size) becomes a face in `plane`; `onPlanePoints` counts its on-plane points.
  void addFace(std::size_t size, int onPlanePoints, const Plane& plane) {
    if (onPlanePoints >= 2) {
      for (std::size_t k = 0, prev = size - 1; k < size; prev = k++) {
        edges_[nEdges_] = edgeKey(loop_[prev], loop_[k]);
        nEdges_ += onPlane(loop_[prev]) & onPlane(loop_[k]);
      }
    }
    add(size, plane);
  }

  // Closes the surface with the loops of its open edges (those whose reverse no face uses),
  // reversed and chained, each a face in `cap`. Normally one loop; a degenerate section
  // touching itself gives several. A chain that does not close (impossible for a closed input)
  // is dropped. Where the choice is not unique, the open edge of least key is taken, both to
  // start a loop and to go on from a point; sorted chaining would choose the same.
  void closeWithCaps(const Plane& cap) {
    constexpr std::uint64_t kUsed = ~std::uint64_t(0);  // above every key; leads to no point
    std::size_t nOpen = 0;
    for (std::size_t e = 0; e < nEdges_; ++e) {
      const std::uint64_t reverse = edgeKey(edgeTo(edges_[e]), edgeFrom(edges_[e]));
      bool paired = false;
      for (std::size_t r = 0; r < nEdges_; ++r) paired |= edges_[r] == reverse;
      open_[nOpen] = edges_[e];
      nOpen += !paired;
    }
    // An open edge (a, b) is the cap's edge b -> a.
    for (std::size_t unused = nOpen; unused > 0;) {
      std::size_t first = 0;
      std::uint64_t firstKey = kUsed;
      for (std::size_t e = 0; e < nOpen; ++e) {
        const bool better = open_[e] < firstKey;
        first = better ? e : first;
        firstKey = better ? open_[e] : firstKey;
      }
      --unused;
      const int start = edgeTo(open_[first]);
      int at = edgeFrom(open_[first]);
      open_[first] = kUsed;
      std::size_t size = 0;
      loop_[size++] = start;
      bool closed = false;
      while (true) {
        if (at == start) {
          closed = true;
          break;
        }
        loop_[size++] = at;
        std::size_t next = nOpen;
        std::uint64_t nextKey = kUsed;
        for (std::size_t e = 0; e < nOpen; ++e) {
          const bool better = edgeTo(open_[e]) == at && open_[e] < nextKey;
          next = better ? e : next;
          nextKey = better ? open_[e] : nextKey;
        }
        if (next == nOpen) break;
        at = edgeFrom(open_[next]);
        open_[next] = kUsed;
        --unused;
      }
      if (closed && size >= 3) add(size, cap);
    }
  }

  // Writes the half, its vertices taken from the input numbering's `verts`.
  void finish(const glm::dvec3* verts, ConvexPolyhedron& out) const {
    out.vertices.resize(nVertices_);
    for (std::size_t k = 0; k < nVertices_; ++k) out.vertices[k] = verts[order_[k]];
    out.faces.assign({indices_, nIndices_}, {ends_, nLoops_});
    out.planes.assign(planes_, planes_ + nLoops_);
  }

 private:
  int onPlane(int i) const { return std::size_t(i) >= n_ || side_[i] == 0; }

  void add(std::size_t size, const Plane& plane) {
    // Counts in locals: the stores through the buffers could alias the members.
    std::size_t nVertices = nVertices_, nIndices = nIndices_;
    for (std::size_t k = 0; k < size; ++k) {
      const int v = loop_[k];
      const bool fresh = remap_[v] < 0;
      order_[nVertices] = v;
      const int mine = fresh ? int(nVertices) : remap_[v];
      remap_[v] = mine;
      nVertices += fresh;
      indices_[nIndices++] = mine;
    }
    nVertices_ = nVertices;
    nIndices_ = nIndices;
    ends_[nLoops_] = int(nIndices);
    planes_[nLoops_++] = plane;
  }

  const signed char* side_;
  std::size_t n_;
  int *loop_, *remap_, *order_, *indices_, *ends_;
  Plane* planes_;
  std::uint64_t *edges_, *open_;
  std::size_t nVertices_ = 0, nIndices_ = 0, nLoops_ = 0, nEdges_ = 0;
};

}  // namespace

PolyhedronSplit split(const ConvexPolyhedron& cell, const Plane& plane, double eps) {
  PolyhedronSplit out;
  ConvexPolyhedron back, front;
  switch (splitInto(cell, plane, eps, back, front)) {
    case SplitSides::Back:
      out.back = cell;
      break;
    case SplitSides::Front:
      out.front = cell;
      break;
    case SplitSides::Both:
      out.back = std::move(back);
      out.front = std::move(front);
      break;
  }
  return out;
}

SplitSides splitInto(const ConvexPolyhedron& cell, const Plane& plane, double eps,
                     ConvexPolyhedron& back, ConvexPolyhedron& front) {
  Scratch& s = scratch();
  const std::size_t n = cell.vertices.size();
  const std::size_t loopIndices = cell.faces.indexCount();
  double* const dist = atLeast(s.dist, n);
  signed char* const side = atLeast(s.side, n);
  bool anyFront = false, anyBack = false;
  for (std::size_t i = 0; i < n; ++i) {
    dist[i] = glm::dot(plane.normal, cell.vertices[i]) - plane.offset;
    const bool isFront = dist[i] > eps, isBack = dist[i] < -eps;
    side[i] = static_cast<signed char>(int(isFront) - int(isBack));
    anyFront |= isFront;
    anyBack |= isBack;
  }
  if (!anyFront) return SplitSides::Back;
  if (!anyBack) return SplitSides::Front;

  glm::dvec3* const verts = atLeast(s.verts, n + loopIndices + 1);
  std::copy(cell.vertices.begin(), cell.vertices.end(), verts);
  int* const crossingOf = atLeast(s.crossingOf, n * n, -1);
  int* const crossed = atLeast(s.crossed, loopIndices + 1);
  std::size_t nCrossings = 0;
  // Crossing edges, each computed once (from its lower-numbered end) and shared by both faces
  // that use it and by both halves.
  auto crossing = [&](int a, int b) {
    const int p = std::min(a, b), q = std::max(a, b);
    const int edge = p * int(n) + q;
    const bool fresh = crossingOf[edge] < 0;
    const double t = dist[p] / (dist[p] - dist[q]);
    verts[n + nCrossings] = verts[p] + t * (verts[q] - verts[p]);
    crossed[nCrossings] = edge;
    const int c = fresh ? int(n + nCrossings) : crossingOf[edge];
    crossingOf[edge] = c;
    nCrossings += fresh;
    return c;
  };

  Half backHalf(s.back, side, n, cell.faces.size(), loopIndices);
  Half frontHalf(s.front, side, n, cell.faces.size(), loopIndices);
  int* const backLoop = backHalf.loop();
  int* const frontLoop = frontHalf.loop();
  for (std::size_t f = 0; f < cell.faces.size(); ++f) {
    const std::span<const int> loop = cell.faces[f];
    std::size_t nBack = 0, nFront = 0;
    int onPlane = 0;  // on-plane points, in both halves' loops alike
    bool strictBack = false, strictFront = false;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int a = loop[k], b = loop[k + 1 < loop.size() ? k + 1 : 0];
      const int sa = side[a];
      backLoop[nBack] = a;
      frontLoop[nFront] = a;
      nBack += sa <= 0;
      nFront += sa >= 0;
      onPlane += sa == 0;
      strictBack |= sa < 0;
      strictFront |= sa > 0;
      if (sa * side[b] < 0) {
        const int c = crossing(a, b);
        backLoop[nBack++] = c;
        frontLoop[nFront++] = c;
        ++onPlane;
      }
    }
    // A loop made only of on-plane points is a sliver of the cap (zero area): the cap covers it.
    if (strictBack && nBack >= 3) backHalf.addFace(nBack, onPlane, cell.planes[f]);
    if (strictFront && nFront >= 3) frontHalf.addFace(nFront, onPlane, cell.planes[f]);
  }
  for (std::size_t j = 0; j < nCrossings; ++j) crossingOf[crossed[j]] = -1;

  // The caps: each half is closed along the plane by chaining its open edges, walked
  // backwards. Sorting the section's points by angle would be simpler but is not robust: on a
  // sliver cell the section is a needle whose points, up to eps off the plane, need not be in
  // convex position. Chaining makes each half a closed surface by construction, so volumes add
  // up whatever the rounding.
  backHalf.closeWithCaps(plane);
  frontHalf.closeWithCaps(flipped(plane));
  backHalf.finish(verts, back);
  frontHalf.finish(verts, front);
  return SplitSides::Both;
}

}  // namespace easel::fusion
