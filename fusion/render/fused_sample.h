#pragma once
// The fused per-sample rule of fusion/render/fused_job.h in double precision, shared by the CPU
// references (the brute-force fused one, fusion/render/fused_reference.h, and the hybrid A-buffer
// one, fusion/abuffer/abuffer_reference.h): each volume's table, inverse matrix and step, and
// the mix of the volumes present at one world position.
#include <array>
#include <cstdint>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "fusion/render/fused_job.h"
#include "tf/transfer_function.h"

namespace easel {

struct FusedSampleVolume {
  const Volume* volume = nullptr;
  TfLut table;  // corrected for the common step unless per-sample
  glm::dmat4 worldToIndex{1.0};
  glm::dmat3 gradientToWorld{1.0};
  double stepInUnits = 1.0;
  double weight = 1.0;
};

struct FusedSampling {
  std::vector<FusedSampleVolume> volumes;
  double dt = 0.0;  // the common world step; 0 when the job has no volumes
  bool perSample = false;
};

// The job's volumes prepared for sampling. Does not validate: the caller runs the job's checks
// first (volumes must be loaded and have 1D tables).
FusedSampling prepareFusedSampling(const FusedJob& job);

// Inside the box [-0.5, dims - 0.5] of index space (faces included).
bool insideIndexBox(const glm::dvec3& index, const std::array<int, 3>& dims);

// The fused mix at `world` of the volumes whose bit is set in `volumeMask` (bit i: volume i),
// each tested against its own box: stacked absorbers, opacity-weighted mean colour (headlight
// shaded along rayDir when the job shades). False when no volume adds opacity there.
struct FusedSample {
  glm::dvec3 rgb{0.0};  // not premultiplied
  double alpha = 0.0;
};
bool mixVolumesAt(const FusedJob& job, const FusedSampling& sampling, const glm::dvec3& world,
                  const glm::dvec3& rayDir, std::uint32_t volumeMask, FusedSample* out);

}  // namespace easel
