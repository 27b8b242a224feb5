#pragma once
// Test oracle: the exact volume of a union of oriented boxes, computed without the BSP or its
// polyhedron code (library easel_fusion_bsp_oracle), to check that the BSP's regions add up.
#include <span>

#include "fusion/bsp/oriented_box.h"

namespace easel::fusion {

// Inclusion-exclusion over the boxes' intersections (a subset's branch is pruned as soon as its
// intersection is empty, since every superset's is too). Each intersection's volume is
// Lasserre's V = 1/3 sum_i h_i A_i over its half-spaces, every facet area A_i from clipping a
// large square in the facet's plane by the other half-planes. Long double throughout: the
// facets of nearly parallel planes meet along ill-conditioned lines, and double's rounding there
// would show at the 1e-9 level the tests compare at. Cost grows with the number of overlapping
// subsets (2^n for n mutually overlapping boxes): meant for tests, not for rendering.
double unionVolume(std::span<const OrientedBox> boxes);

}  // namespace easel::fusion
