#pragma once
// Cutting a convex cell in two along a plane: the BSP's only geometric construction.
#include <optional>

#include "fusion/bsp/convex_polyhedron.h"
#include "fusion/bsp/oriented_box.h"

namespace easel::fusion {

struct PolyhedronSplit {
  std::optional<ConvexPolyhedron> front;  // signedDistance >= 0 side; cap plane is -plane
  std::optional<ConvexPolyhedron> back;   // signedDistance <= 0 side; cap plane is the plane
};

// Vertices within eps of the plane count as on it. When no vertex lies beyond eps on one side,
// the whole cell goes to the other side unchanged (and the missing half is nullopt). Otherwise
// both halves are returned, sharing the new vertices bit for bit, each closed by cap faces
// chained from its open edges, so that the halves tile the cell without cracks and their
// volumes add up. Face planes are carried over exactly (never refitted to the vertices); a face
// left with no vertex strictly on a half's side is not part of that half. The BSP splits with
// eps at rounding level, so that no face that still bounds a half is dropped.
PolyhedronSplit split(const ConvexPolyhedron& cell, const Plane& plane, double eps);

// split() writing the halves into `back` and `front` (neither may be `cell`), whose storage is
// reused: the BSP splits thousands of cells per build. When the cell lies on one side only,
// neither is touched and the result names that side (the cell itself is that half).
enum class SplitSides { Back, Front, Both };
SplitSides splitInto(const ConvexPolyhedron& cell, const Plane& plane, double eps,
                     ConvexPolyhedron& back, ConvexPolyhedron& front);

// The plane with the normal and offset negated: the same surface seen from the other side.
Plane flipped(const Plane& p);

}  // namespace easel::fusion
