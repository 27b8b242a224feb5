#pragma once
// Geometric checks of generated meshes (tubes, label surfaces): closedness with consistent
// winding, enclosed volume, area.
#include <cstddef>

#include "data/mesh.h"

namespace easel::test {

// Undirected edges that are not used exactly once in each direction (a closed, consistently
// wound surface has none). With `weld`, vertices at identical positions count as one.
std::size_t edgeDefects(const Mesh& mesh, bool weld = false);
// Sum of signed tetrahedron volumes (divergence theorem): positive when wound outward.
double signedVolume(const Mesh& mesh);
double surfaceArea(const Mesh& mesh);

}  // namespace easel::test
