#pragma once
// Boundary-aware reconstruction (Lindholm et al., TVCG 2014), CPU reference in double
// precision; shaders/classify/boundary_aware.glsl is the same algorithm. docs/boundary-aware.md
// gives the formulas and the reasons for them. Per sample p and feature f:
//   F_f   support: the feature's NMD (classify/nmd.h, 4^3 blocks at stride 2) at p;
//   beta  = smoothstep(solidLow, solidHigh, F_f): 1 inside solid material (trilinear alone),
//           0 near boundaries (the wide kernel alone), a blend of the two contributions between;
//   per kernel K (trilinear over the cell's 2^3 voxels; wide over the 3^3 nearest p, or 4^3):
//     z_K = sum w_i P(f|y_i) y_i / sum w_i P(f|y_i),  D_K = sum w_i P(f|y_i) / sum w_i,
//     V_K = smoothstep(validityLow, validityHigh, D_K), z_K only formed where V_K > 0,
//     a_K = V_K * alpha_f(z_K), rgb_K = colour_f(z_K) (over (z_K, |grad z_K|) for functions
//     over gradient magnitude);
//   the feature's contribution blends the kernels' by beta (opacity-weighted colour), and is
//   shaded by grad z_wide (index space) where the wide kernel is read and valid, else grad z_tri;
//   features are combined by the function's rule, as its widgets are.
#include <array>
#include <cstdint>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "classify/boundary_features.h"
#include "classify/nmd.h"
#include "data/scene/reconstruction.h"
#include "data/volume.h"

namespace easel {

// One kernel's sums over its footprint for one feature: w P (y - origin), w P, w, and the
// gradients (with respect to the sample position, index space) of the first two.
struct KernelSums {
  double num = 0.0, den = 0.0, weight = 0.0, origin = 0.0;
  glm::dvec3 gradNum{0.0}, gradDen{0.0};
  // Two-channel volumes: the same weighted sum of channel 1 (its gradient is not needed).
  double numSecond = 0.0, originSecond = 0.0;
};

// The feature-specific value a kernel's sums define, and how much to trust it.
struct FeatureValue {
  bool defined = false;  // validity > 0: the only case z is formed in
  double validity = 0.0;
  double z = 0.0;
  glm::dvec3 gradient{0.0};  // of z, index space
  double zSecond = 0.0;      // the signal in channel 1 (two-channel volumes)
};
// Never divides by a denominator below validityLow * weight (>= kMinValidityLow * weight), so
// no denominator, down to 0, can blow up.
FeatureValue normaliseKernel(const KernelSums& s, double validityLow, double validityHigh);

double smoothstep(double lo, double hi, double x);

// Separable 1D weights of a voxel at offset d = x_i - p along one axis, and their derivative
// with respect to p.
struct Weight1D {
  double w, dw;
};
Weight1D trilinearWeight(double d);                             // 1 - |d| for |d| < 1
Weight1D wideWeight(const BoundaryAwareSettings& s, double d);  // Gaussian or tent (radius 2)

// One feature's contribution at a sample: colour (not premultiplied), opacity per unit
// distance (not corrected), the gradient of its signal (index space) for shading.
struct FeatureContribution {
  int feature = -1;
  glm::dvec3 rgb{0.0};
  double alpha = 0.0;
  glm::dvec3 gradient{0.0};
  double support = 0.0, beta = 0.0;  // for tests and --explain
};

NmdOptions featureSupportOptions();  // 4^3 blocks, half overlap (stride 2)

// P(f | y_i) at every voxel, round(255 P), features 4k .. 4k + 3 in group k (1, 2 or 4
// channels per texel, as NmdVolume): what the kernels read at their voxels. Precomputed so that
// a voxel costs one fetch for four features instead of a table lookup per feature (3x faster
// frames on llvmpipe); in the interior of a material P is 0 or 1 and exact.
struct VoxelProbabilities {
  std::array<int, 3> dims{0, 0, 0};
  int features = 0;
  int texelChannels = 0;
  std::vector<std::uint8_t> texels;  // voxelCount * texelChannels, x fastest
  double at(int feature, int i, int j, int k) const {
    const std::size_t v =
        (std::size_t(k) * std::size_t(dims[1]) + std::size_t(j)) * std::size_t(dims[0]) +
        std::size_t(i);
    return double(texels[v * std::size_t(texelChannels) + std::size_t(feature)]) / 255.0;
  }
};

// What a boundary-aware frame derives from its volume and function (RenderJob::boundary). Both
// the support and the voxel probabilities come from one P(f | y_i) per voxel and feature, in
// groups of four features (NMD texels hold four channels): features 4k .. 4k + 3 in group k.
struct BoundaryAwareData {
  BoundaryFeatures features;
  std::vector<NmdVolume> support;
  std::vector<VoxelProbabilities> probabilities;  // same groups as support
  double milliseconds = 0.0;                      // to derive them
};
// Throws easel::Error naming `where` for functions BoundaryFeatures::of refuses.
std::shared_ptr<const BoundaryAwareData> computeBoundaryAware(const Volume& volume,
                                                              const TransferFunction& tf,
                                                              int tableSize,
                                                              const std::string& where,
                                                              int threads = 0);

class BoundaryAwareReference {
 public:
  BoundaryAwareReference(const Volume& volume, const BoundaryAwareData& data,
                         const BoundaryAwareSettings& settings);
  // The contributions (opacity > 0) at index position p; false when the footprint touches a
  // non-finite voxel (the sample is transparent, as in every reconstruction).
  bool sample(const glm::dvec3& p, std::vector<FeatureContribution>* out) const;
  // The support of every feature at p.
  std::array<double, kMaxBoundaryFeatures> support(const glm::dvec3& p) const;

 private:
  double probability(int feature, const glm::ivec3& voxel) const;  // voxel within the grid

  const Volume& volume_;
  const BoundaryFeatures& features_;
  const std::vector<NmdVolume>& support_;
  const std::vector<VoxelProbabilities>& probabilities_;
  BoundaryAwareSettings settings_;
  glm::dmat3 gradientToWorld_;  // inverse transpose: index gradients to world (mm)
};

}  // namespace easel
