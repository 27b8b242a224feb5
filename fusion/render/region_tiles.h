#pragma once
// Screen tiles listing the BSP regions each one can see, so that a pixel walks only the regions
// its tile overlaps (in front-to-back order) instead of clipping its ray against all of them:
// with 134 regions (four stroke volumes) the full walk cost 8x the samples it marched.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "data/camera.h"

namespace easel {

// Inclusive pixel bounds; empty when x1 < x0 or y1 < y0.
struct ScreenRect {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0 || y1 < y0; }
};

// The pixels whose centre rays can meet the convex cell with these vertices (conservative: a
// pixel of margin for rounding; the whole image when a vertex lies on or behind the eye plane
// of a perspective camera, where the projection is unbounded).
ScreenRect projectedRect(const std::vector<glm::dvec3>& vertices, const Camera& camera, int width,
                         int height);

struct RegionTiles {
  int tileSize = 16;
  int tilesX = 0, tilesY = 0;
  std::vector<std::uint32_t> offsets;  // tile t lists entries [offsets[t], offsets[t + 1])
  std::vector<std::uint32_t> entries;  // positions in the front-to-back region list
};

// Bins regions (rects in front-to-back order) into tiles, keeping the order within each tile.
RegionTiles binRegions(const std::vector<ScreenRect>& rects, int width, int height,
                       int tileSize = 16);

}  // namespace easel
