#pragma once
// The fragment lists of the hybrid image model (fusion/abuffer/hybrid_job.h), in double
// precision: per ray (brute force, every triangle tested) or for a whole image, with each
// triangle binned into the screen tiles its projection covers so that a pixel tests only the
// triangles that can cover it. Both give the same fragments, sorted by key.
#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

#include "data/camera.h"
#include "fusion/abuffer/hybrid_job.h"
#include "fusion/abuffer/proxy_boxes.h"
#include "fusion/render/region_tiles.h"

namespace easel {

struct Fragment {
  FragmentKey key;
  glm::dvec4 rgba{0.0};  // mesh fragments: shadeMesh colour (rgb) and the mesh's opacity (a);
                         // volume proxies: 0
  double t = 0.0;        // the exact ray parameter (key.t is it rounded to float)
};

// A ray against a volume's box [-0.5, dims - 0.5] in index space (worldToIndex: the inverse of
// the volume's voxelToWorld), unclamped: t0 < 0 when the ray starts inside (or past) the box.
struct BoxSpan {
  double t0 = 0.0;
  double t1 = -1.0;
  bool hit() const { return t1 >= t0; }
};
BoxSpan indexBoxSpan(const glm::dmat4& worldToIndex, const ProxyBox& box, const Ray& worldRay);

// Appends the proxy fragments of the volume box with this object id: the entry when it lies
// ahead (t0 >= 0), the exit when it does (t1 >= 0); nothing for a miss.
void appendProxyFragments(std::uint32_t object, const BoxSpan& span, std::vector<Fragment>& out);

// Every fragment of one ray, sorted by key: each triangle of every mesh tested (Moller-Trumbore,
// two-sided, t >= 0), then the volumes' proxies. Validates the job (HybridJob::checkSupported).
std::vector<Fragment> collectFragments(const HybridJob& job, const Ray& worldRay);
// The same with the volumes' proxies (proxyBoxes(job.fused)) computed once by the caller.
std::vector<Fragment> collectFragments(const HybridJob& job, const Ray& worldRay,
                                       const std::vector<ProxyBox>& proxies);

// The per-pixel lists of job.fused.camera's image (settings.width x settings.height): the
// triangles are projected and binned into tiles once (a triangle with a vertex on or behind the
// eye plane of a perspective camera goes to every tile), then each pixel tests only its tile's
// triangles whose projected rectangle holds it. The job must outlive the collector.
class FragmentCollector {
 public:
  // Validates the job; bins on up to `threads` workers (0: hardware concurrency).
  explicit FragmentCollector(const HybridJob& job, int threads = 0);
  int width() const { return width_; }
  int height() const { return height_; }
  // Pixel (x, y)'s fragments sorted by key into `out` (cleared first); returns its ray.
  Ray collect(int x, int y, std::vector<Fragment>& out) const;
  // The volumes' proxies the lists were made with.
  const std::vector<ProxyBox>& proxies() const { return proxies_; }

 private:
  struct Entry {
    ScreenRect rect;  // the pixels the triangle's projection can cover
    std::uint32_t mesh = 0;
    std::uint32_t triangle = 0;
  };
  struct Box {
    glm::dmat4 worldToIndex{1.0};
    ProxyBox proxy;
  };
  const HybridJob& job_;
  int width_ = 0, height_ = 0;
  int tilesX_ = 0, tilesY_ = 0;
  std::vector<std::size_t> tileOffsets_;  // tile t holds entries [tileOffsets_[t], [t + 1])
  std::vector<Entry> entries_;            // within a tile in (mesh, triangle) order
  std::vector<Box> boxes_;
  std::vector<ProxyBox> proxies_;
};

// Every pixel's fragment list (row-major, y = 0 at the top), built on up to `threads` workers
// (0: hardware concurrency); the result does not depend on the thread count.
struct FragmentImage {
  int width = 0;
  int height = 0;
  std::vector<std::size_t> offsets;  // pixel p = y * width + x: [offsets[p], offsets[p + 1])
  std::vector<Fragment> fragments;
  std::size_t count(int x, int y) const {
    const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
    return offsets[p + 1] - offsets[p];
  }
  std::span<const Fragment> pixel(int x, int y) const {
    const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
    return {fragments.data() + offsets[p], offsets[p + 1] - offsets[p]};
  }
};
FragmentImage collectFragmentImage(const HybridJob& job, int threads = 0);

}  // namespace easel
