#pragma once
// Everything one frame of one volume needs, shared by the GPU raycaster and the CPU reference so
// that both render the same image model (docs/architecture.md, "Image model"):
//  - rays through pixel centres (data/camera.h), parameter t = world distance in mm;
//  - samples at t = k * dt for integer k inside the volume's box [-0.5, dims-0.5] (index space),
//    dt = step * minSpacing, so sample positions do not depend on where a ray enters;
//  - settings.clipping (crop box, clip planes in world mm; docs/clipping.md) narrows that
//    interval to the part it keeps, on the same lattice;
//  - reconstruction in index space (nearest / trilinear / cubic B-spline, clamp to edge);
//    a sample whose kernel touches a non-finite voxel is transparent;
//  - classification (RenderSettings::classification): post (after reconstruction; default),
//    pre (at the voxels, opacity-weighted trilinear: the blurry baseline) or pre-integrated
//    (per segment between consecutive samples, from tf/preintegration.h's table);
//  - evaluation (RenderSettings::tfEvaluation) through the baked table (1D, or 2D over value and
//    gradient magnitude or over two channels; linear/bilinear interpolation) or analytically
//    from the widgets. A function over two channels draws a two-channel volume: x is channel
//    0's reconstructed value, y channel 1's, and shading uses channel 0's gradient;
//  - opacity correction a' = 1 - (1 - a)^(dt / unitDistance), in a form stable for tiny steps;
//  - optional Blinn-Phong headlight shading from central differences (one voxel) of the
//    reconstructed physical value, the gradient mapped to world by the inverse transpose;
//  - front-to-back compositing, early termination at `earlyTermination`, then the background.
#include "data/camera.h"
#include "data/deemphasis.h"
#include "data/scene/scene.h"
#include "data/volume.h"
#include "classify/boundary_aware.h"
#include "classify/nmd.h"
#include "classify/scalar_grid.h"
#include "tf/condition_tables.h"
#include "tf/preintegration.h"
#include "tf/transfer_function.h"
#include "tf/vessel_shift_tables.h"

namespace easel {

struct ShadingParams {
  double ambient = 0.3;
  double diffuse = 0.7;
  double specular = 0.25;
  double shininess = 24.0;
};

// Local shifts of the vessel widget (classify/vessel_shift.h, docs/vessels.md): the widget
// reads value + strength * s(x), s trilinear in `field` (HU on its own lattice, clamped to its
// edges) at the sample's position.
struct VesselShiftJob {
  std::shared_ptr<const ScalarGrid> field;  // null: no shifts
  int widget = -1;                           // index into the function's widgets
  double strength = 1.0;                     // k in [0, 1]
  bool colourByShift = false;                // the widget's colour from shiftColour(k s)
  double colourRange = 300.0;                // HU
  // The field's index at the volume's index p: inverse(field->voxelToWorld) * voxelToWorld.
  glm::dmat4 volumeToField(const Volume& volume) const;
  glm::dvec2 range() const;  // of strength * s over the field, including 0

 private:
  // range() is asked once per brick by empty-space skipping: the field's extremes are found
  // once per field.
  mutable std::shared_ptr<const ScalarGrid> rangeField_;
  mutable glm::dvec2 fieldRange_{0.0};
};

// Anatomical regions of interest (docs/atlas-roi.md): every sample is de-emphasised by its
// signed distance to the chosen atlas regions, read trilinearly from `distance` (mm on its own
// lattice, clamped to its edges), after classification and spatial conditions and before
// opacity correction.
struct RoiJob {
  std::shared_ptr<const ScalarGrid> distance;  // null: no regions of interest
  DistanceDeEmphasis deEmphasis;
  // The distance grid's index at the volume's index p.
  glm::dmat4 volumeToDistance(const Volume& volume) const;
};

struct RenderJob {
  const Volume* volume = nullptr;
  // The function: analytic evaluation, 2D tables and pre-integration need it. A job built from
  // a 1D table alone (tests) leaves it empty and can use only the 1D table paths.
  TransferFunction tf;
  TfLut lut;  // tf baked at settings.tfTableSize entries (or given directly)
  double opacityUnitDistance = 1.0;  // mm
  Camera camera;
  RenderSettings settings;
  ShadingParams shadingParams;
  // The neighbourhood meta-data of the function's spatial conditions (tf.conditions), over this
  // volume; null when it has none. classify/nmd_cache.h computes it (prepareFrame does).
  std::shared_ptr<const NmdVolume> nmd;
  // Boundary-aware reconstruction (settings.reconstruction): the function's features and their
  // support over this volume; null otherwise. computeBoundaryAware derives it (prepareFrame does).
  std::shared_ptr<const BoundaryAwareData> boundary;

