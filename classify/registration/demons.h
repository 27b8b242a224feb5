#pragma once
// Thirion's demons with the symmetric (ESM) force of Vercauteren et al., the intensity-based
// deformable method of registerImages (registration.h). It assumes corresponding points have
// equal intensities, so both images should be normalised alike (registerImages maps each to
// [0, 1] by its own range).
//
// Per iteration, on each pyramid level (coarse to fine, imagePyramid of both images):
//   m_w = moving(x + u(x))                       (warpByField)
//   d   = m_w - f,  J = (grad f + grad m_w) / 2  (world mm^-1)
//   du  = -d J / (|J|^2 + d^2 / s^2),  s = 2 maxStep spacing
// so |du| <= s / 2 = maxStep voxels; du is smoothed by fluidSigma (a viscous fluid), added to u,
// and u is smoothed by diffusionSigma (an elastic-like regulariser). Where d = 0 or the
// denominator vanishes (no gradient), du is exactly zero: identical images give the zero field,
// constant images a finite zero field. The field is in world mm (displacement_field.h) and
// carried to the next finer level by resampleField.
#include <vector>

#include "classify/progress.h"
#include "classify/registration/displacement_field.h"
#include "classify/registration/registration.h"
#include "classify/scalar_grid.h"

namespace easel {

struct DemonsOptions {
  int levels = 0;           // pyramidLevels(dims, levels)
  int iterations = 0;       // per level; 0: 40
  double fluidSigma = 1.0;  // voxels; 0: none
  // Defaults from the benchmark (tests/bench/registration_bench.cpp): against 1 voxel and a step
  // of 1, they cut the mean error on the ICBM template from 0.23 to 0.16 mm (the largest from
  // 1.6 to 0.7 mm) and on a sparsely textured synthetic head from 1.00 to 0.51 mm, where the
  // weaker regularisation let the field tear between the few structures that pull on it.
  double diffusionSigma = 1.5;  // voxels; 0: none
  double maxStep = 0.5;         // voxels, the most one iteration moves a point (> 0)
  int threads = 0;
};

// The displacement u on fixed's lattice with movingOnFixed(x + u(x)) ~ fixed(x). Both images on
// the same lattice (easel::Error otherwise, or for empty images and options out of range);
// Cancelled when progress asks (polled every iteration). `levels` (may be null) gets one entry
// per pyramid level, coarsest first.
DisplacementField demonsRegistration(const ScalarGrid& fixed, const ScalarGrid& movingOnFixed,
                                     const DemonsOptions& options, const Progress& progress,
                                     std::vector<RegistrationLevel>* levels = nullptr);

}  // namespace easel
