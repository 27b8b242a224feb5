#include "fusion/abuffer/fragment_list.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>

#include "classify/parallel_for.h"
#include "data/error.h"
#include "fusion/render/mesh_hit.h"

namespace easel {

namespace {

constexpr int kTileSize = 8;              // pixels per tile edge
constexpr std::size_t kRectChunk = 4096;  // triangles per projection task

// Mesh `mi`'s triangle `ti` on `ray`: false for a miss or a hit behind the origin.
bool meshFragment(const HybridJob& job, std::uint32_t mi, std::uint32_t ti, const Ray& ray,
                  Fragment* f) {
  const TranslucentMesh& tm = job.meshes[mi];
  const Mesh& m = *tm.mesh;
  const auto& tri = m.triangles[ti];
  const glm::dvec3 a(m.positions[tri[0]]), b(m.positions[tri[1]]), c(m.positions[tri[2]]);
  double t = 0.0;
  if (!rayTriangle(ray, a, b, c, &t) || !(t >= 0.0)) return false;
  f->key = {float(t), mi, ti};
  f->t = t;
  f->rgba = glm::dvec4(
      shadeMesh(glm::dvec3(tm.colour), glm::cross(b - a, c - a), ray.dir, job.fused.meshShading),
      tm.colour.a);
  return true;
}

void sortByKey(std::vector<Fragment>& fragments) {
  std::sort(fragments.begin(), fragments.end(),
            [](const Fragment& a, const Fragment& b) { return a.key < b.key; });
}

}  // namespace

BoxSpan indexBoxSpan(const glm::dmat4& worldToIndex, const ProxyBox& box, const Ray& worldRay) {
  if (box.empty()) return {0.0, -1.0};
  const glm::dvec3 o(worldToIndex * glm::dvec4(worldRay.origin, 1.0));
  const glm::dvec3 d(worldToIndex * glm::dvec4(worldRay.dir, 0.0));
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double lo = box.lo[a], hi = box.hi[a];
    if (d[a] == 0.0) {
      // Parallel to the slab: inside or a miss. A ray exactly on a face counts as inside
      // (renderer/reference/ray_box.h).
      if (o[a] < lo || o[a] > hi) return {0.0, -1.0};
      continue;
    }
    const double inv = 1.0 / d[a];
    double ta = (lo - o[a]) * inv, tb = (hi - o[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t1 >= t0)) return {0.0, -1.0};
  return {t0, t1};
}

void appendProxyFragments(std::uint32_t object, const BoxSpan& span, std::vector<Fragment>& out) {
  if (!span.hit()) return;
  if (span.t0 >= 0.0)
    out.push_back({{float(span.t0), object, kProxyEntry}, glm::dvec4(0.0), span.t0});
  if (span.t1 >= 0.0)
    out.push_back({{float(span.t1), object, kProxyExit}, glm::dvec4(0.0), span.t1});
}

std::vector<Fragment> collectFragments(const HybridJob& job, const Ray& worldRay) {
  job.checkSupported();
  return collectFragments(job, worldRay, proxyBoxes(job.fused));
}

std::vector<Fragment> collectFragments(const HybridJob& job, const Ray& worldRay,
                                       const std::vector<ProxyBox>& proxies) {
  std::vector<Fragment> out;
  for (std::uint32_t mi = 0; mi < job.meshes.size(); ++mi) {
    const Mesh& m = *job.meshes[mi].mesh;
    for (std::uint32_t ti = 0; ti < m.triangles.size(); ++ti) {
      Fragment f;
      if (meshFragment(job, mi, ti, worldRay, &f)) out.push_back(f);
    }
  }
  for (int v = 0; v < int(job.fused.volumes.size()); ++v) {
    const Volume& vol = *job.fused.volumes[std::size_t(v)].volume;
    appendProxyFragments(
        job.proxyObject(v),
        indexBoxSpan(glm::inverse(vol.voxelToWorld), proxies.at(std::size_t(v)), worldRay), out);
  }
  sortByKey(out);
  return out;
}

FragmentCollector::FragmentCollector(const HybridJob& job, int threads) : job_(job) {
  job.checkSupported();
  width_ = job.fused.settings.width;
  height_ = job.fused.settings.height;
  if (width_ <= 0 || height_ <= 0)
    throw Error("the image is " + std::to_string(width_) + "x" + std::to_string(height_) +
                "; width and height must be positive");
  proxies_ = proxyBoxes(job.fused);
  for (std::size_t v = 0; v < job.fused.volumes.size(); ++v)
    boxes_.push_back({glm::inverse(job.fused.volumes[v].volume->voxelToWorld), proxies_[v]});
  tilesX_ = (width_ + kTileSize - 1) / kTileSize;
  tilesY_ = (height_ + kTileSize - 1) / kTileSize;

  // Each triangle's projected rectangle, in parallel over chunks of triangles.
  struct Task {
    std::uint32_t mesh;
    std::size_t begin, end;
  };
  std::vector<std::size_t> first(job.meshes.size() + 1, 0);
  std::vector<Task> tasks;
  for (std::size_t mi = 0; mi < job.meshes.size(); ++mi) {
    const std::size_t n = job.meshes[mi].mesh->triangles.size();
    first[mi + 1] = first[mi] + n;
    for (std::size_t b = 0; b < n; b += kRectChunk)
      tasks.push_back({std::uint32_t(mi), b, std::min(n, b + kRectChunk)});
  }
  std::vector<ScreenRect> rects(first.back());
  const Camera& cam = job.fused.camera;
  parallelFor(int(tasks.size()), threads, [&](int i) {
    const Task& task = tasks[std::size_t(i)];
    const Mesh& m = *job.meshes[task.mesh].mesh;
    std::vector<glm::dvec3> corners(3);
    for (std::size_t ti = task.begin; ti < task.end; ++ti) {
      for (int c = 0; c < 3; ++c)
        corners[std::size_t(c)] = glm::dvec3(m.positions[m.triangles[ti][c]]);
      rects[first[task.mesh] + ti] = projectedRect(corners, cam, width_, height_);
    }
  });

  // Binning, in (mesh, triangle) order within each tile.
  tileOffsets_.assign(std::size_t(tilesX_) * std::size_t(tilesY_) + 1, 0);
  auto forTiles = [&](const ScreenRect& r, const auto& f) {
    if (r.empty()) return;
    for (int ty = r.y0 / kTileSize; ty <= r.y1 / kTileSize; ++ty)
      for (int tx = r.x0 / kTileSize; tx <= r.x1 / kTileSize; ++tx)
        f(std::size_t(ty) * std::size_t(tilesX_) + std::size_t(tx));
  };
  for (const ScreenRect& r : rects) forTiles(r, [&](std::size_t t) { ++tileOffsets_[t + 1]; });
  for (std::size_t t = 1; t < tileOffsets_.size(); ++t) tileOffsets_[t] += tileOffsets_[t - 1];
  entries_.resize(tileOffsets_.back());
  std::vector<std::size_t> fill(tileOffsets_.begin(), tileOffsets_.end() - 1);
  for (std::size_t mi = 0; mi < job.meshes.size(); ++mi)
    for (std::size_t ti = 0; ti < first[mi + 1] - first[mi]; ++ti) {
      const ScreenRect& r = rects[first[mi] + ti];
      forTiles(r, [&](std::size_t t) {
        entries_[fill[t]++] = {r, std::uint32_t(mi), std::uint32_t(ti)};
      });
    }
}

Ray FragmentCollector::collect(int x, int y, std::vector<Fragment>& out) const {
  out.clear();
  const Ray ray = cameraRay(job_.fused.camera, x, y, width_, height_);
  const std::size_t tile =
      std::size_t(y / kTileSize) * std::size_t(tilesX_) + std::size_t(x / kTileSize);
  for (std::size_t i = tileOffsets_[tile]; i < tileOffsets_[tile + 1]; ++i) {
    const Entry& e = entries_[i];
    if (x < e.rect.x0 || x > e.rect.x1 || y < e.rect.y0 || y > e.rect.y1) continue;
    Fragment f;
    if (meshFragment(job_, e.mesh, e.triangle, ray, &f)) out.push_back(f);
  }
  for (std::size_t v = 0; v < boxes_.size(); ++v)
    appendProxyFragments(job_.proxyObject(int(v)),
                         indexBoxSpan(boxes_[v].worldToIndex, boxes_[v].proxy, ray), out);
  sortByKey(out);
  return ray;
}

FragmentImage collectFragmentImage(const HybridJob& job, int threads) {
  const FragmentCollector collector(job, threads);
  FragmentImage img;
  img.width = collector.width();
  img.height = collector.height();
  const std::size_t w = std::size_t(img.width);
  std::vector<std::vector<Fragment>> rows(std::size_t(img.height));
  std::vector<std::size_t> counts(w * std::size_t(img.height), 0);
  parallelFor(img.height, threads, [&](int y) {
    std::vector<Fragment> pixel;
    std::vector<Fragment>& row = rows[std::size_t(y)];
    for (int x = 0; x < img.width; ++x) {
      collector.collect(x, y, pixel);
      counts[std::size_t(y) * w + std::size_t(x)] = pixel.size();
      row.insert(row.end(), pixel.begin(), pixel.end());
    }
  });
  img.offsets.assign(counts.size() + 1, 0);
  for (std::size_t p = 0; p < counts.size(); ++p) img.offsets[p + 1] = img.offsets[p] + counts[p];
  img.fragments.reserve(img.offsets.back());
  for (std::vector<Fragment>& row : rows) {
    img.fragments.insert(img.fragments.end(), row.begin(), row.end());
    std::vector<Fragment>().swap(row);
  }
  return img;
}

}  // namespace easel
