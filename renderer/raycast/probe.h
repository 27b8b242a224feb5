#pragma once
// Runs the raycaster's GLSL building blocks on chosen inputs (shaders/raycast/probe.comp.glsl):
// the GPU side of the reconstruction and opacity tests against the CPU reference.
// A GL 4.5 context must be current.
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "data/scene/scene.h"
#include "data/volume.h"

namespace easel {

// The physical value reconstructed at each index-space position.
std::vector<float> gpuReconstruct(const Volume& volume, Kernel kernel,
                                  const std::vector<glm::vec3>& positions);
// correctOpacity(alpha, step) for each (alpha, step) pair.
std::vector<float> gpuCorrectOpacity(const std::vector<glm::vec2>& alphaAndStep);

}  // namespace easel
