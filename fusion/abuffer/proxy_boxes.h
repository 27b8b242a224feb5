#pragma once
// A volume's proxy in the A-buffer: not its whole box but the part of it its transfer function
// can show (fusion/render/visible_boxes.h, the boxes the BSP partitions too), so that rays march
// only where the volume can contribute: samples outside have zero opacity, so the image is the
// same, and the march is shorter. A volume whose function shows nothing has no proxy at all.
#include <glm/vec3.hpp>
#include <vector>

#include "fusion/render/fused_job.h"
#include "renderer/raycast/skip_grid.h"

namespace easel {

struct ProxyBox {
  glm::dvec3 lo{0.0}, hi{-1.0};  // index space; empty when hi < lo
  bool empty() const { return !(hi.x >= lo.x && hi.y >= lo.y && hi.z >= lo.z); }
};

// Volume i's proxy from its min/max grid (kExtentBlock bricks) and classification table.
ProxyBox proxyBox(const FusedJob& job, int i, const MinMaxGrid& grid, const TfLut& table);

// Every volume's proxy, computing the grids (the CPU reference; the GPU keeps its grids).
std::vector<ProxyBox> proxyBoxes(const FusedJob& job);

}  // namespace easel
