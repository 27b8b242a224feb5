#pragma once
// Registering a moving image (an atlas template) to a fixed one (the patient), docs/atlas-roi.md:
// an affine pre-alignment (image moments, refined by mutual information), then a deformable
// registration by one of two methods behind this one interface:
//  - Demons (Thirion; intensity-based, the baseline): assumes corresponding points have equal
//    intensities;
//  - Morphons (Knutsson & Andersson; phase-based): local phase differences of quadrature filter
//    responses in several directions, so it holds under intensity changes between the images.
// Both run coarse to fine over a scale pyramid on the fixed image's lattice. CPU, multi-threaded;
// Progress reports and cancels (classify/progress.h).
#include <string>
#include <vector>

#include "classify/progress.h"
#include "classify/registration/displacement_field.h"
#include "classify/scalar_grid.h"
#include "data/scene/atlas_settings.h"

namespace easel {

// RegistrationMethod and its names are in data/scene/atlas_settings.h, which scenes carry.
RegistrationMethod parseRegistrationMethod(const std::string& name);  // easel::Error otherwise

struct RegistrationOptions {
  RegistrationMethod method = RegistrationMethod::Morphons;
  bool affine = true;      // the pre-alignment; false: the images share a frame already
  bool deformable = true;  // false: affine only
  int levels = 0;          // pyramid levels; 0: halve until an axis would drop below 16 voxels
  int iterations = 0;      // per level; 0: the method's default
  int threads = 0;         // 0: one per hardware thread
};

struct RegistrationLevel {
  std::array<int, 3> dims{0, 0, 0};
  int iterations = 0;
  double seconds = 0.0;
};

// What registerImages did, for the CLI, benchmarks and the closing figures.
struct RegistrationReport {
  double affineSeconds = 0.0;
  double deformableSeconds = 0.0;
  std::vector<RegistrationLevel> levels;  // coarsest first
};

// The transform mapping fixed world points into the moving image (displacement_field.h), its
// field on the fixed image's lattice. Throws easel::Error for empty or non-finite images and
// Cancelled when progress asks.
SpatialTransform registerImages(const ScalarGrid& fixed, const ScalarGrid& moving,
                                const RegistrationOptions& options, const Progress& progress,
                                RegistrationReport* report = nullptr);

}  // namespace easel
