#pragma once
// A convex polyhedron as vertices and faces (vertex loops, counter-clockwise seen from outside),
// each face with its outward plane. The BSP's cells; split by a plane into two halves.
#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "fusion/bsp/oriented_box.h"

namespace easel::fusion {

// A cell's face loops, stored flat in one array (where each loop ends, then all the loops'
// indices): a cell costs one allocation for its faces whatever their count, and a cell whose
// storage is reused costs none. The BSP builds thousands of cells per build.
class FaceLoops {
 public:
  std::size_t size() const { return loops_; }
  std::span<const int> operator[](std::size_t f) const {
    const int begin = f == 0 ? 0 : data_[f - 1];
    return {data_.data() + loops_ + begin, std::size_t(data_[f] - begin)};
  }
  std::span<const int> back() const { return (*this)[size() - 1]; }
  std::size_t indexCount() const { return data_.size() - loops_; }  // over all loops

  // Replaces the loops: loop f ends at ends[f] in indices.
  void assign(std::span<const int> indices, std::span<const int> ends) {
    loops_ = ends.size();
    data_.resize(ends.size() + indices.size());
    std::copy(ends.begin(), ends.end(), data_.begin());
    std::copy(indices.begin(), indices.end(), data_.begin() + std::ptrdiff_t(loops_));
  }

 private:
  std::size_t loops_ = 0;
  std::vector<int> data_;  // loop f is [ends[f - 1] (0 for f = 0), ends[f]) after the ends
};

struct ConvexPolyhedron {
  std::vector<glm::dvec3> vertices;
  FaceLoops faces;           // indices into vertices, CCW from outside
  std::vector<Plane> planes; // planes[i] belongs to faces[i]; outward

  static ConvexPolyhedron fromBox(const OrientedBox& box);
  double volume() const;
  glm::dvec3 centroid() const;  // of the vertices
  // Whether p is inside or on the boundary (signed distance <= eps to every face plane).
  bool contains(const glm::dvec3& p, double eps = 0.0) const;
  // Entry and exit parameters of the ray o + t d through the cell, if it hits it (t may be
  // negative: the caller clamps).
  std::optional<std::pair<double, double>> clipRay(const glm::dvec3& o, const glm::dvec3& d) const;
};

}  // namespace easel::fusion
