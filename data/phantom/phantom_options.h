#pragma once
// Parameters shared by the procedural phantoms, and the material labels of their ground truth.
// Kept apart from phantom.h so that the scene types can carry phantom options cheaply.
#include <array>
#include <cstdint>

#include <glm/vec3.hpp>

namespace easel {

struct PhantomOptions {
  std::array<int, 3> dims{128, 128, 128};
  glm::dvec3 spacing{1.0, 1.0, 1.0};  // mm
  std::uint64_t seed = 1;             // vessel tree shape and noise; same seed, same bytes
  double noiseHU = 0.0;               // standard deviation of additive Gaussian noise
  bool contrast = false;              // torso: contrast-enhanced blood (heart, aorta)
  double psfSigma = 1.0;              // partial-volume, sinus: PSF sigma in mm (0: hard edges)

  bool operator==(const PhantomOptions&) const = default;
};

// What the analytic phantom has at a point, before any blur or noise. Values are stored in label
// maps (U8), so new materials go at the end.
enum class Material : std::uint8_t { Air, Fat, SoftTissue, Blood, Bone, Lung, Vessel, Iodine };
const char* materialName(Material m);

}  // namespace easel
