#include "fusion/render/region_tiles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace easel {

ScreenRect projectedRect(const std::vector<glm::dvec3>& vertices, const Camera& cam, int width,
                         int height) {
  const ScreenRect whole{0, 0, width - 1, height - 1};
  if (vertices.empty()) return {};
  const CameraBasis b = cameraBasis(cam);
  const double h = viewPlaneHeight(cam);
  const double w = h * double(width) / double(height);
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const glm::dvec3& p : vertices) {
    const glm::dvec3 q = p - cam.eye;
    const double zf = glm::dot(q, b.forward);
    double u = glm::dot(q, b.right), v = glm::dot(q, b.up);
    if (!cam.orthographic) {
      // On or behind the eye plane the projection is unbounded: every pixel may see the cell.
      if (!(zf > 1e-9 * (std::abs(u) + std::abs(v) + 1.0))) return whole;
      u /= zf;
      v /= zf;
    }
    // Continuous image coordinates: pixel x's centre ray sits at X = x + 0.5 (data/camera.h).
    const double X = (u / w + 0.5) * width, Y = (0.5 - v / h) * height;
    xmin = std::min(xmin, X);
    xmax = std::max(xmax, X);
    ymin = std::min(ymin, Y);
    ymax = std::max(ymax, Y);
  }
  // Pixel x is a candidate when xmin <= x + 0.5 <= xmax; one pixel of margin for rounding.
  auto lo = [](double c) { return std::ceil(c - 0.5) - 1.0; };
  auto hi = [](double c) { return std::floor(c - 0.5) + 1.0; };
  ScreenRect r;
  r.x0 = int(std::max(0.0, lo(xmin)));
  r.y0 = int(std::max(0.0, lo(ymin)));
  r.x1 = int(std::min(double(width - 1), hi(xmax)));
  r.y1 = int(std::min(double(height - 1), hi(ymax)));
  if (lo(xmin) > width || hi(xmax) < 0 || lo(ymin) > height || hi(ymax) < 0) return {};
  return r;
}

RegionTiles binRegions(const std::vector<ScreenRect>& rects, int width, int height, int tileSize) {
  RegionTiles t;
  t.tileSize = tileSize;
  t.tilesX = (width + tileSize - 1) / tileSize;
  t.tilesY = (height + tileSize - 1) / tileSize;
  std::vector<std::vector<std::uint32_t>> lists(std::size_t(t.tilesX) * t.tilesY);
  for (std::size_t i = 0; i < rects.size(); ++i) {
    ScreenRect r = rects[i];  // clamped: a rect may reach past the image
    r.x0 = std::max(r.x0, 0);
    r.y0 = std::max(r.y0, 0);
    r.x1 = std::min(r.x1, width - 1);
    r.y1 = std::min(r.y1, height - 1);
    if (r.empty()) continue;
    for (int ty = r.y0 / tileSize; ty <= r.y1 / tileSize; ++ty)
      for (int tx = r.x0 / tileSize; tx <= r.x1 / tileSize; ++tx)
        lists[std::size_t(ty) * t.tilesX + tx].push_back(std::uint32_t(i));
  }
  t.offsets.reserve(lists.size() + 1);
  t.offsets.push_back(0);
  for (const auto& l : lists) {
    t.entries.insert(t.entries.end(), l.begin(), l.end());
    t.offsets.push_back(std::uint32_t(t.entries.size()));
  }
  return t;
}

}  // namespace easel
