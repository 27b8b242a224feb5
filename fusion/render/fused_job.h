#pragma once
// One frame of a fused scene: several volumes, each with its own grid, orientation, transfer
// function and weight, plus opaque meshes, seen by one camera. Shared by the BSP raycaster
// (GPU), the brute-force references (CPU and GPU) and the image-level intermixing baseline.
//
// Image model (docs/fusion.md), extending the single-volume one of renderer/render_job.h:
//  - one world-space step for all volumes, dt = step * the smallest voxel spacing of any
//    volume, samples at t = k * dt along each ray (independent of where a ray enters a box);
//  - each volume is sampled at the world position through its own inverse matrix, with its own
//    TF table corrected for dt in its own opacity unit distance; its sample opacity is then
//    scaled by its weight (0..1): a_i = w_i * a_i';
//  - co-located samples combine as stacked absorbers: A = 1 - prod_i (1 - a_i), and colour as
//    the opacity-weighted mean C = sum_i a_i c_i / sum_i a_i. The rule does not depend on the
//    volumes' order, and a single volume renders exactly as it would alone;
//  - settings.clipping (docs/clipping.md) keeps one interval of t per ray: each BSP region's
//    segment (and the references' span) is intersected with it; meshes are not cut;
//  - a sample belongs to a volume when it lies inside the volume's box [-0.5, dims - 0.5] in
//    index space; a non-finite reconstruction drops that volume from the sample only;
//  - opaque meshes end every ray at their nearest surface (ray parameter t_mesh): samples with
//    t < t_mesh count, then the surface's headlight-shaded colour is composited behind them.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "data/camera.h"
#include "data/mesh.h"
#include "data/scene/scene.h"
#include "data/volume.h"
#include "renderer/render_job.h"
#include "tf/transfer_function.h"

namespace easel {

struct FusedVolume {
  const Volume* volume = nullptr;
  TransferFunction tf;
  TfLut lut;                         // tf baked at settings.tfTableSize
  double opacityUnitDistance = 1.0;  // mm
  double weight = 1.0;               // in [0, 1]
  std::string name;                  // for messages, e.g. "volumes[1] (T2.nii.gz)"
};

struct OpaqueMesh {
  const Mesh* mesh = nullptr;
  glm::dvec3 colour{1.0};
  std::string name;
};

// Mesh shading: headlight Lambert on flat (face) normals, two-sided.
struct MeshShading {
  double ambient = 0.25;
  double diffuse = 0.75;
};

// The most volumes one fused frame samples: one texture unit each, plus one for the TF tables and
// two for the mesh images, within the 16 compute texture units every GL 4.5 implementation has.
inline constexpr int kMaxFusedVolumes = 13;

struct FusedJob {
  std::vector<FusedVolume> volumes;
  std::vector<OpaqueMesh> meshes;
  Camera camera;
  RenderSettings settings;
  ShadingParams shadingParams;
  MeshShading meshShading;

  // The common step: settings.step times the smallest voxel spacing of all volumes (mm).
  double worldStep() const;
  // Volume i as a single-volume job with the common step and this job's camera and settings:
  // what the image-level baseline renders and what the table comes from.
  RenderJob volumeJob(int i) const;
  // The table volume i is classified through (opacity corrected for the common step unless
  // the correction happens per sample).
  TfLut classificationTable(int i) const { return volumeJob(i).classificationTable(); }

  // Throws easel::Error saying what to change, for: no volume, more than kMaxFusedVolumes,
  // weights outside [0, 1], translucent or empty meshes, and settings fusion does not have
  // (analytic or 2D evaluation, pre-classification, pre-integration: single-volume only).
  void checkSupported() const;
  // The same checks less the "at least one volume" rule and the meshes: the volume count and
  // each volume's, and the settings. For jobs whose volumes are optional (the hybrid A-buffer
  // frames of fusion/abuffer/hybrid_job.h).
  void checkVolumesAndSettings() const;
};

// Sets volume i's TF and bakes its table at settings.tfTableSize.
void setTransferFunction(FusedJob& job, int i, const TransferFunction& tf);

}  // namespace easel
