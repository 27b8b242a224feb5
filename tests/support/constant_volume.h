#pragma once
// A float volume of one value, identity voxel-to-world (index = world, box [-0.5, dims - 0.5]):
// the known-answer volume of the raycaster tests (Beer-Lambert through a constant slab).
#include <array>

#include "data/volume.h"

namespace easel::test {

inline Volume constantVolume(std::array<int, 3> dims, float value) {
  Volume v(dims, VoxelType::F32);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.as<float>()[i] = value;
  return v;
}

}  // namespace easel::test
