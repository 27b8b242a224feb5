#pragma once
// TRX tractography (tee-ar-ex): streamlines as polylines, for scenes that draw fibre tracts
// with the volume they were tracked in.
#include <filesystem>

#include "data/mesh.h"

namespace easel {

// Reads a .trx zip archive (stored or deflated entries) or a TRX directory: header.json,
// positions.3.<float16|float32|float64> (RAS mm) and offsets.<uint32|uint64> (NB_STREAMLINES
// start indices, or NB_STREAMLINES + 1 ending in NB_VERTICES). dps/, dpv/, dpg/, groups/ are
// ignored. Positions are converted to Easel's LPS (x and y negated). One polyline per
// streamline, in file order (a streamline of fewer than 2 points keeps its place); no
// triangles, no normals. Everything is checked before it is allocated; every failure is an
// InputError naming the file, the entry and the problem.
Mesh loadTrx(const std::filesystem::path& path);

}  // namespace easel
