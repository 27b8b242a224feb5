#pragma once
// The boxes the BSP partitions: each volume's index box shrunk to the bricks its TF can make
// visible, so that regions (and shader variants) exist only where a volume can contribute.
#include <optional>
#include <vector>

#include "fusion/bsp/oriented_box.h"
#include "fusion/render/fused_job.h"
#include "renderer/raycast/skip_grid.h"

namespace easel {

// Brick edge of the min/max grid the extents are found on.
inline constexpr int kExtentBlock = 8;

// The index box covering every brick of `grid` that `table` (with `weight`) can give opacity,
// clamped to [-0.5, dims - 0.5]; none if no brick can. Exact for every kernel: a brick records
// the range of the voxels its samples' kernels read (skip_grid.h), so a sample outside the box
// has zero opacity.
std::optional<fusion::OrientedBox> visibleBox(const Volume& volume, const MinMaxGrid& grid,
                                              const TfLut& table, double weight);

// The full box [-0.5, dims - 0.5] of a volume.
fusion::OrientedBox fullBox(const Volume& volume);

// The BSP's input for one frame: the visible volumes' boxes.
struct FusedBoxes {
  std::vector<fusion::OrientedBox> boxes;  // box b ...
  std::vector<int> volumeOf;               // ... is volume volumeOf[b]; invisible ones have none
};

}  // namespace easel
