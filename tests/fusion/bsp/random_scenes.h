#pragma once
// Random box scenes for the BSP tests and benchmark: general position, and families that force
// the degenerate cases a BSP must survive.
#include <random>
#include <string>
#include <vector>

#include "fusion/bsp/oriented_box.h"

namespace easel::fusion::testing {

enum class SceneFamily {
  General,         // random rotation, scale, shear, size and position; overlapping
  Coplanar,        // boxes on one shared (oblique, sheared) grid: many coplanar faces
  Touching,        // boxes placed face to face, by index range and by a shifted matrix
  Duplicates,      // exact copies, and copies written with a reflected axis
  Nested,          // boxes inside boxes, sharing faces or freely rotated
  NearlyParallel,  // copies rotated by 1e-7 rad about a random axis
  Thin,            // general scenes plus one box 1e-3 of the scene thick
  Mixed,           // every box related to an earlier one by any of the above
};
inline constexpr SceneFamily kAllFamilies[] = {
    SceneFamily::General,        SceneFamily::Coplanar, SceneFamily::Touching,
    SceneFamily::Duplicates,     SceneFamily::Nested,   SceneFamily::NearlyParallel,
    SceneFamily::Thin,           SceneFamily::Mixed};
std::string familyName(SceneFamily f);

// n boxes (n >= 1) of the family, roughly within [-12, 12]^3.
std::vector<OrientedBox> randomScene(std::mt19937_64& rng, int n, SceneFamily family);

}  // namespace easel::fusion::testing
