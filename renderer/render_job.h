#pragma once
// Everything one frame of one volume needs, shared by the GPU raycaster and the CPU reference so
// that both render the same image model (docs/architecture.md, "Image model"):
//  - rays through pixel centres (data/camera.h), parameter t = world distance in mm;
//  - samples at t = k * dt for integer k inside the volume's box [-0.5, dims-0.5] (index space),
//    dt = step * minSpacing, so sample positions do not depend on where a ray enters;
//  - reconstruction in index space (nearest / trilinear / cubic B-spline, clamp to edge);
//    a sample whose kernel touches a non-finite voxel is transparent;
//  - post-classification through the baked TF table (linear interpolation);
//  - opacity correction a' = 1 - (1 - a)^(dt / unitDistance), in a form stable for tiny steps;
//  - optional Blinn-Phong headlight shading from central differences (one voxel) of the
//    reconstructed physical value, the gradient mapped to world by the inverse transpose;
//  - front-to-back compositing, early termination at `earlyTermination`, then the background.
#include "data/camera.h"
#include "data/scene/scene.h"
#include "data/volume.h"
#include "tf/transfer_function.h"

namespace easel {

struct ShadingParams {
  double ambient = 0.3;
  double diffuse = 0.7;
  double specular = 0.25;
  double shininess = 24.0;
};

struct RenderJob {
  const Volume* volume = nullptr;
  TfLut lut;
  double opacityUnitDistance = 1.0;  // mm
  Camera camera;
  RenderSettings settings;
  ShadingParams shadingParams;

  double worldStep() const { return settings.step * volume->minSpacing(); }
  // The step in opacity unit distances: what opacity is corrected for.
  double stepInUnits() const { return worldStep() / opacityUnitDistance; }
  bool opacityPerSample() const {
    return settings.opacityCorrection == OpacityCorrection::PerSample;
  }
  // The table both renderers sample: opacities corrected per entry for this step, unless the
  // correction happens per sample.
  TfLut classificationTable() const {
    return opacityPerSample() ? lut : lut.withCorrectedOpacity(stepInUnits());
  }
};

}  // namespace easel
