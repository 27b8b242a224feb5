#pragma once
// Where a conditioned material's opacity goes, measured in object space against ground-truth
// regions: the sum over voxels of the opacity the function gives the subject label's widgets
// there (after the de-emphasis of their rule, read from the NMD at the voxel centre), per region
// of a label volume. The share of a region is then independent of the view, so "air near blood
// keeps 95% of the air opacity in the internal pockets" is a property of the classification,
// not of a camera that happens to hide the outer air.
#include <string>
#include <vector>

#include "classify/nmd.h"
#include "data/volume.h"
#include "tf/transfer_function.h"

namespace easel {

// out[r]: the summed opacity of `subject`'s widgets over voxels whose region label is r
// (regions.stored(i, j, k), 0 <= r < regionCount; others ignored). `nmd` may be null for a
// function without conditions (its plain opacity is measured). Throws easel::Error when the
// grids differ or the function has no widget with that label.
std::vector<double> subjectOpacityByRegion(const Volume& volume, const TransferFunction& tf,
                                           const NmdVolume* nmd, const std::string& subject,
                                           const Volume& regions, int regionCount);

}  // namespace easel
