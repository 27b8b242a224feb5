#pragma once
// Local transfer-function shifts for blood vessels in CT angiography (Lathen, Lindholm et al.,
// "Automatic Tuning of Spatially Varying Transfer Functions for Blood Vessel Visualization",
// TVCG 2012; docs/vessels.md). Contrast agent thins out along the tree, so one vessel widget
// shows the proximal vessels and loses the distal ones; the shift field s(x) moves the data
// under the widget per voxel: the renderers read the vessel widget at value + k s(x).
//
// Tuning (tuneVesselShifts), with VesselTuning's parameters:
//  1. Search. For each candidate shift t the data are mapped through the vessel widget's shape
//     at value + t (full resolution), block-averaged by `downsample`, and filtered by one-scale
//     vesselness at sigma = max(maxDiameter / 2, the coarse spacing): a sigma larger than every
//     vessel responds most where the mapped vessel is widest and brightest against a dark
//     background, which happens when t brings the vessel, and not its surroundings, into the
//     widget. A t is eligible at a coarse voxel only if
//       - it draws the brightest voxel of its block (the darkest for dark vessels) at half the
//         widget's peak or more: no hollow tubes, no shifts chosen for the background beside a
//         vessel; and
//       - the darkest mapped value within maxDiameter / 2 plus one coarse voxel stays below 0.05:
//         second derivatives ignore a uniform background, so the search would otherwise raise t
//         until a vessel's surroundings were drawn too.
//     Per voxel the eligible t with the highest response wins (ties, and voxels with none, keep
//     0). Coarse-to-fine: a pass at coarseStep, then the candidates at `step` within coarseStep
//     of some voxel's coarse winner, each evaluated only on the box around those voxels (padded
//     by the filter's reach) and accepted only there.
//  2. Extension. The winners are spread by a weighted average, a normalised convolution with a
//     Gaussian of sigma `extend` weighted by each voxel's winning response times (V / Vq)^2
//     (V, Vq below), so the vessel wall and its immediate surroundings take the shift found on
//     the lumen's axis.
//  3. Weighting. The multi-scale vesselness V of the raw data (`weight`), divided by its
//     `weightQuantile` quantile Vq over the voxels where it is positive and ramped from 0 at
//     V = Vq / 4 to 1 at 3 Vq / 4 (noise gives V a faint floor almost everywhere),
//     dilated (maximum over a cube of half-width `extend`): regions without vessels keep 0.
//  4. Smoothing. The weighted field is smoothed by a Gaussian of sigma `smooth`.
// The field lives on the search's coarse lattice; the renderers interpolate it trilinearly.
#include <cstddef>
#include <string>

#include "classify/lattice_filters.h"
#include "classify/progress.h"
#include "classify/scalar_grid.h"
#include "data/scene/vessel_settings.h"
#include "data/volume.h"
#include "tf/widget.h"

namespace easel {

struct VesselShiftStats {
  int coarseCandidates = 0, fineCandidates = 0;
  std::size_t fineVoxels = 0;    // voxels filtered in the fine pass, over all its candidates
  double searchSigma = 0.0;      // mm
  double weightReference = 0.0;  // V at weightQuantile
  double minShift = 0.0, maxShift = 0.0;  // of the final field, HU
  double searchMilliseconds = 0.0, weightMilliseconds = 0.0, regulariseMilliseconds = 0.0;
};

struct VesselShiftField {
  ScalarGrid shift;     // HU, on the coarse lattice (the final field)
  ScalarGrid winner;    // step 1: the winning t per coarse voxel
  ScalarGrid response;  // step 1: its response
  ScalarGrid weight;    // step 3: the weight applied (after dilation)
  VesselShiftStats stats;
};

// Tunes the shift field of `vesselWidget` (a 1D widget) on `volume`. Throws easel::Error naming
// `where` for invalid settings, a 2D widget or a multi-component volume; Cancelled on request.
VesselShiftField tuneVesselShifts(const Volume& volume, const Widget& vesselWidget,
                                  const VesselTuning& tuning, const std::string& where,
                                  const Progress& progress = {});

}  // namespace easel
