#pragma once
// The per-sample pieces of the CPU reference that every raycaster model shares (single volume
// and fused): kernel dispatch, the central-difference world gradient, headlight shading.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "data/scene/scene.h"
#include "data/volume.h"
#include "renderer/render_job.h"

namespace easel {

double reconstructValue(const Volume& v, Kernel kernel, const glm::dvec3& p, int c = 0);
// Central differences one voxel apart in index space, mapped to world by `gradientToWorld`
// (the inverse transpose of the voxel-to-world linear part).
glm::dvec3 gradientWorld(const Volume& v, Kernel kernel, const glm::dmat3& gradientToWorld,
                         const glm::dvec3& p);
// Blinn-Phong with a headlight, two-sided, highlights clamped to 1 (shaders/raycast/shade.glsl).
// Flat or non-finite gradients leave the colour unshaded.
glm::dvec3 shadeHeadlight(const glm::dvec3& rgb, const glm::dvec3& gw, const glm::dvec3& rayDir,
                          const ShadingParams& sp);

}  // namespace easel
