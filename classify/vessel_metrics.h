#pragma once
// How much of a vessel tree a classification shows, and how wide it shows the lumen, measured in
// object space on what the renderer classifies rather than on images, so that the figures do not
// depend on a camera, and a global transfer function and local TF shifts compare directly.
//
// The caller supplies `opacity(worldPoint)`: the vessel material's opacity at a world point (LPS
// mm), i.e. the renderer's reconstruction there mapped through the vessel widget, shifted locally
// if the method under test does so; and a `threshold`: a point is visible (inside the apparent
// lumen) when opacity >= threshold. Pass half the vessel widget's peak opacity unless there is a
// reason not to (visibilityThreshold()). A NaN opacity counts as not visible, as the renderers
// treat NaN voxels as transparent. The opacity function is called concurrently from
// `threads` threads (0: one per hardware thread); use threads = 1 for one that is not
// thread-safe. An exception it throws is passed on to the caller.
//
// Ratios with nothing to divide by (no points, no mask voxels, no visible point) are NaN, never 0,
// so that "not measured" is not mistaken for "invisible".
#include <cstddef>
#include <functional>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "data/phantom/vessel_phantom.h"
#include "data/volume.h"

namespace easel {

using OpacityAt = std::function<double(glm::dvec3 worldPoint)>;

// 0.5 * peak; throws easel::Error unless 0 < peak <= 1.
double visibilityThreshold(double widgetPeakOpacity);

// ---- Centrelines (phantoms, or wherever a centreline with a known radius exists) ----

struct CentrelineBranch {
  std::string name;
  std::vector<glm::dvec3> points;    // world LPS mm
  std::vector<glm::dvec3> tangents;  // one per point (any non-zero length), or empty: estimated
                                     // from the neighbouring points
  double trueRadius = 0.0;           // mm, > 0
};

struct LumenOptions {
  int directions = 16;      // rays per point, evenly spaced perpendicular to the tangent
  double step = 0.1;        // mm between samples along a ray
  double tolerance = 0.01;  // mm: the crossing found between two samples is bisected to this
  // A ray that is still visible at capFactor * trueRadius + capOffset mm stops there, counts as
  // that distance and as saturated.
  double capFactor = 3.0;
  double capOffset = 5.0;
  int threads = 0;
};

struct BranchMetrics {
  std::string name;
  int points = 0;
  int visible = 0;               // points with opacity >= threshold
  double visibleFraction = 0.0;  // visible / points
  double trueDiameter = 0.0;     // 2 * trueRadius
  // The mean over the measured points of 2 * (the mean over the rays of the distance from the
  // point to where the opacity first drops below the threshold). A point's diameter is thus the
  // mean chord through it, and equals the true one for a circular lumen shown at its true size.
  double apparentDiameter = 0.0;
  double diameterRatio = 0.0;  // apparent / true
  int measured = 0;            // visible points with a usable tangent
  int rays = 0;                // measured * directions
  int saturatedRays = 0;       // rays that reached the cap
};

// Throws easel::Error (naming the branch where there is one) for a threshold outside (0, 1], a
// non-positive or non-finite step or tolerance, fewer than one direction, a non-positive true
// radius, a non-finite point, or a tangent count that is neither zero nor the point count.
std::vector<BranchMetrics> measureBranches(const std::vector<CentrelineBranch>& branches,
                                           const OpacityAt& opacity, double threshold,
                                           const LumenOptions& options = {});

struct VesselMetricsSummary {
  int branches = 0;
  int points = 0;
  int visible = 0;
  double visibleFraction = 0.0;       // over all points of all branches
  int measuredBranches = 0;           // branches with at least one measured point
  double meanAbsDiameterError = 0.0;  // mm, mean over measured branches of |apparent - true|
  double meanDiameterRatio = 0.0;     // mean over measured branches
  int rays = 0;
  int saturatedRays = 0;
};
VesselMetricsSummary summarizeBranches(const std::vector<BranchMetrics>& metrics);

// One branch per segment ("segment <index>"), in order, with points every `spacing` mm along its
// centreline, skipping the stretch within one radius of either end: there branches join and the
// cross-section is not a circle. A segment shorter than two radii gives a branch without points.
// Tangents are the segment's direction; trueRadius its radius. Throws easel::Error for a
// non-positive spacing.
std::vector<CentrelineBranch> centrelinesOfSegments(const std::vector<VesselSegment>& segments,
                                                    double spacing = 0.5);

// ---- Label masks (real CT angiography, where there is no centreline) ----

struct MaskMetricsOptions {
  double margin = 3.0;  // mm: the width of the band around the mask counted as "near"
  int threads = 0;
};

// Over a lumen mask (U8, nonzero = lumen) on the CT's grid, with the opacity evaluated at voxel
// centres:
//  - visibleInMask: mask voxels with opacity >= threshold; visibleFraction = that / maskVoxels.
//  - visibleNear: voxels outside the mask whose centre lies within `margin` mm (exact Euclidean
//    distance between voxel centres, through voxelToWorld) of a mask voxel's centre, and visible.
//  - equivalentDiameterRatio = sqrt((visibleInMask + visibleNear) / maskVoxels). A tube's
//    cross-section area goes as d^2, so for a vessel this is the apparent diameter over the true
//    one: above 1 when the classification shows the lumen wider than it is (up to the margin),
//    below when it shows it narrower or with gaps. Visible voxels farther than the margin (other
//    structures) are not counted.
struct MaskMetrics {
  std::string name;
  std::size_t maskVoxels = 0;
  std::size_t visibleInMask = 0;
  std::size_t visibleNear = 0;
  double visibleFraction = 0.0;
  double equivalentDiameterRatio = 0.0;
};

// `grid` is the CT the opacity is computed from: the mask must have its dims (the message names
// both) and its voxelToWorld (within 1e-3 mm per entry). Throws easel::Error for those, a mask
// that is not single-component U8, a threshold outside (0, 1], or a negative or non-finite margin.
MaskMetrics measureMask(const Volume& grid, const Volume& mask, const OpacityAt& opacity,
                        double threshold, const std::string& name = "mask",
                        const MaskMetricsOptions& options = {});

}  // namespace easel
