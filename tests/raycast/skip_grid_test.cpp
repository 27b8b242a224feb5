#include <gtest/gtest.h>

#include <limits>

#include "data/error.h"
#include "renderer/raycast/skip_grid.h"

namespace easel {
namespace {

TEST(SkipGrid, BrickRangesCoverTheKernelMargin) {
  Volume v({20, 8, 8}, VoxelType::F32);
  v.setStored(9, 3, 3, 100.0);  // in brick x = 1 (voxels 8..15) for block 8
  const MinMaxGrid g = computeMinMaxGrid(v, 8);
  ASSERT_EQ(g.dims, (std::array<int, 3>{3, 1, 1}));
  EXPECT_EQ(g.maxValue[1], 100.0f);
  // Brick 0 covers voxels up to 8 + 1 = 9 in its margin, brick 2 from 16 - 2 = 14: a voxel at
  // 9 must reach brick 0 (its trilinear footprint crosses the boundary) ...
  EXPECT_EQ(g.maxValue[0], 100.0f);
  EXPECT_EQ(g.minValue[0], 0.0f);
}

TEST(SkipGrid, OccupancyFollowsTheTransferFunction) {
  Volume v({16, 16, 16}, VoxelType::F32);
  v.setStored(2, 2, 2, 500.0);
  const MinMaxGrid g = computeMinMaxGrid(v, 4);
  const TfLut opaqueHigh =
      TransferFunction({{0.0, {1, 1, 1, 0}}, {100.0, {1, 1, 1, 0}}, {400.0, {1, 1, 1, 1}}}).bake(64);
  const auto occ = occupancy(g, opaqueHigh);
  int occupied = 0;
  for (auto o : occ) occupied += o;
  EXPECT_GT(occupied, 0);
  EXPECT_LE(occupied, 8);  // only bricks whose margin reaches voxel (2,2,2)
  const TfLut clear = TransferFunction({{0.0, {1, 1, 1, 0}}, {1000.0, {1, 1, 1, 0}}}).bake(8);
  for (auto o : occupancy(g, clear)) EXPECT_EQ(o, 0);
}

TEST(SkipGrid, NonFiniteVoxelsNeverMakeABrickOccupied) {
  Volume v({8, 8, 8}, VoxelType::F32);
  for (std::size_t i = 0; i < v.voxelCount(); ++i)
    v.as<float>()[i] = std::numeric_limits<float>::quiet_NaN();
  const MinMaxGrid g = computeMinMaxGrid(v, 4);
  const TfLut all = TransferFunction({{-1e9, {1, 1, 1, 1}}, {1e9, {1, 1, 1, 1}}}).bake(8);
  for (auto o : occupancy(g, all)) EXPECT_EQ(o, 0);
}

TEST(SkipGrid, RejectsABadBlockSize) {
  Volume v({4, 4, 4}, VoxelType::U8);
  EXPECT_THROW(computeMinMaxGrid(v, 0), Error);
}

}  // namespace
}  // namespace easel
