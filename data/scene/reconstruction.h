#pragma once
// How a frame reconstructs what it classifies: the raw value through the scene's kernel
// (standard), or one signal per labelled feature weighted by how likely each voxel belongs to it
// (boundary-aware; classify/boundary_aware.h, docs/boundary-aware.md).
#include <optional>
#include <string>

namespace easel {

enum class Reconstruction { Standard, BoundaryAware };
const char* reconstructionName(Reconstruction r);  // "standard", "boundary-aware"
std::optional<Reconstruction> reconstructionFromName(const std::string& name);

// The spatial weights where a feature's support is low (near its boundaries): a Gaussian of
// `sigma` voxels or a tent of radius 2 voxels, over the 3^3 voxels nearest the sample (the
// default) or the 4^3 around its cell (2.4x the fetches).
enum class WideKernel { Gaussian, Tent };
const char* wideKernelName(WideKernel k);  // "gaussian", "tent"
std::optional<WideKernel> wideKernelFromName(const std::string& name);

struct BoundaryAwareSettings {
  WideKernel wideKernel = WideKernel::Gaussian;
  double sigma = 1.0;  // voxels (Gaussian wide kernel)
  int footprint = 3;   // voxels per axis of the wide kernel: 3 or 4
  // Support F in [solidLow, solidHigh] blends the trilinear kernel (above) into the wide one.
  double solidLow = 0.75, solidHigh = 0.95;
  // Validity: smoothstep(validityLow, validityHigh, D) of the normalised denominator D.
  double validityLow = 0.4, validityHigh = 0.6;

  // What is wrong ("" if nothing): sigma outside (0, 4], a footprint other than 3 or 4, bands
  // that are not increasing inside
  // [0, 1], validityLow below kMinValidityLow.
  std::string problem() const;
  // Throws easel::Error naming `where` and the problem.
  void validate(const std::string& where) const;
  friend bool operator==(const BoundaryAwareSettings&, const BoundaryAwareSettings&) = default;
};

// A feature's support is 0 only where its blocks (64 voxels) average under half an 8-bit
// quantum, so no voxel there exceeds 64 * 0.5 / 255 = 0.1255: with validity starting above
// that, skipping zero-support features never drops a valid one (docs/boundary-aware.md,
// "Skipping"). Below it a feature would also be drawn from an eighth of its kernel: partial
// volume of other materials, not the feature.
inline constexpr double kMinValidityLow = 0.13;

}  // namespace easel
