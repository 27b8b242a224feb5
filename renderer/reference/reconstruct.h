#pragma once
// Reconstruction of a volume's physical value at a continuous index-space position (voxel
// centres at integers), in double precision: the CPU reference's kernels. `c` is the channel
// of a multi-channel volume.
#include <glm/vec3.hpp>

#include "data/volume.h"

namespace easel {

double sampleNearest(const Volume& v, const glm::dvec3& p, int c = 0);
double sampleTrilinear(const Volume& v, const glm::dvec3& p, int c = 0);
// Uniform cubic B-spline, the direct 4x4x4 = 64-tap sum.
double sampleBSpline64(const Volume& v, const glm::dvec3& p, int c = 0);
// The same B-spline evaluated as 8 trilinear fetches (Sigg & Hadwiger, GPU Gems 2 ch. 20),
// i.e. the GPU's algorithm in double precision: equal to sampleBSpline64 up to rounding.
double sampleBSpline8(const Volume& v, const glm::dvec3& p, int c = 0);

// Cubic B-spline weights for fractional position f in [0,1): w0..w3 for taps -1, 0, 1, 2.
void bsplineWeights(double f, double w[4]);

}  // namespace easel