  VesselShiftJob vesselShift;
  RoiJob roi;

  bool roiDeEmphasis() const { return roi.distance != nullptr; }

  bool boundaryAware() const { return settings.reconstruction == Reconstruction::BoundaryAware; }
  // Whether frames read the shift field: strength 0 without colour coding is the plain function,
  // drawn by the plain path.
  bool shifted() const {
    return vesselShift.field && (vesselShift.strength > 0.0 || vesselShift.colourByShift);
  }
  // The two-group tables of a shifted frame over the 1D table's domain, not corrected.
  ShiftTables shiftTables() const;

  bool conditioned() const { return !tf.conditions.empty(); }
  // Spatial conditions act on each widget's contribution, which one table has already combined:
  // a conditioned function is evaluated per widget (analytic) or through per-group tables
  // (tf/condition_tables.h; table evaluation, the default).
  // A conditioned 2D function has no group tables (they are 1D): it is evaluated per widget.
  bool analyticEvaluation() const {
    return settings.tfEvaluation == TfEvaluation::Analytic || (conditioned() && tf.is2D());
  }
  bool groupTables() const { return conditioned() && !analyticEvaluation(); }
  // The group tables of `program` (tf.conditions compiled) over the 1D table's domain,
  // settings.tfTableSize entries, not corrected (correction follows the de-emphasis, per sample).
  ConditionTables conditionTables(const ConditionProgram& program) const;
  double worldStep() const { return settings.step * volume->minSpacing(); }
  // The step in opacity unit distances: what opacity is corrected for.
  double stepInUnits() const { return worldStep() / opacityUnitDistance; }
  bool opacityPerSample() const {
    return settings.opacityCorrection == OpacityCorrection::PerSample;
  }
  // Corrections the frame makes per sample whatever the setting: after per-widget conditions,
  // after a boundary-aware feature's validity, and where no table holds corrected opacities.
  bool correctsPerSample() const {
    return opacityPerSample() || analyticEvaluation() || conditioned() || boundaryAware() ||
           shifted() || roiDeEmphasis();
  }
  // The table both renderers sample: opacities corrected per entry for this step, unless the
  // correction happens per sample.
  TfLut classificationTable() const {
    return opacityPerSample() ? lut : lut.withCorrectedOpacity(stepInUnits());
  }
  // The 2D table of a 2D function: settings.tfTableSize by table2DRows of it, opacities
  // corrected like the 1D table's.
  TfLut2D classificationTable2D() const;
  // An upper bound of the opacity for values in [a, b], for empty-space skipping, from what the
  // frame samples (the table, or the widgets when evaluation is analytic).
  double maxOpacity(double a, double b) const;
  // The pre-integration table for this step (tf/preintegration.h). It spans the volume's
  // value range as well as the table's: a segment from a value outside the table would
  // otherwise be clamped to its end, shortening the part of it that lies outside.
  PreIntegrationTable preIntegrationTable() const;

  // Throws easel::Error for combinations that do not exist, saying what to change: analytic or
  // 2D evaluation without the function's widgets, pre-integration of a 2D function, pre-
  // classification with the cubic kernel or of a 2D function; a function over two channels on
  // a volume without exactly two, or a 1D one on a volume with several; spatial conditions other than post-classified
  // with the NMD of their materials over this volume; boundary-aware reconstruction other than
  // post-classified and trilinear, or without its features' support over this volume; vessel
  // shifts other than post-classified through tables of a 1D function without conditions or
  // boundary-aware reconstruction, or naming no drawn 1D widget; regions of interest with
  // pre-integrated classification (its segments are corrected for the step already) or
  // settings outside their ranges.
  void checkSupported() const;

 private:
  void checkChannels(const std::string& name) const;
  void checkConditions(const std::string& name) const;
  void checkBoundaryAware(const std::string& name) const;
  void checkVesselShift(const std::string& name) const;
  void checkRoi(const std::string& name) const;
};

// The job for the table resolution in `settings`: bakes `tf` (1D functions) and keeps it.
void setTransferFunction(RenderJob& job, const TransferFunction& tf);

}  // namespace easel
