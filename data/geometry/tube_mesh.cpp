// tubesFromPolylines: polylines cleaned and checked, sized before anything is allocated, then
// rings swept along each polyline's rotation-minimising frames.
#include "data/geometry/tube_mesh.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <limits>
#include <numbers>
#include <string>

#include "data/error.h"
#include "data/geometry/curve_frames.h"
#include "data/host_memory.h"

namespace easel {

namespace {

std::string context(const Mesh& lines) {
  return "tubes from " + (lines.source.empty() ? std::string("polylines") : lines.source);
}

void checkOptions(const TubeOptions& o) {
  if (!std::isfinite(o.radius) || !(o.radius > 0.0))
    throw Error("tube radius must be a positive finite number of mm, got " +
                std::to_string(o.radius));
  if (o.sides < 3 || o.sides > kMaxTubeSides)
    throw Error("tube sides must be in [3, " + std::to_string(kMaxTubeSides) + "], got " +
                std::to_string(o.sides));
}

// The polyline's points with repeats (closer than minGap to the last kept one) dropped.
std::vector<glm::dvec3> cleanPolyline(const Mesh& lines, std::size_t index, double minGap) {
  std::vector<glm::dvec3> points;
  const std::vector<std::uint32_t>& line = lines.polylines[index];
  points.reserve(line.size());
  for (std::size_t k = 0; k < line.size(); ++k) {
    const std::uint32_t v = line[k];
    if (v >= lines.positions.size())
      throw Error(context(lines) + ": polyline " + std::to_string(index) + " point " +
                  std::to_string(k) + " uses vertex " + std::to_string(v) + " of " +
                  std::to_string(lines.positions.size()));
    const glm::dvec3 p(lines.positions[v]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(context(lines) + ": polyline " + std::to_string(index) + " point " +
                  std::to_string(k) + " (vertex " + std::to_string(v) +
                  ") has a non-finite coordinate");
    if (points.empty() || glm::length(p - points.back()) >= minGap) points.push_back(p);
  }
  return points;
}

}  // namespace

Mesh tubesFromPolylines(const Mesh& lines, const TubeOptions& options) {
  checkOptions(options);
  const double minGap = options.radius * 1e-3;
  const std::uint64_t sides = std::uint64_t(options.sides);

  std::vector<std::vector<glm::dvec3>> curves;
  curves.reserve(lines.polylines.size());
  std::uint64_t vertices = 0, triangles = 0;
  for (std::size_t i = 0; i < lines.polylines.size(); ++i) {
    std::vector<glm::dvec3> points = cleanPolyline(lines, i, minGap);
    if (points.size() < 2) points.clear();  // skipped: nothing to sweep along
    const std::uint64_t rings = points.size();
    if (rings >= 2) {
      vertices += rings * sides + (options.caps ? 2 * (sides + 1) : 0);
      triangles += (rings - 1) * 2 * sides + (options.caps ? 2 * sides : 0);
    }
    curves.push_back(std::move(points));
  }
  if (vertices == 0)
    throw Error(context(lines) + ": none of its " + std::to_string(lines.polylines.size()) +
                " polylines has two distinct points");
  if (vertices > std::numeric_limits<std::uint32_t>::max())
    throw LimitError(context(lines) + ": " + std::to_string(vertices) +
                     " vertices, above the 2^32 index limit (fewer sides?)");
  requireHostMemory(context(lines), double(vertices) * 2 * sizeof(glm::vec3) +
                                        double(triangles) * sizeof(std::array<std::uint32_t, 3>));

  Mesh mesh;
  mesh.source = lines.source;
  mesh.positions.reserve(std::size_t(vertices));
  mesh.normals.reserve(std::size_t(vertices));
  mesh.triangles.reserve(std::size_t(triangles));
  std::vector<glm::dvec2> circle(sides);
  for (std::uint64_t k = 0; k < sides; ++k) {
    const double a = 2.0 * std::numbers::pi * double(k) / double(sides);
    circle[k] = {std::cos(a), std::sin(a)};
  }
  const auto n = std::uint32_t(sides);
  for (const std::vector<glm::dvec3>& points : curves) {
    if (points.empty()) continue;
    const std::vector<CurveFrame> frames = rotationMinimisingFrames(points);
    const auto base = std::uint32_t(mesh.positions.size());
    for (std::size_t j = 0; j < points.size(); ++j) {
      const glm::dvec3 b = glm::cross(frames[j].tangent, frames[j].normal);
      for (const glm::dvec2& c : circle) {
        const glm::dvec3 radial = c.x * frames[j].normal + c.y * b;
        mesh.positions.emplace_back(points[j] + options.radius * radial);
        mesh.normals.emplace_back(radial);
      }
    }
    for (std::uint32_t j = 0; j + 1 < std::uint32_t(points.size()); ++j)
      for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t a = base + j * n + k, b = base + j * n + (k + 1) % n;
        const std::uint32_t c = b + n, d = a + n;
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
      }
    if (!options.caps) continue;
    for (const bool end : {false, true}) {
      const std::size_t j = end ? points.size() - 1 : 0;
      const glm::dvec3 normal = end ? frames[j].tangent : -frames[j].tangent;
      const auto centre = std::uint32_t(mesh.positions.size());
      mesh.positions.emplace_back(points[j]);
      mesh.normals.emplace_back(normal);
      const std::uint32_t ring = base + std::uint32_t(j) * n;
      for (std::uint32_t k = 0; k < n; ++k) {
        const glm::vec3 p = mesh.positions[ring + k];
        mesh.positions.push_back(p);
        mesh.normals.emplace_back(normal);
      }
      for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t a = centre + 1 + k, b = centre + 1 + (k + 1) % n;
        if (end)
          mesh.triangles.push_back({centre, a, b});
        else
          mesh.triangles.push_back({centre, b, a});
      }
    }
  }
  return mesh;
}

}  // namespace easel
