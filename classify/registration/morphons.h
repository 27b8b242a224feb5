#pragma once
// Morphons (Knutsson & Andersson 2005; Wrangsjo, Pettersson & Knutsson 2005): deformable
// registration by local phase. Per pyramid level, coarse to fine, and per iteration:
//  1. the moving image warped by the accumulated field u is filtered with the six quadrature
//     filters (quadrature_filters.h; the fixed image's responses are computed once per level);
//  2. per direction k, the phase difference dphi_k = arg(q_f conj(q_m)) and the certainty
//     c_k = sqrt(|q_f| |q_m|) cos^2(dphi_k / 2), which drops where the phases disagree by about
//     pi (a shift of half a period, or a contrast flip: see below);
//  3. the increment d minimises sum_k c_k (n_k.d - dphi_k / omega)^2, i.e.
//     (sum_k c_k n_k n_k^T) d = sum_k c_k (dphi_k / omega) n_k, with certainty c = trace;
//  4. d is regularised by normalised convolution (G * (c d)) / (G * c), then accumulated with the
//     field weighted by certainty, u <- u + d c / (c_u + c), c_u <- (c_u^2 + c^2) / (c_u + c);
//  5. u is regularised by a normalised convolution with c_u (plus a small floor, so that regions
//     without certainty are smoothed plainly).
// Phase does not depend on contrast or offset, so the images may differ by any monotone
// intensity map that keeps the polarity of edges and lines. A contrast inversion flips every
// phase by pi, where cos^2 certainties vanish: Morphons as published does not register an image
// to its negative, and neither does this.
//
// The model in (3) reads dphi_k / omega as the shift along n_k, which holds for structure whose
// frequency is omega along n_k; for a simple signal between filter directions it overestimates the
// shift: by ~10% along a filter direction (the other five filters' leakage at 2 octaves), ~23%
// along an index axis (measured: tests), which the iterations absorb, each step's error being a
// fraction of the last.
//
// All work is in each level's index space: the filters' widths, sigmas and maxStep are voxels of
// that level. Deterministic for any thread count (every voxel is computed independently).
#include <vector>

#include "classify/progress.h"
#include "classify/registration/displacement_field.h"
#include "classify/registration/registration.h"
#include "classify/scalar_grid.h"

namespace easel {

struct MorphonsOptions {
  int levels = 0;      // pyramid levels; 0: pyramidLevels' default (registration_grid.h)
  int iterations = 0;  // per level; 0: 10
  int threads = 0;     // 0: one per hardware thread
  // Filter centre frequency (rad/voxel) and spatial sigma (voxels; 0: 2 / omega, 2 octaves).
  // pi/4 measures shifts up to 4 voxels per level unambiguously; the pyramid covers larger ones.
  double omega = 0.78539816339744831;
  double filterSigma = 0.0;
  // Normalised convolution of each increment (voxels): fills in where the filters see little
  // structure and averages the noisy estimates of single directions. On the synthetic cases of
  // tests/registration/morphons_test.cpp, 3 (against 1.5 or 2) cost little on the plain case and
  // helped most under an intensity remapping, whose phase errors are local.
  double certaintySigma = 3.0;
  // Normalised convolution of the accumulated field (voxels): the elastic regularisation that
  // keeps the deformation smooth between iterations (1.0 fitted the plain case best, 2.5 smoothed
  // away the field's detail; 1.5 is the compromise with the remapped case).
  double fieldSigma = 1.5;
  // Largest increment per iteration (voxels): a quarter period at omega = pi/4, so one wrong
  // phase estimate cannot throw the field past the filters' capture range.
  double maxStep = 2.0;
};

// The deformable field mapping `fixed` onto `movingOnFixed` (the moving image already resampled
// onto the fixed lattice): movingOnFixed(q + u(q)) ~ fixed(q), u in world mm on fixed's lattice.
// `levels` (may be null) gets one entry per pyramid level, coarsest first. Throws easel::Error for
// empty, mismatched or non-finite images or invalid options, and Cancelled when progress asks
// (polled every iteration).
DisplacementField morphonsRegistration(const ScalarGrid& fixed, const ScalarGrid& movingOnFixed,
                                       const MorphonsOptions& options, const Progress& progress,
                                       std::vector<RegistrationLevel>* levels = nullptr);

}  // namespace easel
