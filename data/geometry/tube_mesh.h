#pragma once
// Tubes around streamlines: polylines become closed-looking triangle surfaces that the mesh
// renderers can draw, shade and make translucent alongside a volume.
#include "data/mesh.h"

namespace easel {

inline constexpr int kMaxTubeSides = 256;

struct TubeOptions {
  double radius = 0.5;  // mm; finite and > 0
  int sides = 8;        // vertices per ring, 3..kMaxTubeSides
  bool caps = false;    // close both ends of every tube with a flat disc
};

// One tube per polyline of `lines` (its triangles are ignored), in polyline order. Frames are
// rotation-minimising (data/geometry/curve_frames.h); each vertex of a polyline gets a ring of
// `sides` vertices in the plane perpendicular to its tangent (no mitre scaling at bends).
// Rules for degenerate input: points closer than radius * 1e-3 to the previous kept point are
// dropped (repeated points, zero-length segments); a polyline left with fewer than 2 points is
// skipped; a vertex index out of range or a non-finite position used by a polyline throws
// easel::Error, as does a result with no tube at all. Triangles are wound counter-clockwise
// seen from outside; normals are per vertex and unit (radial on the sides, along the tangent
// on caps, whose rings are separate vertices).
// Layout per tube: rings (ring j's vertex k at base + j * sides + k), then with caps the start
// centre, the start ring, the end centre, the end ring. Triangles: 2 * sides per segment, then
// sides per cap. Throws easel::Error for bad options, LimitError above 2^32 vertices.
Mesh tubesFromPolylines(const Mesh& lines, const TubeOptions& options);

}  // namespace easel
